#pragma once
// The state-space controller (paper Fig. "archmamba"): a selective state-space model in the style
// of Mamba, whose transition is selected by the input at every step, with the state carried in two
// heads of width 12 (24 numbers in all). A tanh encoder of 21 units feeds the selection and the
// readout, so the model has a bounded nonlinear feedforward path as well as its memory.
//
// For each step, with input z (7) and heads k = 1..K, state width S (n = 1..S):
//   e      = tanh(W_e z + b_e)                             encoder, E units
//   u_k    = w_u,k . e                                     the head's input signal (scalar)
//   dt_k   = softplus(w_d,k . e + b_d,k)                   selective step size, > 0
//   A_k    = -exp(a_log,k)                                 learned diagonal decay rates, < 0 (S)
//   B_k    = W_B,k e + b_B,k,  C_k = W_C,k e + b_C,k       input-selected write and read (S each)
//   Abar_k = exp(dt_k A_k)                                 zero-order hold of the decay, in (0, 1)
//   s_k    = Abar_k * s_k + dt_k u_k B_k                   elementwise; the state
//   y_k    = C_k . s_k
//   out    = W_o [y_1 .. y_K, e] + b_o
// Stable by construction: every transition factor lies in (0, 1) whatever the weights. The usual
// skip D u of an SSM is left out because the readout already sees e, of which u_k is a linear
// function, so D would be redundant. u_k has no bias, as in Mamba, where the signal entering the
// scan is a bias-free projection. With those two choices E = 21 gives exactly the paper's 1382.
//
// Parameters: 8E + K(2E + 1 + S) + 2K(S E + S) + 2(K + E) + 2. The paper's K = 2, S = 12, E = 21:
//   W_e 147 + b_e 21 + W_u 42 + W_d 42 + b_d 2 + a_log 24 + W_B 504 + b_B 24 + W_C 504 + b_C 24
//   + W_o 46 + b_o 2 = 1382.
// Blocks, in order: "W_e" (E x 7), "b_e" (E), "W_u" (K x E), "W_d" (K x E), "b_d" (K),
// "a_log" (S x K, column k is head k), "W_B" (KS x E, rows [head 1; head 2; ..]), "b_B" (KS),
// "W_C" (KS x E), "b_C" (KS), "W_o" (2 x (K + E), columns [y_1 .. y_K, e]), "b_o" (2).
// Multiply-accumulates per step: the weights (1285) plus the recurrence's K(4S + 1) = 98 products
// that are not weights (dt A, dt u, (dt u) B, Abar s, C . s): 1383. (The paper's Table "archcost"
// gives 1920 for its state-space model, 592 of them not weights; it does not give that design,
// only its parameter count, which this one matches.)
//
// Initialisation: Glorot-uniform weights (W_B and W_C per head); a_log,n = log(n) for n = 1..S
// (the S4D-real decays A_n = -n); b_d sets the step size of a fresh network log-spaced from
// kFastStep (head 1) to kSlowStep (head K), so the heads start with memories from under one step
// to about a hundred; every other bias zero.

#include "learning/models/ModelBase.h"

namespace arco::models {

class Ssm final : public ModelBase {
public:
    static constexpr int kPaperHeads = 2;
    static constexpr int kPaperStateWidth = 12;
    static constexpr int kPaperEncoderWidth = 21;  // the width that brings the total to 1382
    static constexpr double kFastStep = 0.1;       // the upper end of Mamba's default step range
    static constexpr double kSlowStep = 0.01;

    explicit Ssm(int heads = kPaperHeads, int stateWidth = kPaperStateWidth, int encoderWidth = kPaperEncoderWidth,
                 int inputs = kModelInputs);

    Architecture architecture() const override { return Architecture::Ssm; }
    void initialise(std::mt19937_64& rng) override;

    Eigen::MatrixXd forwardBatch(const Eigen::MatrixXd& x, int batchSize) override;
    void backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) override;

    void resetState() override { state_.setZero(); }
    void step(const double* input, double* output) override;
    long macsPerStep() const override;

private:
    // The rows of head k in a (K S)-row matrix.
    template <typename M>
    auto headRows(M& m, int k) const
    {
        return m.middleRows(k * stateWidth_, stateWidth_);
    }
    // A = -exp(a_log), stacked like the rows of W_B.
    void decayRates(Eigen::VectorXd& a) const;

    int heads_, stateWidth_, encoderWidth_;
    BlockRef we_, be_, wu_, wd_, bd_, alog_, wb_, bb_, wc_, bc_, wo_, bo_;

    // Training caches (feature-major, column t*B + b).
    Eigen::MatrixXd x_;         // 7 x N
    Eigen::MatrixXd readoutIn_; // (K + E) x N: [y; e], what W_o reads; e is bottomRows(E)
    Eigen::MatrixXd u_;         // K x N
    Eigen::MatrixXd dtPre_;     // K x N: w_d . e + b_d (before the softplus)
    Eigen::MatrixXd dt_;        // K x N
    Eigen::MatrixXd dtU_;       // K x N: dt u
    Eigen::MatrixXd b_, c_;     // KS x N
    Eigen::MatrixXd abar_;      // KS x N
    Eigen::MatrixXd s_;         // KS x (B + N): B zero columns (the reset state), then s after each step
    Eigen::VectorXd a_;         // KS: A of the last forward pass
    // Backward scratch.
    Eigen::MatrixXd dReadoutIn_, dg_, dp_, dB_, dC_;  // (K + E) x N, then KS x N
    Eigen::MatrixXd dDt_, dU_;                        // K x N
    Eigen::VectorXd da_;                              // KS

    // Inference, sized at construction.
    Eigen::VectorXd state_, readoutStep_, uStep_, dtStep_, bStep_, cStep_, aStep_, abarStep_;
};

} // namespace arco::models
