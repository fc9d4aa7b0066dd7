#pragma once
// Stick-slip diagnostics over an analysis window (paper eq. "stick"): stick fraction, slip onsets,
// slip frequency from onset timing, jitter, slips per nominal period, bow-point displacement peak
// to peak, and the regime. Streaming, allocation-free: safe to call from the control loop that
// runs inside an audio callback.

#include "diagnostics/Regime.h"

#include <cstddef>
#include <span>

namespace arco {

struct StickSlipMetrics {
    double stickFraction = 0.0;          // eta: share of window samples with |v_rel| < tolerance
    int slipOnsets = 0;                  // upward crossings of |v_rel| through the tolerance
    double slipFrequency = 0.0;          // Hz, 1 / mean onset spacing; NaN with fewer than 2 onsets
    double jitter = 0.0;                 // std / mean of onset spacing; NaN with fewer than 3 onsets
    double slipsPerPeriod = 0.0;         // onsets / (window length * nominal f0)
    double displacementPeakToPeak = 0.0; // m, max - min of the bow-point displacement
    double windowSeconds = 0.0;
    Regime regime = Regime::Slipping;
};

struct StickSlipInput {
    std::span<const double> relativeVelocity;  // v_rel per sample over the window, m/s
    std::span<const double> bowDisplacement;   // u_B per sample over the same window, m (may be empty)
    double sampleRate = 0.0;                    // Hz
    double nominalF0 = 0.0;                     // Hz, the string's nominal (unbowed) fundamental
    double tolerance = 1e-3;                    // epsilon, m/s
};

StickSlipMetrics analyseStickSlip(const StickSlipInput& input, const RegimeThresholds& thresholds = {});

// The stick tolerance epsilon. Steady state uses a fixed 1 mm/s (the paper's value); attacks from
// rest use a tolerance proportional to the bow speed, because a fixed 1 mm/s is a large fraction of
// a bow that is just starting to move.
struct StickTolerance {
    enum class Mode { Absolute, ProportionalToBowSpeed };
    Mode mode = Mode::Absolute;
    double absolute = 1e-3;     // m/s, used in Absolute mode
    double fraction = 0.01;     // of the bow speed, used in ProportionalToBowSpeed mode
    double floor = 1e-5;        // m/s, lower bound in ProportionalToBowSpeed mode
    double at(double bowSpeed) const;
};

// Where the analysis window sits in a render: after `settle` and lasting `length`, both either in
// seconds or in nominal string periods. A window in periods makes stopped positions and different
// strings comparable; a window in seconds is the paper's "shipped map" convention.
struct AnalysisWindow {
    enum class Unit { Seconds, Periods };
    Unit unit = Unit::Periods;
    double settle = 140.0;
    double length = 60.0;
    std::size_t settleSamples(double sampleRate, double nominalF0) const;
    std::size_t lengthSamples(double sampleRate, double nominalF0) const;
};

} // namespace arco
