#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include "learning/models/MinGru.h"

#include <stdexcept>
#include <string>

#include "learning/models/Activations.h"

namespace arco::models {

MinGru::MinGru(int layers, int width, int inputs) : width_(width)
{
    setInputCount(inputs);
    if (layers < 1 || layers > 3)
        throw std::invalid_argument("MinGru: the architectures name 1, 2 or 3 layers, got " + std::to_string(layers));
    if (width < 1)
        throw std::invalid_argument("MinGru needs at least one unit per layer");
    layers_.resize(static_cast<std::size_t>(layers));
    for (std::size_t l = 0; l < layers_.size(); ++l) {
        const std::string prefix = "layer" + std::to_string(l + 1) + ".";
        Layer& layer = layers_[l];
        layer.inputs = inputs;
        layer.wg = layout_.add(prefix + "W_g", width, inputs);
        layer.bg = layout_.add(prefix + "b_g", width, 1);
        layer.wc = layout_.add(prefix + "W_c", width, inputs);
        layer.bc = layout_.add(prefix + "b_c", width, 1);
        layer.gateStep = Eigen::VectorXd::Zero(width);
        layer.candidateStep = Eigen::VectorXd::Zero(width);
        layer.state = Eigen::VectorXd::Zero(width);
        inputs = width;
    }
    wo_ = layout_.add("W_o", kModelOutputs, width);
    bo_ = layout_.add("b_o", kModelOutputs, 1);
    allocateParameters();
}

Architecture MinGru::architecture() const
{
    switch (layers_.size()) {
    case 1: return Architecture::MinGru;
    case 2: return Architecture::MinGru2;
    default: return Architecture::MinGru3;
    }
}

void MinGru::initialise(std::mt19937_64& rng)
{
    parameters_.setZero();
    for (const Layer& layer : layers_) {
        glorotUniform(view(parameters_, layer.wg), rng);
        glorotUniform(view(parameters_, layer.wc), rng);
        vectorView(parameters_, layer.bg).setConstant(kGateBias);
    }
    glorotUniform(view(parameters_, wo_), rng);
}

Eigen::Ref<const Eigen::MatrixXd> MinGru::layerInput(std::size_t l) const
{
    if (l == 0)
        return x_;
    return layers_[l - 1].h.rightCols(columns());
}

Eigen::MatrixXd MinGru::forwardBatch(const Eigen::MatrixXd& x, int batchSize)
{
    beginForward(x, batchSize);
    const int B = batch_, N = columns();
    x_ = x.transpose();
    for (std::size_t l = 0; l < layers_.size(); ++l) {
        Layer& layer = layers_[l];
        const Eigen::Ref<const Eigen::MatrixXd> in = layerInput(l);
        // The gate and the candidate of every step at once: neither depends on the state.
        layer.gate.noalias() = view(parameters_, layer.wg) * in;
        layer.gate.colwise() += vectorView(parameters_, layer.bg);
        layer.gate.array() = sigmoid(layer.gate.array());
        layer.candidate.noalias() = view(parameters_, layer.wc) * in;
        layer.candidate.colwise() += vectorView(parameters_, layer.bc);
        layer.h.resize(width_, B + N);
        layer.h.leftCols(B).setZero();
        for (int t = 0; t < steps_; ++t) {
            const int c = t * B;
            const auto hPrev = layer.h.middleCols(c, B).array();
            // (1 - g) hPrev + g c, written as hPrev + g (c - hPrev) (the same form as step()).
            layer.h.middleCols(c + B, B).array() =
                hPrev + layer.gate.middleCols(c, B).array() * (layer.candidate.middleCols(c, B).array() - hPrev);
        }
    }
    Eigen::MatrixXd y(N, kModelOutputs);
    y.noalias() = layers_.back().h.rightCols(N).transpose() * view(parameters_, wo_).transpose();
    y.rowwise() += vectorView(parameters_, bo_).transpose();
    return y;
}

void MinGru::backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient)
{
    beginBackward(dLossdY, gradient);
    const int B = batch_, N = columns();
    Layer& top = layers_.back();
    view(gradient, wo_).noalias() += dLossdY.transpose() * top.h.rightCols(N).transpose();
    vectorView(gradient, bo_) += dLossdY.colwise().sum().transpose();
    top.dh.noalias() = view(parameters_, wo_).transpose() * dLossdY.transpose();

    for (std::size_t l = layers_.size(); l-- > 0;) {
        Layer& layer = layers_[l];
        layer.dGatePre.resize(width_, N);
        layer.dCandidate.resize(width_, N);
        carry_.setZero(width_, B);
        for (int t = steps_ - 1; t >= 0; --t) {
            const int c = t * B;
            layer.dh.middleCols(c, B) += carry_;
            const auto g = layer.dh.middleCols(c, B).array();
            const auto gate = layer.gate.middleCols(c, B).array();
            const auto hPrev = layer.h.middleCols(c, B).array();
            layer.dGatePre.middleCols(c, B).array() =
                g * (layer.candidate.middleCols(c, B).array() - hPrev) * gate * (1.0 - gate);
            layer.dCandidate.middleCols(c, B).array() = g * gate;
            carry_.array() = g * (1.0 - gate);
        }
        const Eigen::Ref<const Eigen::MatrixXd> in = layerInput(l);
        view(gradient, layer.wg).noalias() += layer.dGatePre * in.transpose();
        vectorView(gradient, layer.bg) += layer.dGatePre.rowwise().sum();
        view(gradient, layer.wc).noalias() += layer.dCandidate * in.transpose();
        vectorView(gradient, layer.bc) += layer.dCandidate.rowwise().sum();
        if (l > 0) {
            Eigen::MatrixXd& dBelow = layers_[l - 1].dh;
            dBelow.noalias() = view(parameters_, layer.wg).transpose() * layer.dGatePre;
            dBelow.noalias() += view(parameters_, layer.wc).transpose() * layer.dCandidate;
        }
    }
}

void MinGru::resetState()
{
    for (Layer& layer : layers_)
        layer.state.setZero();
}

void MinGru::step(const double* input, double* output)
{
    // No allocation: matrix-vector products into vectors sized at construction; each layer reads
    // the one below in place.
    const double* in = input;
    Eigen::Index inSize = inputs_;
    for (Layer& layer : layers_) {
        const ConstVectorView x(in, inSize);
        layer.gateStep.noalias() = view(parameters_, layer.wg) * x;
        layer.gateStep += vectorView(parameters_, layer.bg);
        layer.gateStep.array() = sigmoid(layer.gateStep.array());
        layer.candidateStep.noalias() = view(parameters_, layer.wc) * x;
        layer.candidateStep += vectorView(parameters_, layer.bc);
        layer.state.array() += layer.gateStep.array() * (layer.candidateStep.array() - layer.state.array());
        in = layer.state.data();
        inSize = layer.state.size();
    }
    VectorView y(output, kModelOutputs);
    y.noalias() = view(parameters_, wo_) * layers_.back().state;
    y += vectorView(parameters_, bo_);
}

long MinGru::macsPerStep() const
{
    long macs = static_cast<long>(wo_.size());
    for (const Layer& layer : layers_)
        macs += static_cast<long>(layer.wg.size() + layer.wc.size());
    return macs;
}

} // namespace arco::models
