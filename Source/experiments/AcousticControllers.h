#pragma once
// The four trained controllers per string that the paper pools its 72 acoustic renderings over
// (the four architectures of its Table "ablation": MLP, GRU, minimal GRU, state-space model). The
// shipped files carry the MLP and the GRU; the other two are trained here by the shipped files' own
// procedure (Resources/controllers/README.md): seeds 1..N on the string's data set, each run from
// the four starts, the best mean Helmholtz percentage kept.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "learning/Architecture.h"
#include "learning/NeuralController.h"
#include "learning/TrainingData.h"

namespace arco {

// A trained network, as parameters: every make() is an independent controller (its own state), so
// parallel renderings never share one.
struct ControllerRecipe {
    Architecture architecture = Architecture::Mlp;
    Eigen::VectorXd parameters;
    ModelScaling scaling;
    std::string source;  // "A-mlp.json (shipped)", "trained here, seed 3 of 1-5 (score 71.2)"

    std::unique_ptr<NeuralController> make() const;
};

ControllerRecipe recipeOf(const NeuralController& controller, std::string source);

struct TrainingRequest {
    Architecture architecture = Architecture::MinGru;
    int stringIndex = 0;              // into kOpenStrings
    const TrainingData* data = nullptr;
};

// Trains every request with seeds 1..candidates (all fits in parallel on `threads`) and keeps, per
// request, the seed with the best mean Helmholtz percentage over the four starts. `progress` after
// every fit. Deterministic: each fit depends only on its data and seed.
std::vector<ControllerRecipe> trainBestOf(const std::vector<TrainingRequest>& requests, int candidates,
                                          unsigned threads, const std::function<void()>& progress = {});

} // namespace arco
