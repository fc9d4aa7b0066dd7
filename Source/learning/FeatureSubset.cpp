#include "learning/FeatureSubset.h"

#include <stdexcept>
#include <string>

#include "learning/Architecture.h"

namespace arco {

namespace {

constexpr FeatureGroup kGroups[] = {FeatureGroup::StringState, FeatureGroup::PreviousCommands,
                                    FeatureGroup::StrokePosition};

bool inGroup(int column, FeatureGroup group)
{
    switch (group) {
    case FeatureGroup::StringState:
        return column == kRegimeLabel || column == kStick || column == kFrequencyError || column == kAmplitudeError;
    case FeatureGroup::PreviousCommands: return column == kFrogForce || column == kBowSpeed;
    case FeatureGroup::StrokePosition: return column == kStroke;
    }
    return false;
}

} // namespace

std::string_view featureGroupId(FeatureGroup group)
{
    switch (group) {
    case FeatureGroup::StringState: return "state";
    case FeatureGroup::PreviousCommands: return "commands";
    case FeatureGroup::StrokePosition: return "position";
    }
    return "state";
}

std::string_view featureGroupName(FeatureGroup group)
{
    switch (group) {
    case FeatureGroup::StringState: return "the four string-state inputs (r, eta, Delta f, Delta A)";
    case FeatureGroup::PreviousCommands: return "the previous commands (F_frog, v_b)";
    case FeatureGroup::StrokePosition: return "the stroke position s";
    }
    return "";
}

bool featureGroupFromId(std::string_view id, FeatureGroup& group)
{
    for (FeatureGroup g : kGroups)
        if (featureGroupId(g) == id) {
            group = g;
            return true;
        }
    return false;
}

std::vector<int> allFeatures()
{
    std::vector<int> all;
    for (int c = 0; c < kFeatureCount; ++c)
        all.push_back(c);
    return all;
}

std::vector<int> featuresWithout(FeatureGroup group)
{
    std::vector<int> kept;
    for (int c = 0; c < kFeatureCount; ++c)
        if (!inGroup(c, group))
            kept.push_back(c);
    return kept;
}

TrainingData selectFeatures(const TrainingData& data, const std::vector<int>& columns)
{
    if (columns.empty())
        throw std::invalid_argument("selectFeatures: no feature column left");
    for (int c : columns)
        if (c < 0 || c >= kFeatureCount)
            throw std::invalid_argument("selectFeatures: column " + std::to_string(c) + " is not a feature of z");
    TrainingData out = data;
    for (Trajectory& t : out.trajectories) {
        Eigen::MatrixXd x(t.features.rows(), static_cast<Eigen::Index>(columns.size()));
        for (std::size_t k = 0; k < columns.size(); ++k)
            x.col(static_cast<Eigen::Index>(k)) = t.features.col(columns[k]);
        t.features = std::move(x);
    }
    return out;
}

SubsetController::SubsetController(std::unique_ptr<SequenceModel> model, std::vector<int> columns, Normalizer inputs,
                                   Normalizer outputs)
    : model_(std::move(model)), columns_(std::move(columns)), inputs_(std::move(inputs)), outputs_(std::move(outputs)),
      in_(columns_.size())
{
    const auto n = static_cast<int>(columns_.size());
    if (!model_ || model_->inputCount() != n || inputs_.columns() != n || outputs_.columns() != kModelOutputs)
        throw std::invalid_argument("SubsetController: the model, the column list and the normalisers must agree (" +
                                    std::to_string(n) + " inputs, 2 outputs)");
    for (int c : columns_)
        if (c < 0 || c >= kFeatureCount)
            throw std::invalid_argument("SubsetController: column " + std::to_string(c) + " is not a feature of z");
    model_->resetState();
}

ControlIncrement SubsetController::decide(const ControlFeatures& features, const ControlContext&)
{
    for (std::size_t k = 0; k < columns_.size(); ++k)
        in_[k] = features[static_cast<std::size_t>(columns_[k])];
    inputs_.apply(in_.data(), in_.data());
    double out[kModelOutputs];
    model_->step(in_.data(), out);
    outputs_.invert(out, out);
    return {out[0], out[1]};
}

} // namespace arco
