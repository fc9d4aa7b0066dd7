#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include "learning/models/Mlp.h"

#include <stdexcept>
#include <string>

#include "learning/models/Activations.h"

namespace arco::models {

Mlp::Mlp(std::vector<int> hiddenWidths, int inputs)
{
    setInputCount(inputs);
    // No hidden layer is allowed: the readout alone is the linear map of Table "capacity".
    for (int width : hiddenWidths)
        if (width < 1)
            throw std::invalid_argument("Mlp hidden widths must be positive, got " + std::to_string(width));
    int in = inputs_;
    for (std::size_t l = 0; l < hiddenWidths.size(); ++l) {
        const std::string prefix = "layer" + std::to_string(l + 1) + ".";
        const int out = hiddenWidths[l];
        layers_.push_back({layout_.add(prefix + "W", out, in), layout_.add(prefix + "b", out, 1)});
        stepHidden_.push_back(Eigen::VectorXd::Zero(out));
        in = out;
    }
    layers_.push_back({layout_.add("readout.W", kModelOutputs, in), layout_.add("readout.b", kModelOutputs, 1)});
    allocateParameters();
    activations_.resize(layers_.size() + 1);
    deltas_.resize(layers_.size());
}

void Mlp::initialise(std::mt19937_64& rng)
{
    parameters_.setZero();  // biases start at zero
    for (const Layer& layer : layers_)
        glorotUniform(view(parameters_, layer.w), rng);
}

Eigen::MatrixXd Mlp::forwardBatch(const Eigen::MatrixXd& x, int batchSize)
{
    beginForward(x, batchSize);
    activations_[0] = x.transpose();
    const std::size_t last = layers_.size() - 1;
    for (std::size_t l = 0; l < layers_.size(); ++l) {
        Eigen::MatrixXd& a = activations_[l + 1];
        a.noalias() = view(parameters_, layers_[l].w) * activations_[l];
        a.colwise() += vectorView(parameters_, layers_[l].b);
        if (l != last)
            a = tanhViaExp(a.array());
    }
    return activations_.back().transpose();
}

void Mlp::backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient)
{
    beginBackward(dLossdY, gradient);
    std::size_t l = layers_.size() - 1;
    deltas_[l] = dLossdY.transpose();  // the readout is linear
    for (;;) {
        const Layer& layer = layers_[l];
        view(gradient, layer.w).noalias() += deltas_[l] * activations_[l].transpose();
        vectorView(gradient, layer.b) += deltas_[l].rowwise().sum();
        if (l == 0)
            break;
        // Through W, then through the tanh of layer l - 1 (whose output is activations_[l]).
        deltas_[l - 1].noalias() = view(parameters_, layer.w).transpose() * deltas_[l];
        deltas_[l - 1].array() *= 1.0 - activations_[l].array().square();
        --l;
    }
}

void Mlp::step(const double* input, double* output)
{
    // No allocation: every product writes into a vector sized at construction (stepHidden_) or into
    // the caller's output, and Eigen's matrix-vector kernel reads contiguous operands in place.
    const double* in = input;
    Eigen::Index inSize = inputs_;
    for (std::size_t l = 0; l + 1 < layers_.size(); ++l) {
        Eigen::VectorXd& h = stepHidden_[l];
        h.noalias() = view(parameters_, layers_[l].w) * ConstVectorView(in, inSize);
        h += vectorView(parameters_, layers_[l].b);
        h = tanhViaExp(h.array());
        in = h.data();
        inSize = h.size();
    }
    VectorView y(output, kModelOutputs);
    y.noalias() = view(parameters_, layers_.back().w) * ConstVectorView(in, inSize);
    y += vectorView(parameters_, layers_.back().b);
}

long Mlp::macsPerStep() const
{
    long macs = 0;
    for (const Layer& layer : layers_)
        macs += static_cast<long>(layer.w.size());
    return macs;
}

} // namespace arco::models
