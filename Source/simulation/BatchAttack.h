#pragma once
// Attacks from rest for many (force, acceleration) pairs at once, eight per BowedStringBatch: the
// engine of the Guettler diagram. Each lane counts its slips with the same AttackSlipCounter the
// instrument's attack check uses (diagnostics/AttackTransient.h) and, the batch lanes being
// bit-identical to BowedString, gives the verdict a single BowedString would give. Offline
// (allocates, spawns threads).

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "diagnostics/AttackTransient.h"
#include "physics/BowedString.h"

namespace arco {

// The bow starts at rest on a string at rest and its speed rises as a t (sample n at t = n / f_s)
// until it reaches maxSpeed, at a constant contact force.
struct AttackRamp {
    double contactForce = 0.0;  // N, finite and >= 0
    double acceleration = 0.0;  // m/s^2, finite and >= 0
    double maxSpeed = std::numeric_limits<double>::infinity();  // m/s, > 0 (infinite: a pure ramp)
};

// One AttackTransient per ramp, in order, each over `periods` nominal periods of the setup's string.
// Throws std::invalid_argument before any rendering for an explicit contact, a bad ramp (naming
// its index), bad criteria or a non-positive period count. `threads` = 0 uses every hardware
// thread. onDone(count), if given, is called from a worker thread after each block of up to eight
// ramps with the number it finished: it must be thread-safe.
std::vector<AttackTransient> measureAttacks(const BowedStringSetup& setup, const std::vector<AttackRamp>& ramps,
                                            double periods, const AttackCriteria& criteria = {}, unsigned threads = 0,
                                            const std::function<void(std::size_t)>& onDone = {});

} // namespace arco
