#pragma once
// The supervised data of the paper's section "Training": trajectories of the real control loop in
// which, at every step, the map-lookup teacher's increment (toward the nearest Helmholtz
// (F_frog, v_b) pair at the current stroke position, clipped to the rate limits) is recorded as the
// label for exactly the features the loop handed the controller.
//
// Each trajectory: a fresh ControlLoop, the string from rest, a start stroke position s0 uniform in
// [0, 0.6], and `steps` control steps, all of them (s saturates at 1; the stroke-end test of an
// episode does not apply). Its kind decides the start commands:
//  - Tracking: a Helmholtz cell of the map, uniformly among those whose frog force at s0,
//    F_N / alpha(s0) with alpha(s) = 1 - (1 - alpha_tip) s, lies in the string's command box
//    (uniform in the box in the unlikely case that none does);
//  - Recovery: uniform in the command box;
//  - BoundaryCrossing: like Tracking, and just before step steps/2 runs the commands are jumped to a
//    uniform point of the box whose nearest map cell, at the contact force alpha(s) F_frog of the
//    current s, is not Helmholtz (rejection sampling). The string keeps its state and the stroke its
//    position; step steps/2 runs under the excursion, and from then on the teacher's rate-limited
//    increments bring the commands back. The jump is not a label: the decision recorded before it
//    is still the teacher's.
// Kinds are assigned by exact counts (round(share x trajectories)), in blocks: tracking first, then
// boundary crossings, then recoveries (the trainer shuffles).
//
// Each trajectory draws from its own random stream, derived from (seed, trajectory index) only, so
// the data are identical for any thread count. Offline; uses every core unless told otherwise.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "control/ControlSettings.h"
#include "control/PlayabilityMap.h"
#include "learning/TrainingData.h"
#include "util/Fnv1a64.h"
#include "physics/BowedString.h"

namespace arco {

// Bump whenever the generator's output changes for the same inputs, so stale caches are rejected.
inline constexpr int kDatasetGeneratorVersion = 1;

struct DatasetSettings {
    int trajectories = 500;  // the paper's 500 x 30 = 15 000 labelled samples
    int steps = 30;          // control steps per trajectory, always all of them (s saturates at 1)
    std::uint64_t seed = 1;
    // Shares of the three kinds (the rest is Recovery). 40/30/30: tracking is the situation the
    // controller is in most of the time, so it gets the largest share; boundary crossings and
    // recoveries, the two ways of being off the band, share the rest equally so the network sees
    // the way back from both a sudden excursion and an arbitrary start.
    double trackingShare = 0.4;
    double boundaryShare = 0.3;
    ControlSettings control;
    // Exploration: each EXECUTED increment is the teacher's label plus uniform noise in
    // [-explorationNoise, +explorationNoise] x the rate limit of that axis (the loop still clips the
    // sum to the limits and the box); the recorded label stays the teacher's. It makes the loop
    // visit states off the teacher's own path, the states a slightly wrong learned controller drifts
    // into. Default 0, the paper's data (it adds none): the recovery and boundary-crossing
    // trajectories already start off that path, and on A, 12 training seeds x the four episode starts
    // for both the GRU and the MLP, noise of 0.05, 0.1 and 0.25 improved no start (band, hot and
    // disturbance within +-3 points of Helmholtz time; the cold start, which either recovers or does
    // not, scattered most and was best without noise). Kept as the knob for that ablation.
    double explorationNoise = 0.0;
    unsigned threads = 0;  // 0 = all cores; the result does not depend on it
};

// progress(done, total) is called from worker threads as trajectories finish. Throws
// std::invalid_argument for bad settings or a map with no Helmholtz cell.
TrainingData generateTrainingData(const BowedStringSetup& string, const PlayabilityMap& teacherMap,
                                  const DatasetSettings& settings,
                                  const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// What identifies a teacher map: "<string>+<semitones>/<window convention>/fnv1a64:<16 hex digits of
// the hash of formatMap(map)>", e.g. "A+0/seconds/fnv1a64:0123456789abcdef".
std::string mapIdentity(const PlayabilityMap& map);

} // namespace arco
