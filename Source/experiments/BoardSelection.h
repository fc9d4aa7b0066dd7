#pragma once
// Choosing a trained controller among seeds by its board score, the rule that chose the shipped
// controllers (Resources/controllers/README.md). The experiments that need architectures the project
// does not ship (minimal GRU, state-space model) train them here by that same rule.

#include <array>
#include <functional>
#include <vector>

#include "experiments/RobustnessShared.h"

namespace arco {

// Seeds 1 .. candidates of `architecture` on each string (data[k] for
// kOpenStrings[k]), each scored by the board score (mean % Helmholtz over the four starts at the
// nominal alpha_tip); the best per string is kept, the rule that chose the shipped controllers
// (Resources/controllers/README.md). Returns one network per string and architecture given.
// progress() after every fit; allCandidates (optional) receives every fit with its four episodes.
std::vector<TrainedNetwork> selectByBoardScore(const std::array<TrainingData, 4>& data,
                                               const std::vector<Architecture>& architectures, int candidates,
                                               unsigned threads, const std::function<void()>& progress = {},
                                               std::vector<TrainedNetwork>* allCandidates = nullptr);

} // namespace arco
