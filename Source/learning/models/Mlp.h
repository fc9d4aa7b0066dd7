#pragma once
// The feedforward controller of the paper's "Training" section: 7 -> 32 -> 32 -> 2, tanh hidden
// layers, linear output. It has no state; each control step is mapped on its own.
//
//   h1 = tanh(W1 z + b1),  h2 = tanh(W2 h1 + b2),  y = W3 h2 + b3
//
// Parameters (paper default): 7*32+32 + 32*32+32 + 32*2+2 = 1378. Blocks, in order:
// "layer1.W" (32 x 7), "layer1.b", "layer2.W" (32 x 32), "layer2.b", "readout.W" (2 x 32),
// "readout.b". Multiply-accumulates per step: the weights, 224 + 1024 + 64 = 1312.
// Other hidden widths (and depths) are accepted for capacity studies.

#include <vector>

#include "learning/models/ModelBase.h"

namespace arco::models {

class Mlp final : public ModelBase {
public:
    static constexpr int kPaperHidden = 32;
    explicit Mlp(std::vector<int> hiddenWidths = {kPaperHidden, kPaperHidden}, int inputs = kModelInputs);

    Architecture architecture() const override { return Architecture::Mlp; }
    void initialise(std::mt19937_64& rng) override;

    // Rows are independent, so batchSize only has to divide the row count.
    Eigen::MatrixXd forwardBatch(const Eigen::MatrixXd& x, int batchSize) override;
    void backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) override;

    void resetState() override {}
    void step(const double* input, double* output) override;
    long macsPerStep() const override;

private:
    struct Layer {
        BlockRef w, b;
    };
    std::vector<Layer> layers_;  // the hidden layers, then the readout

    // Training caches (feature-major): activations_[0] is the input, activations_[l] the output of
    // layer l. deltas_[l] is dL/d(pre-activation) of layer l. Reused while the batch shape holds.
    std::vector<Eigen::MatrixXd> activations_;
    std::vector<Eigen::MatrixXd> deltas_;

    // Inference: one vector per hidden layer, sized at construction.
    std::vector<Eigen::VectorXd> stepHidden_;
};

} // namespace arco::models
