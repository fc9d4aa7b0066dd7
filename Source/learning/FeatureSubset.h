#pragma once
// The feature ablation of the paper's section "Feature Ablation": a controller retrained from
// scratch on the feature vector z with one group of inputs removed, not masked at inference. The
// model is built with fewer inputs (SequenceModel::inputCount()), the data keep only the remaining
// columns, and SubsetController hands the model exactly those columns of the loop's z.

#include <memory>
#include <string_view>
#include <vector>

#include "control/BowController.h"
#include "learning/Normalizer.h"
#include "learning/SequenceModel.h"
#include "learning/TrainingData.h"

namespace arco {

// The three groups of Table "ablation".
enum class FeatureGroup {
    StringState,       // the four string-state inputs r, eta, Delta f, Delta A
    PreviousCommands,  // F_frog and v_b of the step just played
    StrokePosition,    // s
};

std::string_view featureGroupId(FeatureGroup group);  // state, commands, position
std::string_view featureGroupName(FeatureGroup group);  // "the four string-state inputs", ...
bool featureGroupFromId(std::string_view id, FeatureGroup& group);

// All seven columns of z, 0..6 (the full model).
std::vector<int> allFeatures();
// The columns of z (FeatureIndex) that remain when `group` is removed, ascending.
std::vector<int> featuresWithout(FeatureGroup group);

// The data with only these feature columns (in the order given); labels unchanged. Throws
// std::invalid_argument for an empty list or a column outside z.
TrainingData selectFeatures(const TrainingData& data, const std::vector<int>& columns);

// A network trained on a subset of z as a bow controller: picks the columns, z-scores them with the
// trainer's input normaliser, steps the model, undoes the output scaling. Fixed-size storage, no
// allocation in decide(). The model is reset at the start of every stroke.
class SubsetController final : public BowController {
public:
    // Throws std::invalid_argument unless the model reads columns.size() inputs and the normalisers
    // have that many columns and 2.
    SubsetController(std::unique_ptr<SequenceModel> model, std::vector<int> columns, Normalizer inputs,
                     Normalizer outputs);

    void reset() override { model_->resetState(); }
    ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) override;

    const SequenceModel& model() const { return *model_; }

private:
    std::unique_ptr<SequenceModel> model_;
    std::vector<int> columns_;
    Normalizer inputs_, outputs_;
    std::vector<double> in_;  // sized at construction
};

} // namespace arco
