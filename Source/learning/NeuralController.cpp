#include "learning/NeuralController.h"

#include <cmath>
#include <stdexcept>

namespace arco {

NeuralController::NeuralController(std::unique_ptr<SequenceModel> model, const ModelScaling& scaling)
    : model_(std::move(model)), scaling_(scaling)
{
    if (!model_)
        throw std::invalid_argument("NeuralController needs a model");
    for (double s : scaling_.inputStd)
        if (!(s > 0.0) || !std::isfinite(s))
            throw std::invalid_argument("input scaling must be positive and finite");
    for (double s : scaling_.outputStd)
        if (!(s > 0.0) || !std::isfinite(s))
            throw std::invalid_argument("output scaling must be positive and finite");
    model_->resetState();
}

ControlIncrement NeuralController::decide(const ControlFeatures& features, const ControlContext&)
{
    double in[kModelInputs];
    for (int k = 0; k < kModelInputs; ++k)
        in[k] = (features[static_cast<std::size_t>(k)] - scaling_.inputMean[k]) / scaling_.inputStd[k];
    double out[kModelOutputs];
    model_->step(in, out);
    return {out[0] * scaling_.outputStd[0] + scaling_.outputMean[0], out[1] * scaling_.outputStd[1] + scaling_.outputMean[1]};
}

} // namespace arco
