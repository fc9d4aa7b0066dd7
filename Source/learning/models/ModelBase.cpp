#include "learning/models/ModelBase.h"

#include <stdexcept>
#include <string>

namespace arco::models {

void ModelBase::beginForward(const Eigen::MatrixXd& x, int batchSize)
{
    checkBatchShape(x, batchSize, kModelInputs);
    batch_ = batchSize;
    steps_ = static_cast<int>(x.rows() / batchSize);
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
