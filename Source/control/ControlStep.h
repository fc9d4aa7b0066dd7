#pragma once
// The arithmetic at the end of one control step, which the bowing loop (control/BowingLoop) runs
// for the episodes and the instrument alike: the feature vector z from the step's diagnostics, and
// the rate-limited, boxed commands that follow from a controller's answer.

#include "control/BowCommands.h"
#include "control/BowController.h"
#include "diagnostics/StickSlipAnalysis.h"

namespace arco {

// z = [s, r, eta, Delta f, Delta A, F_frog, v_b] (paper eq. "features"), with the clips of
// ControlSettings so that a step with no measurable slip cannot feed the controller infinities.
// `amplitude` is the bow-point displacement peak to peak at the sounding pitch, m.
ControlFeatures controlFeatures(const StickSlipMetrics& metrics, double strokePosition, double amplitude,
                                double targetF0, double targetAmplitude, const BowCommands& commands,
                                const ControlSettings& settings);

// The commands after an increment: each component limited to its rate, the result clamped into the
// box. A non-finite answer cannot be rate-limited into a command: when either component is NaN or
// infinite both commands are held (a zero increment) and `nonFinite` says so, so that a broken
// controller does not read as a quiet success.
BowCommands applyIncrement(const BowCommands& commands, ControlIncrement increment, const ControlSettings& settings,
                           const CommandBox& box, bool& nonFinite);

} // namespace arco
