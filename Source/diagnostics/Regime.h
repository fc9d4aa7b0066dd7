#pragma once
// The six oscillation regimes of the paper's section "Diagnostics", and the thresholds that separate
// them. The classifier tests for a stick phase explicitly: a periodicity test alone calls
// small-amplitude periodic slipping "Helmholtz", which has the right period and none of the physics.

#include <string_view>

namespace arco {

enum class Regime { Helmholtz, MultipleSlipping, Raucous, Subharmonic, Sticking, Slipping };

// Stable lower-case ids used in JSON, CSV and map files: helmholtz, multiple, raucous, subharmonic,
// sticking, slipping.
std::string_view regimeId(Regime regime);
// Inverse of regimeId; returns false for an unknown id.
bool regimeFromId(std::string_view id, Regime& regime);

struct RegimeThresholds {
    double constantSticking = 0.98;   // eta above this: the bow never releases
    double constantSlipping = 0.05;   // eta below this: the bow never grips
    double multipleSlips = 1.5;       // more slips per nominal period than this: multiple slipping
    double subharmonicSlips = 0.6;    // fewer than this: sub-harmonic / ALF
    double raucousJitter = 0.25;      // relative spread of slip intervals above this: raucous
    double minimumStick = 0.35;       // eta below this is raucous even when periodic
};

// Applies the paper's rules in the paper's order: sticking, slipping, multiple, sub-harmonic,
// raucous, Helmholtz. A NaN jitter (fewer than two slip intervals) never triggers the jitter rule.
Regime classifyRegime(double stickFraction, double slipsPerPeriod, double jitter,
                      const RegimeThresholds& thresholds = {});

} // namespace arco
