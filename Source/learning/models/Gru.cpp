#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include "learning/models/Gru.h"

#include <stdexcept>

#include "learning/models/Activations.h"

namespace arco::models {

Gru::Gru(int units, int inputs) : units_(units)
{
    setInputCount(inputs);
    if (units < 1)
        throw std::invalid_argument("Gru needs at least one unit");
    const int gates = 3 * units;
    wi_ = layout_.add("W_i", gates, inputs_);
    wh_ = layout_.add("W_h", gates, units);
    bi_ = layout_.add("b_i", gates, 1);
    bh_ = layout_.add("b_h", gates, 1);
    wo_ = layout_.add("W_o", kModelOutputs, units);
    bo_ = layout_.add("b_o", kModelOutputs, 1);
    allocateParameters();
    state_ = Eigen::VectorXd::Zero(units);
    giStep_ = Eigen::VectorXd::Zero(gates);
    ghStepVec_ = Eigen::VectorXd::Zero(gates);
    rStep_ = Eigen::VectorXd::Zero(units);
    uStep_ = Eigen::VectorXd::Zero(units);
}

void Gru::initialise(std::mt19937_64& rng)
{
    const int n = units_;
    parameters_.setZero();
    // Glorot per gate: each gate is its own n x in map, so its fan-out is n, not 3n.
    MatrixView wi = view(parameters_, wi_), wh = view(parameters_, wh_);
    for (int g = 0; g < 3; ++g) {
        glorotUniform(wi.middleRows(g * n, n), rng);
        glorotUniform(wh.middleRows(g * n, n), rng);
    }
    glorotUniform(view(parameters_, wo_), rng);
    vectorView(parameters_, bi_).segment(n, n).setConstant(kUpdateGateBias);
}

Eigen::MatrixXd Gru::forwardBatch(const Eigen::MatrixXd& x, int batchSize)
{
    beginForward(x, batchSize);
    const int n = units_, B = batch_, N = columns();
    const auto wh = view(parameters_, wh_);
    const auto bh = vectorView(parameters_, bh_);

    x_ = x.transpose();
    gi_.noalias() = view(parameters_, wi_) * x_;  // the input side of every step at once
    gi_.colwise() += vectorView(parameters_, bi_);
    r_.resize(n, N);
    u_.resize(n, N);
    n_.resize(n, N);
    hn_.resize(n, N);
    h_.resize(n, B + N);
    h_.leftCols(B).setZero();
    ghStep_.resize(3 * n, B);

    for (int t = 0; t < steps_; ++t) {
        const int c = t * B;
        const auto hPrev = h_.middleCols(c, B);
        ghStep_.noalias() = wh * hPrev;
        ghStep_.colwise() += bh;
        r_.middleCols(c, B).array() = sigmoid(gi_.block(0, c, n, B).array() + ghStep_.topRows(n).array());
        u_.middleCols(c, B).array() = sigmoid(gi_.block(n, c, n, B).array() + ghStep_.middleRows(n, n).array());
        hn_.middleCols(c, B) = ghStep_.bottomRows(n);
        n_.middleCols(c, B).array() =
            tanhViaExp(gi_.block(2 * n, c, n, B).array() + r_.middleCols(c, B).array() * hn_.middleCols(c, B).array());
        // h = (1 - u) n + u hPrev, written as n + u (hPrev - n) (the same form as step()).
        h_.middleCols(c + B, B).array() =
            n_.middleCols(c, B).array() + u_.middleCols(c, B).array() * (hPrev.array() - n_.middleCols(c, B).array());
    }

    Eigen::MatrixXd y(N, kModelOutputs);
    y.noalias() = h_.rightCols(N).transpose() * view(parameters_, wo_).transpose();
    y.rowwise() += vectorView(parameters_, bo_).transpose();
    return y;
}

void Gru::backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient)
{
    beginBackward(dLossdY, gradient);
    const int n = units_, B = batch_, N = columns();
    const auto wo = view(parameters_, wo_);
    const auto wh = view(parameters_, wh_);

    view(gradient, wo_).noalias() += dLossdY.transpose() * h_.rightCols(N).transpose();
    vectorView(gradient, bo_) += dLossdY.colwise().sum().transpose();
    dh_.noalias() = wo.transpose() * dLossdY.transpose();

    dgi_.resize(3 * n, N);
    dgh_.resize(3 * n, N);
    carry_.setZero(n, B);
    for (int t = steps_ - 1; t >= 0; --t) {
        const int c = t * B;
        dh_.middleCols(c, B) += carry_;
        const auto g = dh_.middleCols(c, B).array();
        const auto r = r_.middleCols(c, B).array();
        const auto u = u_.middleCols(c, B).array();
        const auto cand = n_.middleCols(c, B).array();
        const auto hPrev = h_.middleCols(c, B).array();
        // Candidate pre-activation; its recurrent side is scaled by r.
        dgi_.block(2 * n, c, n, B).array() = g * (1.0 - u) * (1.0 - cand.square());
        dgh_.block(2 * n, c, n, B).array() = dgi_.block(2 * n, c, n, B).array() * r;
        // Reset gate (through r * (W_hn h + b_hn)) and update gate pre-activations; for these the
        // input and recurrent sides see the same gradient.
        dgi_.block(0, c, n, B).array() =
            dgi_.block(2 * n, c, n, B).array() * hn_.middleCols(c, B).array() * r * (1.0 - r);
        dgi_.block(n, c, n, B).array() = g * (hPrev - cand) * u * (1.0 - u);
        dgh_.block(0, c, 2 * n, B) = dgi_.block(0, c, 2 * n, B);
        if (t > 0) {
            carry_.array() = g * u;
            carry_.noalias() += wh.transpose() * dgh_.middleCols(c, B);
        }
    }

    // Weight gradients over all steps at once. h_.leftCols(N) is h_{t-1} for every column
    // (zeros for t = 0, which contribute nothing to W_h but do to b_h).
    view(gradient, wi_).noalias() += dgi_ * x_.transpose();
    vectorView(gradient, bi_) += dgi_.rowwise().sum();
    view(gradient, wh_).noalias() += dgh_ * h_.leftCols(N).transpose();
    vectorView(gradient, bh_) += dgh_.rowwise().sum();
}

void Gru::step(const double* input, double* output)
{
    // No allocation: matrix-vector products into vectors sized at construction, elementwise
    // expressions evaluated in place, the candidate written over the input-side scratch.
    const int n = units_;
    giStep_.noalias() = view(parameters_, wi_) * ConstVectorView(input, inputs_);
    giStep_ += vectorView(parameters_, bi_);
    ghStepVec_.noalias() = view(parameters_, wh_) * state_;
    ghStepVec_ += vectorView(parameters_, bh_);
    rStep_.array() = sigmoid(giStep_.head(n).array() + ghStepVec_.head(n).array());
    uStep_.array() = sigmoid(giStep_.segment(n, n).array() + ghStepVec_.segment(n, n).array());
    auto cand = giStep_.tail(n).array();
    cand = tanhViaExp(cand + rStep_.array() * ghStepVec_.tail(n).array());
    state_.array() = cand + uStep_.array() * (state_.array() - cand);
    VectorView y(output, kModelOutputs);
    y.noalias() = view(parameters_, wo_) * state_;
    y += vectorView(parameters_, bo_);
}

long Gru::macsPerStep() const { return static_cast<long>(wi_.size() + wh_.size() + wo_.size()); }

} // namespace arco::models
