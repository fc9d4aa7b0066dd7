#pragma once
// The minimal gated controller (paper Figs. "archmingru", "archdeep2", "archdeep3"): a minGRU
// whose gate and candidate are computed from the layer's input alone, never from its state, so the
// state cannot influence how much of itself survives. Stackable: layer l > 1 reads the hidden state
// of layer l - 1; a linear readout reads the top layer.
//
//   g_t  = sigmoid(W_g x_t + b_g)                     gate (z_t, W_z in the minGRU paper)
//   c_t  = W_c x_t + b_c                              candidate, linear (h~_t, W_h there)
//   h_t  = (1 - g_t) * h_{t-1} + g_t * c_t            g -> 1 takes the candidate
//   y_t  = W_o h_t + b_o                              (h of the top layer)
//
// Parameters, layer widths w_l and inputs i_1 = 7, i_l = w_{l-1}:
//   sum_l 2 (i_l w_l + w_l) + 2 w_L + 2
//   1 x 76: 2*(7*76+76) + 76*2 + 2 = 1370
//   2 x 22: 2*(7*22+22) + 2*(22*22+22) + 22*2 + 2 = 1410
//   3 x 16: 2*(7*16+16) + 2*2*(16*16+16) + 16*2 + 2 = 1378
// Blocks, in order: per layer "layer<l>.W_g" (w x i), "layer<l>.b_g", "layer<l>.W_c" (w x i),
// "layer<l>.b_c"; then "W_o" (2 x w), "b_o" (2).
// Multiply-accumulates per step: the weights (1216, 1320, 1280 for the three paper variants).
//
// Because no gate sees the state, the whole input side of a layer over a sequence is two matrix
// products and the recurrence is an elementwise scan; training is cheap.

#include <vector>

#include "learning/models/ModelBase.h"

namespace arco::models {

class MinGru final : public ModelBase {
public:
    // The gate bias at initialisation: sigmoid(-1) = 0.27, so a fresh layer keeps 73% of its state
    // per step, the same carry as the GRU's update-gate bias of +1 (Gru.h); other biases start at 0.
    static constexpr double kGateBias = -1.0;

    // layers in 1..3 (the paper's MinGru, MinGru2, MinGru3), width >= 1 units per layer.
    MinGru(int layers, int width, int inputs = kModelInputs);

    Architecture architecture() const override;
    void initialise(std::mt19937_64& rng) override;

    Eigen::MatrixXd forwardBatch(const Eigen::MatrixXd& x, int batchSize) override;
    void backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) override;

    void resetState() override;
    void step(const double* input, double* output) override;
    long macsPerStep() const override;

    int layerCount() const { return static_cast<int>(layers_.size()); }
    int width() const { return width_; }

private:
    struct Layer {
        int inputs = 0;
        BlockRef wg, bg, wc, bc;
        // Training caches (feature-major, column t*B + b): gate, candidate, and h with B leading zero
        // columns for the reset state; then the backward scratch.
        Eigen::MatrixXd gate, candidate, h;
        Eigen::MatrixXd dGatePre, dCandidate, dh;
        // Inference, sized at construction.
        Eigen::VectorXd gateStep, candidateStep, state;
    };

    // What layer l reads over the last forward pass: the input, or the lower layer's h.
    Eigen::Ref<const Eigen::MatrixXd> layerInput(std::size_t l) const;

    int width_;
    std::vector<Layer> layers_;
    BlockRef wo_, bo_;
    Eigen::MatrixXd x_;      // 7 x N
    Eigen::MatrixXd carry_;  // w x B: dL/dh_{t-1} through the scan
};

} // namespace arco::models
