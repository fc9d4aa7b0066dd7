#pragma once
// The gated recurrent controller (paper Fig. "archgru"): a standard GRU of 17 units in the
// cuDNN/PyTorch form, with separate input-side and recurrent-side bias vectors for every gate, and
// a linear readout. Both gates see the input and the carried state, so the state can decide how
// much of itself survives the next step.
//
//   r = sigmoid(W_ir z + b_ir + W_hr h + b_hr)            reset gate
//   u = sigmoid(W_iu z + b_iu + W_hu h + b_hu)            update gate ("z" in PyTorch)
//   n = tanh(W_in z + b_in + r * (W_hn h + b_hn))         candidate
//   h' = (1 - u) * n + u * h                              u -> 1 keeps the old state
//   y = W_o h' + b_o
//
// Parameters (17 units): 3*(7*17) + 3*(17*17) + 2*3*17 + (17*2 + 2) = 1362. Blocks, in order, with
// the three gates stacked [reset; update; candidate] so each side is one matrix product:
// "W_i" (51 x 7), "W_h" (51 x 17), "b_i" (51), "b_h" (51), "W_o" (2 x 17), "b_o" (2).
// Multiply-accumulates per step: the weights, 357 + 867 + 34 = 1258.

#include "learning/models/ModelBase.h"

namespace arco::models {

class Gru final : public ModelBase {
public:
    static constexpr int kPaperUnits = 17;
    // The update gate's input-side bias at initialisation. +1 makes u = sigmoid(1) = 0.73, so a
    // fresh network carries most of its state from step to step (the GRU counterpart of the LSTM's
    // forget-gate bias of 1, Jozefowicz et al. 2015); every other bias starts at zero.
    static constexpr double kUpdateGateBias = 1.0;

    explicit Gru(int units = kPaperUnits, int inputs = kModelInputs);

    Architecture architecture() const override { return Architecture::Gru; }
    void initialise(std::mt19937_64& rng) override;

    Eigen::MatrixXd forwardBatch(const Eigen::MatrixXd& x, int batchSize) override;
    void backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) override;

    void resetState() override { state_.setZero(); }
    void step(const double* input, double* output) override;
    long macsPerStep() const override;

private:
    int units_;
    BlockRef wi_, wh_, bi_, bh_, wo_, bo_;

    // Training caches, feature-major, column t*B + b (see ModelBase.h).
    Eigen::MatrixXd x_;         // 7 x N
    Eigen::MatrixXd gi_;        // 3n x N: input side W_i z + b_i of all three gates
    Eigen::MatrixXd hn_;        // n x N: W_hn h + b_hn, kept for the candidate's gradient
    Eigen::MatrixXd r_, u_, n_; // n x N gate and candidate values
    Eigen::MatrixXd h_;         // n x (B + N): B zero columns (the reset state), then h after each step
    Eigen::MatrixXd ghStep_;    // 3n x B: recurrent side of one step
    // Backward scratch.
    Eigen::MatrixXd dh_;        // n x N: dL/dh from the readout, then with the carried part added
    Eigen::MatrixXd dgi_, dgh_; // 3n x N: dL/d(input side), dL/d(recurrent side) of the gates
    Eigen::MatrixXd carry_;     // n x B: dL/dh_{t-1} through the recurrence

    // Inference state and scratch, sized at construction.
    Eigen::VectorXd state_, giStep_, ghStepVec_, rStep_, uStep_;
};

} // namespace arco::models
