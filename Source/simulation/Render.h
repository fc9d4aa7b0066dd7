#pragma once
// Rendering a bowed string under held commands into per-sample traces, and measuring a steady state
// over an analysis window. Offline helpers (they allocate): not for the audio thread.

#include <cstddef>
#include <vector>

#include "diagnostics/StickSlipAnalysis.h"
#include "physics/BowStroke.h"
#include "physics/BowedString.h"

namespace arco {

// The operating range Arco renders: `arco simulate` accepts it, and a map file must lie inside it.
inline constexpr double kMaxContactForce = 20.0;  // N, five times the top of the paper's grid
inline constexpr double kMaxBowSpeed = 5.0;       // m/s, in either direction
inline constexpr double kMaxRenderSeconds = 600.0;

// How the bow starts on a string at rest: the paper does not say. Step applies the full force and
// speed from the first sample; Ramp raises the bow speed linearly over rampSeconds (force held).
struct BowOnset {
    enum class Kind { Step, Ramp };
    Kind kind = Kind::Step;
    double rampSeconds = 0.01;
};

struct HeldBowing {
    double force = 1.5;            // N: contact force, or frog force when atFrog
    bool atFrog = false;           // force is F_frog and F_N = alpha(s) F_frog with s advancing
    double speed = 0.30;           // m/s
    BowStroke stroke;              // start position and alpha_tip (used when atFrog)
    BowOnset onset;
};

struct Trace {
    double sampleRate = 0.0;
    std::vector<double> bridgeForce, relativeVelocity, bowDisplacement, frictionForce;
    std::vector<ContactPhase> phase;
    std::size_t size() const { return bridgeForce.size(); }
};

// Renders `samples` samples from the string's current state, recording from sample `recordFrom` on.
Trace renderHeld(BowedString& string, const HeldBowing& bowing, std::size_t samples, std::size_t recordFrom = 0);

struct SteadyState {
    StickSlipMetrics metrics;
    double tolerance = 0.0;
    std::size_t settleSamples = 0, windowSamples = 0;
};

// Renders settle + window samples from rest and analyses the window.
SteadyState measureSteadyState(const BowedStringSetup& setup, const HeldBowing& bowing,
                               const AnalysisWindow& window, const StickTolerance& tolerance = {},
                               const RegimeThresholds& thresholds = {});

// Analysis of a recorded trace (all of it).
StickSlipMetrics analyseTrace(const Trace& trace, double nominalF0, double tolerance,
                              const RegimeThresholds& thresholds = {});

} // namespace arco
