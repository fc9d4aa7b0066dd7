#pragma once
// Supervised data for the controllers: trajectories of control steps, each a sequence of feature
// vectors z (7) with the teacher's increment y (2) at each step. Recurrent models are trained on
// whole trajectories (backpropagation through time from a reset state); the feedforward one on the
// same rows.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace arco {

enum class TrajectoryKind : std::uint8_t {
    Tracking,          // starts inside the playable region
    BoundaryCrossing,  // a forced excursion at mid-stroke
    Recovery,          // starts anywhere in the command box
};

struct Trajectory {
    TrajectoryKind kind = TrajectoryKind::Tracking;
    Eigen::MatrixXd features;    // T x 7, raw (unnormalised) z
    Eigen::MatrixXd increments;  // T x 2, raw teacher increments [Delta F_frog (N), Delta v_b (m/s)]
};

struct TrainingData {
    char string = 'A';
    std::uint64_t seed = 0;
    std::string mapIdentity;     // what map the labels came from (string, window, content hash)
    std::vector<Trajectory> trajectories;
    std::size_t sampleCount() const;
};

} // namespace arco
