#pragma once
// A trained network as a bow controller: z-score the features, step the model (carrying its state
// across control steps), undo the output scaling. No allocation in decide(): safe inside the
// plugin's audio callback. The model is reset at the start of every stroke.

#include <memory>

#include "control/BowController.h"
#include "learning/Normalizer.h"
#include "learning/SequenceModel.h"

namespace arco {

// The z-scoring a model was trained with: the training split's normalisers of its 7 inputs and
// 2 outputs (learning/Normalizer, the one normalisation).
struct ModelScaling {
    Normalizer inputs, outputs;
};

class NeuralController final : public BowController {
public:
    NeuralController(std::unique_ptr<SequenceModel> model, const ModelScaling& scaling);

    void reset() override { model_->resetState(); }
    ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) override;

    const SequenceModel& model() const { return *model_; }
    SequenceModel& model() { return *model_; }
    const ModelScaling& scaling() const { return scaling_; }

private:
    std::unique_ptr<SequenceModel> model_;
    ModelScaling scaling_;
};

} // namespace arco
