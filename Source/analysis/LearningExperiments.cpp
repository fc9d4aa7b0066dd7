#include "analysis/LearningExperiments.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "analysis/Parallel.h"
#include "control/MapLookupController.h"
#include "learning/NeuralController.h"
#include "learning/models/Mlp.h"

namespace arco {

namespace {

std::string fmt(const char* f, double a, double b = 0.0)
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, f, a, b);
    return buffer;
}

ResultValue value(double x) { return std::isfinite(x) ? ResultValue(x) : ResultValue(std::monostate{}); }

int architectureIndex(Architecture a)
{
    for (std::size_t k = 0; k < kArchitectures.size(); ++k)
        if (kArchitectures[k] == a)
            return static_cast<int>(k);
    return 0;
}

// Paper Table "board": mean, sd, median per architecture (kArchitectures order) and string (G D A E).
constexpr double kBoardMean[6][4] = {{75.1, 63.6, 69.5, 64.3}, {81.3, 71.7, 69.6, 66.2}, {69.6, 66.3, 66.5, 56.9},
                                     {68.3, 46.6, 57.3, 54.5}, {75.6, 55.3, 55.9, 51.0}, {76.2, 66.3, 67.8, 65.8}};
constexpr double kBoardSd[6][4] = {{13.2, 11.1, 4.4, 7.2},  {9.8, 10.6, 6.2, 4.5},   {14.2, 10.2, 6.3, 8.7},
                                   {22.0, 16.5, 10.4, 11.1}, {15.0, 24.3, 13.7, 12.3}, {14.6, 13.9, 5.5, 6.4}};
constexpr double kBoardMedian[6][4] = {{78, 61, 70, 65}, {85, 74, 71, 66}, {73, 67, 68, 56},
                                       {80, 46, 60, 55}, {81, 60, 57, 55}, {82, 70, 68, 67}};
// Table "disturbstart".
constexpr double kDisturb[6][4] = {{71.1, 55.9, 72.2, 64.0}, {83.0, 71.4, 70.9, 72.2}, {64.4, 75.3, 54.8, 24.6},
                                   {66.7, 48.9, 33.3, 25.2}, {66.5, 52.1, 33.0, 21.8}, {75.2, 65.2, 68.2, 65.1}};
// Table "completion": strokes reaching the tip of 80 (20 seeds x 4 strings); -1 = not reported.
constexpr double kCompletion[6][4] = {{80, 70, 80, 77}, {79, 54, 80, 72}, {79, 69, 80, 68},
                                      {-1, -1, -1, -1}, {-1, -1, -1, -1}, {78, 59, 80, 73}};
// Table "archcost".
constexpr double kCostParameters[6] = {1378, 1362, 1370, 1410, 1378, 1382};
constexpr double kCostMacs[6] = {1312, 1258, 1216, 1320, 1280, 1920};
constexpr double kCostMicroseconds[6] = {25.4, 53.3, 50.9, 80.6, 111.8, 132.3};

double mean(const std::vector<double>& x)
{
    double s = 0.0;
    for (double v : x)
        s += v;
    return x.empty() ? std::nan("") : s / static_cast<double>(x.size());
}

