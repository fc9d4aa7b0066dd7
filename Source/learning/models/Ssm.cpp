#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include "learning/models/Ssm.h"

#include <cmath>
#include <stdexcept>

#include "learning/models/Activations.h"

namespace arco::models {

Ssm::Ssm(int heads, int stateWidth, int encoderWidth, int inputs)
    : heads_(heads), stateWidth_(stateWidth), encoderWidth_(encoderWidth)
{
    setInputCount(inputs);
    if (heads < 1 || stateWidth < 1 || encoderWidth < 1)
        throw std::invalid_argument("Ssm needs at least one head, one state and one encoder unit");
    const int K = heads, S = stateWidth, E = encoderWidth;
    we_ = layout_.add("W_e", E, inputs_);
    be_ = layout_.add("b_e", E, 1);
    wu_ = layout_.add("W_u", K, E);
    wd_ = layout_.add("W_d", K, E);
    bd_ = layout_.add("b_d", K, 1);
    alog_ = layout_.add("a_log", S, K);
    wb_ = layout_.add("W_B", K * S, E);
    bb_ = layout_.add("b_B", K * S, 1);
    wc_ = layout_.add("W_C", K * S, E);
    bc_ = layout_.add("b_C", K * S, 1);
    wo_ = layout_.add("W_o", kModelOutputs, K + E);
    bo_ = layout_.add("b_o", kModelOutputs, 1);
    allocateParameters();
    state_ = Eigen::VectorXd::Zero(K * S);
    readoutStep_ = Eigen::VectorXd::Zero(K + E);
    uStep_ = Eigen::VectorXd::Zero(K);
    dtStep_ = Eigen::VectorXd::Zero(K);
    bStep_ = Eigen::VectorXd::Zero(K * S);
    cStep_ = Eigen::VectorXd::Zero(K * S);
    aStep_ = Eigen::VectorXd::Zero(K * S);
    abarStep_ = Eigen::VectorXd::Zero(K * S);
}

void Ssm::initialise(std::mt19937_64& rng)
{
    const int K = heads_, S = stateWidth_;
    parameters_.setZero();
    glorotUniform(view(parameters_, we_), rng);
    glorotUniform(view(parameters_, wu_), rng);
    glorotUniform(view(parameters_, wd_), rng);
    MatrixView wb = view(parameters_, wb_), wc = view(parameters_, wc_);
    for (int k = 0; k < K; ++k)  // per head, as the GRU's gates: each head's B and C is its own map
        glorotUniform(headRows(wb, k), rng);
    for (int k = 0; k < K; ++k)
        glorotUniform(headRows(wc, k), rng);
    glorotUniform(view(parameters_, wo_), rng);

    MatrixView alog = view(parameters_, alog_);
    for (int k = 0; k < K; ++k)
        for (int n = 0; n < S; ++n)
            alog(n, k) = std::log(static_cast<double>(n + 1));
    VectorView bd = vectorView(parameters_, bd_);
    for (int k = 0; k < K; ++k) {
        const double share = K > 1 ? static_cast<double>(k) / static_cast<double>(K - 1) : 0.0;
        const double dt = kFastStep * std::pow(kSlowStep / kFastStep, share);
        bd(k) = std::log(std::expm1(dt));  // the inverse of the softplus
    }
}

void Ssm::decayRates(Eigen::VectorXd& a) const { a.array() = -vectorView(parameters_, alog_).array().exp(); }

Eigen::MatrixXd Ssm::forwardBatch(const Eigen::MatrixXd& x, int batchSize)
{
    beginForward(x, batchSize);
    const int K = heads_, E = encoderWidth_, B = batch_, N = columns();

    x_ = x.transpose();
    readoutIn_.resize(K + E, N);
    auto e = readoutIn_.bottomRows(E);
    e.noalias() = view(parameters_, we_) * x_;
    e.colwise() += vectorView(parameters_, be_);
    e.array() = tanhViaExp(e.array());

    // Everything selected by the input, for every step at once.
    u_.noalias() = view(parameters_, wu_) * e;
    dtPre_.noalias() = view(parameters_, wd_) * e;
    dtPre_.colwise() += vectorView(parameters_, bd_);
    dt_ = dtPre_.unaryExpr([](double v) { return softplus(v); });
    dtU_.array() = dt_.array() * u_.array();
    b_.noalias() = view(parameters_, wb_) * e;
    b_.colwise() += vectorView(parameters_, bb_);
    c_.noalias() = view(parameters_, wc_) * e;
    c_.colwise() += vectorView(parameters_, bc_);
    decayRates(a_);

    // Abar = exp(dt A), and the state's input dt u B written where the state will be, so that the
    // scan is a single multiply-add per element.
    abar_.resize(K * stateWidth_, N);
    s_.resize(K * stateWidth_, B + N);
    s_.leftCols(B).setZero();
    for (int k = 0; k < K; ++k) {
        headRows(abar_, k).noalias() = a_.segment(k * stateWidth_, stateWidth_) * dt_.row(k);
        headRows(s_, k).rightCols(N).array() = headRows(b_, k).array().rowwise() * dtU_.row(k).array();
    }
    abar_.array() = abar_.array().exp();
    for (int t = 0; t < steps_; ++t) {
        const int c = t * B;
        s_.middleCols(c + B, B).array() += abar_.middleCols(c, B).array() * s_.middleCols(c, B).array();
    }
    for (int k = 0; k < K; ++k)
        readoutIn_.row(k).array() = (headRows(c_, k).array() * headRows(s_, k).rightCols(N).array()).colwise().sum();

    Eigen::MatrixXd y(N, kModelOutputs);
    y.noalias() = readoutIn_.transpose() * view(parameters_, wo_).transpose();
    y.rowwise() += vectorView(parameters_, bo_).transpose();
    return y;
}

void Ssm::backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient)
{
    beginBackward(dLossdY, gradient);
    const int K = heads_, S = stateWidth_, E = encoderWidth_, B = batch_, N = columns();

    view(gradient, wo_).noalias() += dLossdY.transpose() * readoutIn_.transpose();
    vectorView(gradient, bo_) += dLossdY.colwise().sum().transpose();
    dReadoutIn_.noalias() = view(parameters_, wo_).transpose() * dLossdY.transpose();
    const auto dy = dReadoutIn_.topRows(K);
    auto de = dReadoutIn_.bottomRows(E);

    // Through y_k = C_k . s_k: the read vector's gradient, and the state's own (dg_, then carried).
    dC_.resize(K * S, N);
    dg_.resize(K * S, N);
    for (int k = 0; k < K; ++k) {
        headRows(dC_, k).array() = headRows(s_, k).rightCols(N).array().rowwise() * dy.row(k).array();
        headRows(dg_, k).array() = headRows(c_, k).array().rowwise() * dy.row(k).array();
    }
    for (int t = steps_ - 2; t >= 0; --t) {
        const int c = t * B;
        dg_.middleCols(c, B).array() += abar_.middleCols(c + B, B).array() * dg_.middleCols(c + B, B).array();
    }

    // dg_ is now dL/ds_t. Through Abar = exp(dt A): dL/d(dt A) = dg * s_{t-1} * Abar.
    dp_.array() = dg_.array() * s_.leftCols(N).array() * abar_.array();
    dDt_.resize(K, N);
    dU_.resize(K, N);
    dB_.resize(K * S, N);
    da_.resize(K * S);
    for (int k = 0; k < K; ++k) {
        // Through the input dt u B: dL/d(dt u) is dg . B over the head's states (kept in dU_ for now).
        dU_.row(k).array() = (headRows(dg_, k).array() * headRows(b_, k).array()).colwise().sum();
        dDt_.row(k).noalias() = a_.segment(k * S, S).transpose() * headRows(dp_, k);
        dDt_.row(k).array() += dU_.row(k).array() * u_.row(k).array();
        dU_.row(k).array() *= dt_.row(k).array();
        headRows(dB_, k).array() = headRows(dg_, k).array().rowwise() * dtU_.row(k).array();
        da_.segment(k * S, S).noalias() = headRows(dp_, k) * dt_.row(k).transpose();
    }
    vectorView(gradient, alog_).array() += da_.array() * a_.array();  // dA / da_log = A
    dDt_.array() *= sigmoid(dtPre_.array());                         // the softplus' derivative

    const auto e = readoutIn_.bottomRows(E);
    view(gradient, wu_).noalias() += dU_ * e.transpose();
    view(gradient, wd_).noalias() += dDt_ * e.transpose();
    vectorView(gradient, bd_) += dDt_.rowwise().sum();
    view(gradient, wb_).noalias() += dB_ * e.transpose();
    vectorView(gradient, bb_) += dB_.rowwise().sum();
    view(gradient, wc_).noalias() += dC_ * e.transpose();
    vectorView(gradient, bc_) += dC_.rowwise().sum();

    de.noalias() += view(parameters_, wu_).transpose() * dU_;
    de.noalias() += view(parameters_, wd_).transpose() * dDt_;
    de.noalias() += view(parameters_, wb_).transpose() * dB_;
    de.noalias() += view(parameters_, wc_).transpose() * dC_;
    de.array() *= 1.0 - e.array().square();
    view(gradient, we_).noalias() += de * x_.transpose();
    vectorView(gradient, be_) += de.rowwise().sum();
}

