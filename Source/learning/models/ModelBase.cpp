#include "learning/models/ModelBase.h"

#include <stdexcept>
#include <string>

namespace arco::models {

void ModelBase::beginForward(const Eigen::MatrixXd& x, int batchSize)
{
    checkBatchShape(x, batchSize, inputs_);
    batch_ = batchSize;
    steps_ = static_cast<int>(x.rows() / batchSize);
}

void ModelBase::setInputCount(int inputs)
{
    if (inputs < 1)
        throw std::invalid_argument("a model needs at least one input, got " + std::to_string(inputs));
    inputs_ = inputs;
}

void ModelBase::beginBackward(const Eigen::MatrixXd& dLossdY, const Eigen::VectorXd& gradient) const
{
    if (batch_ == 0)
        throw std::logic_error("backward: no forward pass to differentiate");
    if (dLossdY.rows() != columns() || dLossdY.cols() != kModelOutputs)
        throw std::invalid_argument("backward: dLossdY must be " + std::to_string(columns()) +
                                    " x 2, as the last forward");
    checkGradientSize(gradient, parameterCount());
}

} // namespace arco::models
