#include "learning/ModelFile.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "learning/JsonField.h"
#include "util/BoundedFile.h"
#include "util/Fnv1a64.h"

namespace arco {

namespace {

using nlohmann::json;

const std::array<const char*, kModelInputs> kInputNames = {
    "s", "regime", "stick_fraction", "frequency_error_hz", "amplitude_error_decades", "frog_force_n", "bow_speed_m_per_s"};
const std::array<const char*, kModelOutputs> kOutputNames = {"frog_force_increment_n", "bow_speed_increment_m_per_s"};

// What a controller file may hold. A shipped file is 36 KB and four levels deep. Trained weights
// and normalisation constants are of order 1 (the features' spreads run from 0.003 to 45): the bounds
// leave six orders of magnitude of room either way, and keep every product in the network far from
// overflow, so a file cannot turn a sensible controller into one that answers infinities.
constexpr std::uintmax_t kMaxModelBytes = 16u << 20;
constexpr int kMaxDepth = 8;
constexpr double kMaxWeight = 1e6;
constexpr double kMaxMean = 1e6;
constexpr double kMinStd = 1e-6, kMaxStd = 1e6;
constexpr std::uint64_t kMaxEpochs = 100000;  // arco train --max-epochs allows no more
constexpr double kMaxLoss = 1e6;
constexpr double kMaxTrainingSeconds = 1e7;   // four months
constexpr std::size_t kMaxDatasetText = 1000;

// The checksum covers the document without its checksum, as nlohmann prints it compactly (keys
// sorted, numbers in their shortest exact form): a canonical text, so the file's own layout does not
// matter, but a changed value does.
std::string checksumOf(json document)
{
    document.erase("checksum");
    return fnv1a64Tag(document.dump());
}

template <std::size_t N>
std::array<double, N> numbers(const JsonField& field, double lo, double hi)
{
    field.requireArray(N);
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k)
        out[k] = field.element(k).number(lo, hi);
    return out;
}

template <std::size_t N>
void requireNames(const JsonField& field, const std::array<const char*, N>& names)
{
    field.requireArray(N);
    for (std::size_t k = 0; k < N; ++k)
        if (field.element(k).text(64) != names[k])
            field.element(k).reject(std::string("must be \"") + names[k] + "\", got " + describeJson(field.element(k).value()));
}

ModelProvenance readProvenance(const JsonField& t)
{
    t.requireKeys({"best_epoch", "dataset", "epochs", "seconds", "seed", "string", "training_loss", "validation_loss"});
    ModelProvenance p;
    const std::string string = t.member("string").text(1);
    if (string.size() != 1 || std::string_view("GDAE").find(string[0]) == std::string_view::npos)
        t.member("string").reject("must be \"G\", \"D\", \"A\" or \"E\", got " + describeJson(t.member("string").value()));
    p.string = string[0];
    p.seed = t.member("seed").wholeNumber(0, std::numeric_limits<std::uint64_t>::max());
    p.epochs = static_cast<int>(t.member("epochs").wholeNumber(0, kMaxEpochs));
    p.bestEpoch = static_cast<int>(t.member("best_epoch").wholeNumber(0, static_cast<std::uint64_t>(p.epochs)));
    p.trainingLoss = t.member("training_loss").number(0.0, kMaxLoss);
    p.validationLoss = t.member("validation_loss").number(0.0, kMaxLoss);
    p.trainingSeconds = t.member("seconds").number(0.0, kMaxTrainingSeconds);
    p.dataset = t.member("dataset").text(kMaxDatasetText);
    return p;
}

void readBlocks(const JsonField& blocks, SequenceModel& model)
{
    const std::vector<ParameterBlock> expected = model.blocks();
    blocks.requireArray(expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const ParameterBlock& want = expected[k];
        const JsonField b = blocks.element(k);
        b.requireKeys({"cols", "name", "rows", "values"});
        if (b.member("name").text(64) != want.name)
            b.member("name").reject("must be \"" + want.name + "\", got " + describeJson(b.member("name").value()));
        const auto rows = static_cast<std::uint64_t>(want.rows), cols = static_cast<std::uint64_t>(want.cols);
        b.member("rows").wholeNumber(rows, rows);
        b.member("cols").wholeNumber(cols, cols);
        const JsonField values = b.member("values");
        values.requireArray(static_cast<std::size_t>(rows * cols));
        for (std::size_t i = 0; i < rows * cols; ++i)
            model.parameters()[want.offset + static_cast<Eigen::Index>(i)] = values.element(i).number(-kMaxWeight, kMaxWeight);
    }
}

} // namespace

