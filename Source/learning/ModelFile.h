#pragma once
// The trained-controller file (JSON; see docs/controllers.md): architecture, version, the
// normalisation constants, every named parameter block, how the model was trained, and a checksum
// of all of it. A malformed, mismatched, implausible or changed file is rejected here, at load time,
// with the file and the field at fault named.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "learning/NeuralController.h"

namespace arco {

struct ModelProvenance {
    char string = 'A';
    std::uint64_t seed = 0;
    int epochs = 0;
    int bestEpoch = 0;
    double trainingLoss = 0.0;
    double validationLoss = 0.0;
    double trainingSeconds = 0.0;
    std::string dataset;  // what the labels were (string, map, trajectories, seed)
};

struct LoadedModel {
    std::unique_ptr<SequenceModel> model;
    ModelScaling scaling;
    ModelProvenance provenance;
};

// 2: every field checked for range, no unknown field, and a checksum.
inline constexpr int kModelFileVersion = 2;

LoadedModel loadModel(const std::filesystem::path& path);
// The same, from text (tests); `source` names it in error messages.
LoadedModel parseModel(const std::string& text, const std::string& source);
std::string formatModel(const SequenceModel& model, const ModelScaling& scaling, const ModelProvenance& provenance);

} // namespace arco
