#pragma once
// How many slips an attack from rest takes before regular triggering at the nominal period: the
// measurement of the paper's Guettler section, fed one sample at a time so the same code serves a
// single string (the instrument's attack check, instrument/AttackMeasurement.h) and the batched
// Guettler sweep (simulation/BatchAttack.h).
//
// Two details decide the count, both from the paper:
//  - Slips are upward crossings of |v_rel| through a threshold proportional to the instantaneous
//    bow speed. The steady-state detector's fixed 1 mm/s chatters while the bow is slow (the
//    stick-phase v_rel is a fraction of a mm/s) and reports slips a hundredth of a period apart;
//    slip excursions run about ten times the bow speed, so a fraction of it separates them (the
//    paper: identical counts for 0.3, 0.5 and 0.7).
//  - Periodicity alone admits free ringing (a barely gripped string rings at f0, periodic at
//    exactly the nominal period), so every regular interval must also carry a stick fraction above
//    the regime classifier's floor (RegimeThresholds::minimumStick, 0.35).
// Helmholtz motion is established at the first slip from which the next `regularPeriods` slip
// intervals are all the nominal period within `periodTolerance` and pass the stick test.

#include <cstddef>
#include <vector>

#include "diagnostics/Regime.h"

namespace arco {

struct AttackCriteria {
    double stickThresholdRatio = 0.5;   // slip threshold as a fraction of the bow speed
    double thresholdFloor = 1e-5;       // m/s, the threshold while the bow is (nearly) at rest
    int regularPeriods = 6;             // consecutive regular intervals that establish the motion
    double periodTolerance = 0.1;       // relative deviation of an interval from the nominal period
    double minimumStick = RegimeThresholds{}.minimumStick;  // stick fraction of a regular interval
};

struct AttackTransient {
    bool established = false;
    int slipsBefore = 0;              // slips before regular triggering (0: a clean attack); all slips if never
    double periodsToHelmholtz = 0.0;  // nominal periods from the first bow movement to that slip (the limit if never)
};

// Throws std::invalid_argument naming the value for a non-positive sample rate or f0, a negative
// threshold ratio or floor, fewer than one regular period, or a tolerance or stick floor outside [0, 1].
void checkAttackCriteria(const AttackCriteria& criteria, double sampleRate, double nominalF0);

class AttackSlipCounter {
public:
    AttackSlipCounter(double sampleRate, double nominalF0, const AttackCriteria& criteria = {});

    // Forgets every sample (keeps rate, f0 and criteria); capacity is kept.
    void reset();
    // Sample n of the attack: the bow speed commanded for it and the relative velocity it produced.
    void add(double bowSpeed, double relativeVelocity)
    {
        const double threshold = bowSpeed * criteria_.stickThresholdRatio;
        const bool slip = (relativeVelocity < 0 ? -relativeVelocity : relativeVelocity) >=
                          (threshold > criteria_.thresholdFloor ? threshold : criteria_.thresholdFloor);
        if (slip && !slipping_) {
            onsets_.push_back(samples_);
            stuckBefore_.push_back(stuck_);
            stuck_ = 0;
        }
        stuck_ += slip ? 0 : 1;
        slipping_ = slip;
        ++samples_;
    }
    // The verdict over the samples added so far; `periodLimit` nominal periods is reported as the
    // time to Helmholtz motion when it was never established.
    AttackTransient result(double periodLimit) const;

    std::size_t samples() const noexcept { return samples_; }

private:
    double sampleRate_;
    double period_;  // s
    AttackCriteria criteria_;
    std::vector<long> onsets_;       // sample index of each slip onset
    std::vector<long> stuckBefore_;  // samples stuck since the previous onset, per onset
    bool slipping_ = false;
    long stuck_ = 0;
    long samples_ = 0;
};

} // namespace arco