std::string formatModel(const SequenceModel& model, const ModelScaling& s, const ModelProvenance& p)
{
    json j;
    j["format"] = "arco-controller";
    j["version"] = kModelFileVersion;
    j["architecture"] = std::string(architectureId(model.architecture()));
    j["parameter_count"] = model.parameterCount();
    j["inputs"] = kInputNames;
    j["outputs"] = kOutputNames;
    auto values = [](const Eigen::RowVectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    j["normalisation"] = {{"input_mean", values(s.inputs.mean())}, {"input_std", values(s.inputs.stdDev())},
                          {"output_mean", values(s.outputs.mean())}, {"output_std", values(s.outputs.stdDev())}};
    json blocks = json::array();
    for (const ParameterBlock& b : model.blocks()) {
        std::vector<double> values(model.parameters().data() + b.offset,
                                   model.parameters().data() + b.offset + static_cast<std::ptrdiff_t>(b.rows) * b.cols);
        blocks.push_back({{"name", b.name}, {"rows", b.rows}, {"cols", b.cols}, {"values", values}});
    }
    j["blocks"] = blocks;
    j["training"] = {{"string", std::string(1, p.string)}, {"seed", p.seed},           {"epochs", p.epochs},
                     {"best_epoch", p.bestEpoch},          {"training_loss", p.trainingLoss},
                     {"validation_loss", p.validationLoss}, {"seconds", p.trainingSeconds},
                     {"dataset", p.dataset}};
    j["checksum"] = checksumOf(j);
    return j.dump(1) + "\n";
}

LoadedModel parseModel(const std::string& text, const std::string& source)
{
    const std::string file = "controller file '" + source + "'";
    const json document = parseJsonFile(text, file, kMaxDepth);
    const JsonField root(document, file);
    root.requireKeys({"architecture", "blocks", "checksum", "format", "inputs", "normalisation", "outputs",
                      "parameter_count", "training", "version"});
    if (root.member("format").text(64) != "arco-controller")
        root.member("format").reject("must be \"arco-controller\", got " + describeJson(root.member("format").value()));
    const JsonField version = root.member("version");
    if (!version.value().is_number_unsigned() || version.value().get<std::uint64_t>() != std::uint64_t{kModelFileVersion})
        version.reject("version " + describeJson(version.value()) + " is not supported (this build reads " +
                       std::to_string(kModelFileVersion) + "; retrain with arco train)");
    Architecture architecture;
    if (!architectureFromId(root.member("architecture").text(64), architecture))
        root.member("architecture").reject("unknown architecture " + describeJson(root.member("architecture").value()));

    LoadedModel loaded;
    loaded.model = makeModel(architecture);
    SequenceModel& model = *loaded.model;
    const auto count = static_cast<std::uint64_t>(model.parameterCount());
    if (!root.member("parameter_count").value().is_number_unsigned() ||
        root.member("parameter_count").value().get<std::uint64_t>() != count)
        root.member("parameter_count")
            .reject(describeJson(root.member("parameter_count").value()) + " does not match a " +
                    std::string(architectureId(architecture)) + " (" + std::to_string(count) + ")");
    requireNames(root.member("inputs"), kInputNames);
    requireNames(root.member("outputs"), kOutputNames);

    const JsonField norm = root.member("normalisation");
    norm.requireKeys({"input_mean", "input_std", "output_mean", "output_std"});
    auto row = [](const auto& values) { return Eigen::RowVectorXd(Eigen::Map<const Eigen::RowVectorXd>(values.data(), static_cast<Eigen::Index>(values.size()))); };
    loaded.scaling.inputs = Normalizer(row(numbers<kModelInputs>(norm.member("input_mean"), -kMaxMean, kMaxMean)),
                                       row(numbers<kModelInputs>(norm.member("input_std"), kMinStd, kMaxStd)));
    loaded.scaling.outputs = Normalizer(row(numbers<kModelOutputs>(norm.member("output_mean"), -kMaxMean, kMaxMean)),
                                        row(numbers<kModelOutputs>(norm.member("output_std"), kMinStd, kMaxStd)));
    readBlocks(root.member("blocks"), model);
    loaded.provenance = readProvenance(root.member("training"));

    // Last, once every field is known to be of the right kind: what the checks above cannot tell from
    // a sensible value, a changed digit, the checksum does.
    const std::string checksum = checksumOf(document);
    if (root.member("checksum").text(64) != checksum)
        root.member("checksum").reject(describeJson(root.member("checksum").value()) + " does not match the content (" +
                                       checksum + "): the file was changed or damaged after it was written");
    model.resetState();
    return loaded;
}

LoadedModel loadModel(const std::filesystem::path& path)
{
    return parseModel(readBoundedFile(path, kMaxModelBytes, "controller file"), path.string());
}

} // namespace arco
