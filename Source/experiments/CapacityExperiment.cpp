#include "experiments/CapacityExperiment.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "util/Format.h"
#include "experiments/LearningExperiments.h"
#include "control/MapLookupController.h"
#include "learning/NeuralController.h"
#include "learning/models/Mlp.h"

namespace arco {

namespace {

} // namespace

namespace {

// In-sample R^2 of a trained model's increments, per output, in physical units.
std::array<double, 2> inSampleR2(SequenceModel& model, const TrainingResult& fit, const TrainingData& data)
{
    std::array<double, 2> residual{}, total{}, sum{};
    std::size_t n = 0;
    for (const Trajectory& t : data.trajectories)
        for (int k = 0; k < 2; ++k)
            for (Eigen::Index r = 0; r < t.increments.rows(); ++r) {
                sum[static_cast<std::size_t>(k)] += t.increments(r, k);
                n += k == 0;
            }
    const std::array<double, 2> mean{sum[0] / static_cast<double>(n), sum[1] / static_cast<double>(n)};
    const ModelScaling scaling = modelScaling(fit.inputs, fit.outputs);
    for (const Trajectory& t : data.trajectories) {
        const Eigen::MatrixXd y = scaling.outputs.invert(model.forward(scaling.inputs.apply(t.features)));
        for (Eigen::Index r = 0; r < y.rows(); ++r)
            for (int k = 0; k < 2; ++k) {
                const double predicted = y(r, k);
                const double actual = t.increments(r, k);
                residual[static_cast<std::size_t>(k)] += (actual - predicted) * (actual - predicted);
                total[static_cast<std::size_t>(k)] += (actual - mean[static_cast<std::size_t>(k)]) * (actual - mean[static_cast<std::size_t>(k)]);
            }
    }
    return {1.0 - residual[0] / total[0], 1.0 - residual[1] / total[1]};
}

} // namespace

ResultTable capacityRows(const TrainingData& data, const PlayabilityMap& teacherMap, const CapacitySettings& settings,
                         const std::function<void(const std::string&)>& progress)
{
    struct Family {
        const char* id;
        const char* name;
        std::vector<int> widths;
        bool recall;
        double paperR2F, paperR2V;
        std::array<double, 4> paper;
    };
    const std::vector<Family> families{
        {"linear", "linear map", {}, false, 0.585, 0.451, {96.6, 57.1, 11.4, 67.4}},
        {"mlp32", "MLP 32-32", {32, 32}, false, 0.812, 0.703, {94.8, 89.5, 40.9, 75.8}},
        {"mlp256", "MLP 256-256-256", {256, 256, 256}, false, 0.815, 0.692, {93.7, 77.9, 42.2, 78.1}},
        {"recall", "exact recall (the lookup itself)", {}, true, 1.0, 1.0, {96.6, 97.3, 47.7, 73.9}},
    };
    ResultTable rows;
    for (const Family& f : families) {
        if (progress)
            progress(f.name);
        std::array<EpisodeSummary, 4> episodes{};
        std::array<double, 2> r2{1.0, 1.0};
        std::string note;
        if (f.recall) {
            MapLookupController lookup(teacherMap);
            episodes = evaluateController(lookup, openString("A"));
            note = "the labels are the lookup's own increments, so its R^2 is 1 by construction";
        } else {
            auto model = std::make_unique<models::Mlp>(f.widths);
            TrainingSettings s = settings.training;
            s.seed = settings.seed;
            if (f.widths.size() == 3)
                s.maxEpochs = settings.wideMaxEpochs;
            const TrainingResult fit = trainModel(*model, data, s);
            r2 = inSampleR2(*model, fit, data);
            note = formatText("%d parameters, ", model->parameterCount()) + formatText("%d epochs (best %d)", fit.epochs, fit.bestEpoch) +
                   formatText(", seed %g", static_cast<double>(settings.seed));
            NeuralController controller(std::move(model), modelScaling(fit.inputs, fit.outputs));
            episodes = evaluateController(controller, openString("A"));
        }
        const std::string key = std::string("capacity.") + f.id;
        rows.push_back({key + ".r2_force", std::string(f.name) + ": in-sample R^2 of the frog-force increment", "", f.paperR2F,
                        r2[0], note});
        rows.push_back({key + ".r2_speed", std::string(f.name) + ": in-sample R^2 of the bow-speed increment", "", f.paperR2V,
                        r2[1], note});
        for (std::size_t k = 0; k < 4; ++k)
            rows.push_back({key + "." + std::string(episodeStartId(kEpisodeStarts[k])),
                            std::string(f.name) + ": percent of steps in Helmholtz", "%", f.paper[k], episodes[k].helmholtzPercent,
                            episodes[k].completed ? "" : "stroke did not reach the tip"});
    }
    return rows;
}

} // namespace arco
