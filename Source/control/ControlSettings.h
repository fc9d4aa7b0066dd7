#pragma once
// The parameters of the bow-control loop (paper sections "Formulation" and "Results"), with the
// paper's values as defaults. The rate-limit/interval ladder of Table "ratelimit" varies them.

#include "physics/StringTable.h"

namespace arco {

struct CommandBox {
    double frogForceMin = 0.05;   // N; the string's floor replaces this (0.40 N on G)
    double frogForceMax = 4.0;    // N
    double bowSpeedMin = 0.02;    // m/s
    double bowSpeedMax = 0.42;    // m/s
};

struct ControlSettings {
    double stepSeconds = 0.035;        // Delta t: the string runs this long under each command
    double analysisFraction = 0.6;     // the last 60% of each step is analysed
    double maxFrogForceStep = 0.05;    // N per step
    double maxBowSpeedStep = 0.012;    // m/s per step
    CommandBox box;
    double alphaTip = 0.5;             // alpha(s) = 1 - (1 - alpha_tip) s
    double bowLength = kBowLength;     // m
    double strokeEnd = 0.98;           // a stroke completes at s >= this
    int maxSteps = 400;                // an episode stops here
    double stickTolerance = 1e-3;      // m/s, epsilon of the stick fraction

    // Targets of the feature vector. NaN means "derive from the string": f0* = the nominal
    // fundamental of the sounding note (so Delta f measures flattening plus any mistuning), and
    // A* = v_ref (1 - beta) / f0 with v_ref = 0.30 m/s, the peak-to-peak bow-point displacement of
    // ideal Helmholtz motion at the reference bow speed. A* is referred to the sounding pitch
    // because displacement scales as 1/f0: a fixed displacement target makes every stopped note
    // look too quiet (the paper's transfer-loss finding, section "Fingered Notes").
    double targetF0 = kNaN;            // Hz
    double targetAmplitude = kNaN;     // m
    double amplitudeReferenceSpeed = 0.30;  // m/s, v_ref above
    // Feature clips, so that a step with no measurable slip cannot feed the controller infinities.
    double frequencyErrorClip = 100.0;      // Hz, |Delta f| <= this; no slips reads as +clip
    double amplitudeErrorClip = 3.0;        // decades, |Delta A| <= this

    static constexpr double kNaN = __builtin_nan("");
};

// The command box of one string: the paper's box with that string's force floor.
inline CommandBox commandBoxFor(const OpenString& string, const CommandBox& base = {})
{
    CommandBox box = base;
    box.frogForceMin = string.forceFloor > box.frogForceMin ? string.forceFloor : box.frogForceMin;
    return box;
}

} // namespace arco
