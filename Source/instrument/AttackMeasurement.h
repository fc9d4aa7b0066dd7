#pragma once
// How long an attack takes to reach Helmholtz motion: the bow starts at rest on a string at rest,
// accelerates at a until it reaches its speed, at a constant contact force (what the instrument's
// attack does, AttackMapping.h). Offline (it allocates).
//
// The count is the paper's Guettler measurement, the same code the Guettler sweep uses
// (diagnostics/AttackTransient.h): slips are upward crossings of |v_rel| through a threshold
// proportional to the instantaneous bow speed, and Helmholtz motion is established at the first
// slip from which the next kRegularPeriods slip intervals are all the nominal period within 10%
// with the string sticking between them (stick fraction above the classifier's 0.35 floor, which
// rules out free ringing).

#include "diagnostics/AttackTransient.h"
#include "instrument/AttackMapping.h"

namespace arco {

struct AttackOutcome {
    double velocity = 0.0;
    Attack attack{};
    bool established = false;
    int slipsBefore = 0;              // slips before regular triggering (0: a clean attack)
    double periodsToHelmholtz = 0.0;  // nominal periods from the first bow movement to that slip
};

inline constexpr int kRegularPeriods = AttackCriteria{}.regularPeriods;

// `stickThresholdRatio` is the slip threshold as a fraction of the bow speed (the paper: the counts
// are the same for 0.3, 0.5 and 0.7). Gives up after `periodLimit` nominal periods.
AttackOutcome measureAttack(const OpenString& string, const Attack& attack, double bowSpeed = 0.30,
                            double periodLimit = 400.0, double stickThresholdRatio = 0.5);

} // namespace arco