double standardDeviation(const std::vector<double>& x)
{
    if (x.size() < 2)
        return std::nan("");
    const double m = mean(x);
    double s = 0.0;
    for (double v : x)
        s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double median(std::vector<double> x)
{
    if (x.empty())
        return std::nan("");
    std::sort(x.begin(), x.end());
    const std::size_t n = x.size();
    return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

} // namespace

double FitEvaluation::meanHelmholtz() const
{
    double s = 0.0;
    for (const EpisodeSummary& e : episodes)
        s += e.helmholtzPercent;
    return s / static_cast<double>(episodes.size());
}

std::array<EpisodeSummary, 4> evaluateController(BowController& controller, const OpenString& string)
{
    BowedStringSetup setup;
    setup.geometry.string = string;
    std::array<EpisodeSummary, 4> out{};
    for (std::size_t k = 0; k < kEpisodeStarts.size(); ++k)
        out[k] = runEpisode(setup, controller, kEpisodeStarts[k]).summary;
    return out;
}

FitEvaluation fitAndEvaluate(const TrainingData& data, Architecture architecture, int stringIndex, std::uint64_t seed,
                             const TrainingSettings& settings)
{
    FitEvaluation f;
    f.architecture = architecture;
    f.stringIndex = stringIndex;
    f.seed = seed;
    std::unique_ptr<SequenceModel> model = makeModel(architecture);
    TrainingSettings s = settings;
    s.seed = seed;
    f.training = trainModel(*model, data, s);
    NeuralController controller(std::move(model), modelScaling(f.training.inputs, f.training.outputs));
    f.episodes = evaluateController(controller, kOpenStrings[static_cast<std::size_t>(stringIndex)]);
    return f;
}

std::vector<FitEvaluation> runBoard(const std::array<TrainingData, 4>& data, const BoardSettings& settings,
                                    const std::function<void(int, int)>& progress)
{
    std::vector<FitEvaluation> fits;
    for (Architecture a : settings.architectures)
        for (int s = 0; s < 4; ++s)
            for (int seed = 1; seed <= settings.seeds; ++seed) {
                FitEvaluation f;
                f.architecture = a;
                f.stringIndex = s;
                f.seed = static_cast<std::uint64_t>(seed);
                fits.push_back(f);
            }
    std::atomic<int> done{0};
    const int total = static_cast<int>(fits.size());
    parallelFor(
        fits.size(),
        [&](std::size_t k) {
            FitEvaluation& f = fits[k];
            f = fitAndEvaluate(data[static_cast<std::size_t>(f.stringIndex)], f.architecture, f.stringIndex, f.seed,
                               settings.training);
        },
        settings.threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, total);
        });
    return fits;
}

ResultTable boardRows(const std::vector<FitEvaluation>& fits, int seeds)
{
    ResultTable rows;
    const std::string seedNote = fmt("%g seeds", seeds) + (seeds < 20 ? " (the paper uses 20)" : "");
    for (Architecture a : kArchitectures) {
        const int ai = architectureIndex(a);
        const std::string arch(architectureId(a));
        bool any = false;
        for (int s = 0; s < 4; ++s) {
            std::vector<double> perSeed, disturb;
            for (const FitEvaluation& f : fits)
                if (f.architecture == a && f.stringIndex == s) {
                    perSeed.push_back(f.meanHelmholtz());
                    disturb.push_back(f.episodes[3].helmholtzPercent);
                }
            if (perSeed.empty())
                continue;
            any = true;
            const std::string key = "board." + arch + "." + kOpenStrings[static_cast<std::size_t>(s)].name;
            rows.push_back({key + ".mean", "mean % Helmholtz over the four starts, across seeds", "%",
                            kBoardMean[ai][s], mean(perSeed), seedNote});
            rows.push_back({key + ".sd", "standard deviation across seeds", "%", kBoardSd[ai][s],
                            value(standardDeviation(perSeed)), seedNote});
            rows.push_back({key + ".median", "median across seeds", "%", kBoardMedian[ai][s], median(perSeed), seedNote});
            rows.push_back({"disturb." + arch + "." + kOpenStrings[static_cast<std::size_t>(s)].name,
                            "mean % Helmholtz on the disturbance start", "%", kDisturb[ai][s], mean(disturb), seedNote});
        }
        if (!any)
            continue;
        for (std::size_t st = 0; st < kEpisodeStarts.size(); ++st) {
            int completed = 0, runs = 0;
            for (const FitEvaluation& f : fits)
                if (f.architecture == a) {
                    ++runs;
                    completed += f.episodes[st].completed;
                }
            const double paper = kCompletion[ai][st];
            rows.push_back({"completion." + arch + "." + std::string(episodeStartId(kEpisodeStarts[st])),
                            "strokes reaching the tip", "strokes",
                            paper >= 0 ? ResultValue(paper) : ResultValue(std::monostate{}), static_cast<double>(completed),
                            fmt("of %g (", runs) + seedNote + " x 4 strings); the paper's are of 80"});
        }
    }
    return rows;
}