void Ssm::step(const double* input, double* output)
{
    // No allocation: matrix-vector products into vectors sized at construction, the encoder written
    // straight into the readout's input, elementwise updates in place.
    const int K = heads_, S = stateWidth_, E = encoderWidth_;
    auto e = readoutStep_.tail(E);
    e.noalias() = view(parameters_, we_) * ConstVectorView(input, inputs_);
    e += vectorView(parameters_, be_);
    e.array() = tanhViaExp(e.array());
    uStep_.noalias() = view(parameters_, wu_) * e;
    dtStep_.noalias() = view(parameters_, wd_) * e;
    dtStep_ += vectorView(parameters_, bd_);
    for (int k = 0; k < K; ++k)
        dtStep_(k) = softplus(dtStep_(k));
    bStep_.noalias() = view(parameters_, wb_) * e;
    bStep_ += vectorView(parameters_, bb_);
    cStep_.noalias() = view(parameters_, wc_) * e;
    cStep_ += vectorView(parameters_, bc_);
    decayRates(aStep_);
    for (int k = 0; k < K; ++k) {
        auto s = state_.segment(k * S, S).array();
        auto abar = abarStep_.segment(k * S, S).array();
        abar = (aStep_.segment(k * S, S).array() * dtStep_(k)).exp();
        s = bStep_.segment(k * S, S).array() * (dtStep_(k) * uStep_(k)) + abar * s;
        readoutStep_(k) = (cStep_.segment(k * S, S).array() * s).sum();
    }
    VectorView y(output, kModelOutputs);
    y.noalias() = view(parameters_, wo_) * readoutStep_;
    y += vectorView(parameters_, bo_);
}

long Ssm::macsPerStep() const
{
    const long weights = static_cast<long>(we_.size() + wu_.size() + wd_.size() + wb_.size() + wc_.size() + wo_.size());
    return weights + static_cast<long>(heads_) * (4L * stateWidth_ + 1L);
}

} // namespace arco::models
