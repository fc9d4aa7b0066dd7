#include "learning/NeuralController.h"

#include <stdexcept>

namespace arco {

NeuralController::NeuralController(std::unique_ptr<SequenceModel> model, const ModelScaling& scaling)
    : model_(std::move(model)), scaling_(scaling)
{
    if (!model_)
        throw std::invalid_argument("NeuralController needs a model");
    // The normalisers themselves require a positive, finite spread.
    if (scaling_.inputs.columns() != kModelInputs || scaling_.outputs.columns() != kModelOutputs)
        throw std::invalid_argument("model scaling needs a 7-column input and a 2-column output normaliser");
    model_->resetState();
}

ControlIncrement NeuralController::decide(const ControlFeatures& features, const ControlContext&)
{
    static_assert(kFeatureCount == kModelInputs);
    double in[kModelInputs];
    scaling_.inputs.apply(features.data(), in);
    double out[kModelOutputs];
    model_->step(in, out);
    scaling_.outputs.invert(out, out);
    return {out[0], out[1]};
}

} // namespace arco
