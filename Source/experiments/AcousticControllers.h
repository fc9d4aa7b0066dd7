#pragma once
// The four trained controllers per string that the paper pools its 72 acoustic renderings over
// (the four architectures of its Table "ablation": MLP, GRU, minimal GRU, state-space model). The
// shipped files carry the MLP and the GRU; the other two are trained by selectByBoardScore
// (experiments/BoardSelection.h), the shipped files' own procedure.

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

} // namespace arco