ResultTable resultsRows(const std::array<EpisodeSummary, 4>& e, const std::string& what)
{
    static constexpr double kSteps[4] = {58, 238, 44, 91};
    static constexpr double kHelmholtz[4] = {94.8, 89.5, 40.9, 75.8};
    static constexpr double kEta[4] = {0.887, 0.888, 0.885, 0.897};
    ResultTable rows;
    for (std::size_t k = 0; k < 4; ++k) {
        const std::string key = "results." + std::string(episodeStartId(kEpisodeStarts[k]));
        const std::string note = what + (e[k].completed ? "" : fmt("; the stroke did not reach the tip (s = %.3f)", e[k].finalPosition));
        rows.push_back({key + ".steps", "control steps in the stroke", "steps", kSteps[k], static_cast<double>(e[k].steps), note});
        rows.push_back({key + ".helmholtz", "percent of steps in Helmholtz", "%", kHelmholtz[k], e[k].helmholtzPercent, note});
        rows.push_back({key + ".stick_fraction", "mean stick fraction over the stroke", "", kEta[k], e[k].meanStickFraction, note});
    }
    return rows;
}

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
        Eigen::MatrixXd x = t.features;
        for (Eigen::Index r = 0; r < x.rows(); ++r)
            for (int c = 0; c < kModelInputs; ++c)
                x(r, c) = (x(r, c) - scaling.inputMean[static_cast<std::size_t>(c)]) / scaling.inputStd[static_cast<std::size_t>(c)];
        const Eigen::MatrixXd y = model.forward(x);
        for (Eigen::Index r = 0; r < y.rows(); ++r)
            for (int k = 0; k < 2; ++k) {
                const double predicted = y(r, k) * scaling.outputStd[static_cast<std::size_t>(k)] + scaling.outputMean[static_cast<std::size_t>(k)];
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
            note = fmt("%g parameters, ", model->parameterCount()) + fmt("%g epochs (best %g)", fit.epochs, fit.bestEpoch) +
                   fmt(", seed %g", static_cast<double>(settings.seed));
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

std::vector<ArchitectureCost> measureArchitectureCosts(int steps)
{
    std::vector<ArchitectureCost> costs;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    std::vector<double> inputs(static_cast<std::size_t>(steps) * kModelInputs);
    for (double& x : inputs)
        x = normal(rng);
    for (Architecture a : kArchitectures) {
        std::unique_ptr<SequenceModel> model = makeModel(a);
        model->initialise(rng);
        model->resetState();
        double out[kModelOutputs];
        double sink = 0.0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < steps; ++i) {
            model->step(&inputs[static_cast<std::size_t>(i) * kModelInputs], out);
            sink += out[0];
        }
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / steps;
        costs.push_back({a, model->parameterCount(), model->macsPerStep(), std::isfinite(sink) ? us : std::nan("")});
    }
    return costs;
}

ResultTable costRows(const std::vector<ArchitectureCost>& costs)
{
    ResultTable rows;
    for (const ArchitectureCost& c : costs) {
        const int ai = architectureIndex(c.architecture);
        const std::string key = "cost." + std::string(architectureId(c.architecture));
        rows.push_back({key + ".parameters", "parameters", "", kCostParameters[ai], static_cast<double>(c.parameters), ""});
        rows.push_back({key + ".macs", "multiply-accumulates per control step", "", kCostMacs[ai], static_cast<double>(c.macs),
                        "counted from the architecture"});
        rows.push_back({key + ".us_per_step", "time per control step (inference)", "us", kCostMicroseconds[ai],
                        c.microsecondsPerStep, "C++/Eigen here, one core; the paper's column is NumPy"});
    }
    return rows;
}

} // namespace arco
