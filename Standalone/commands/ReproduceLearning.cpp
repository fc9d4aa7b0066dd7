// arco reproduce results | board | capacity | cost: the controller tables of the paper.

#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands/CommonOptions.h"
#include "commands/ControllerFactory.h"
#include "commands/OptionParsing.h"
#include "commands/ReproduceShared.h"
#include "report/Progress.h"
#include "experiments/ArchitectureCost.h"
#include "experiments/CapacityExperiment.h"
#include "experiments/LearningExperiments.h"
#include "control/MapFile.h"
#include "learning/ModelFile.h"
#include "learning/DatasetCache.h"
#include "learning/NeuralController.h"
#include "util/Excerpt.h"

namespace arco::cli {

namespace {

struct LearningOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    int seeds = 20;
    std::string architectures = "mlp,gru,mingru,mingru2,mingru3,ssm";
    std::string model;
    std::string cache;
};

std::array<TrainingData, 4> trainingDataForAllStrings(const LearningOptions& o)
{
    std::array<TrainingData, 4> data;
    for (std::size_t k = 0; k < kOpenStrings.size(); ++k) {
        BowedStringSetup setup;
        setup.geometry.string = kOpenStrings[k];
        const PlayabilityMap map = loadTeacherMap(shippedMapPath(kOpenStrings[k].name, "seconds"), setup);
        std::string what;
        Progress progress(std::string("dataset ") + kOpenStrings[k].name, 500, !o.quiet);
        data[k] = loadOrGenerate(o.cache.empty() ? cacheDirectory() : std::filesystem::path(o.cache), setup, map,
                                 DatasetSettings{}, &what, [&](std::size_t, std::size_t) { progress.advance(); });
        progress.finish();
        if (!o.quiet)
            std::fprintf(stderr, "dataset %c: %s\n", kOpenStrings[k].name, what.c_str());
    }
    return data;
}

int runResults(const LearningOptions& o)
{
    const std::filesystem::path path = o.model.empty() ? shippedControllerPath('A', "mlp") : std::filesystem::path(o.model);
    LoadedModel loaded = loadModel(path);
    const std::string what = std::string(architectureId(loaded.model->architecture())) + " controller " +
                             path.filename().string() + " (seed " + std::to_string(loaded.provenance.seed) + ")";
    NeuralController controller(std::move(loaded.model), loaded.scaling);
    printTable(resultsRows(evaluateController(controller, openString("A")), what), o.json);
    return 0;
}

int runBoardCommand(const LearningOptions& o)
{
    requireRange("--seeds", o.seeds, 1, 1000);
    BoardSettings settings;
    settings.seeds = o.seeds;
    settings.threads = o.threads;
    settings.architectures.clear();
    std::string rest = o.architectures;
    while (!rest.empty()) {
        const std::size_t comma = rest.find(',');
        const std::string id = rest.substr(0, comma);
        Architecture a;
        if (!architectureFromId(id, a))
            throw std::invalid_argument("unknown architecture " + excerpt(id) + " in --archs");
        settings.architectures.push_back(a);
        rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    }
    const auto start = std::chrono::steady_clock::now();
    const std::array<TrainingData, 4> data = trainingDataForAllStrings(o);
    const int total = static_cast<int>(settings.architectures.size()) * 4 * o.seeds;
    Progress progress("reproduce board (fits)", static_cast<std::size_t>(total), !o.quiet);
    const std::vector<FitEvaluation> fits = runBoard(data, settings, [&](int, int) { progress.advance(); });
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ResultTable rows = boardRows(fits, o.seeds);
    double fitSeconds = 0.0;
    for (const FitEvaluation& f : fits)
        fitSeconds += f.training.seconds;
    rows.push_back({"board.wall_seconds", "wall time of the whole board (datasets, fits, episodes)", "s",
                    std::monostate{}, seconds,
                    std::to_string(fits.size()) + " fits; mean fit " + std::to_string(fitSeconds / fits.size()) + " s"});
    printTable(rows, o.json);
    return 0;
}

int runCapacity(const LearningOptions& o)
{
    BowedStringSetup setup;  // A
    const PlayabilityMap map = loadTeacherMap(shippedMapPath('A', "seconds"), setup);
    std::string what;
    const TrainingData data = loadOrGenerate(o.cache.empty() ? cacheDirectory() : std::filesystem::path(o.cache), setup, map,
                                             DatasetSettings{}, &what);
    if (!o.quiet)
        std::fprintf(stderr, "dataset A: %s\n", what.c_str());
    const ResultTable rows = capacityRows(data, map, {}, [&](const std::string& family) {
        if (!o.quiet)
            std::fprintf(stderr, "reproduce capacity: %s...\n", family.c_str());
    });
    printTable(rows, o.json);
    return 0;
}

int runCost(const LearningOptions& o)
{
    printTable(costRows(measureArchitectureCosts()), o.json);
    return 0;
}
void addLearningOptions(CLI::App* sub, LearningOptions& o)
{
    sub->add_flag("--json", o.json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    addThreadsOption(sub, o.threads);
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    sub->add_option("--cache", o.cache, "Dataset cache directory (default $ARCO_CACHE or ~/.cache/arco)");
}

} // namespace

void registerReproduceLearning(CLI::App& reproduce_, int& exitCode)
{
    CLI::App* reproduce = &reproduce_;
    auto r = std::make_shared<LearningOptions>();
    CLI::App* results = reproduce->add_subcommand(
        "results", "Table 'results': the feedforward controller's four episodes on A (shipped model by default)");
    addLearningOptions(results, *r);
    results->add_option("--model", r->model, "Controller file (default Resources/controllers/A-mlp.json)");
    results->callback([r, &exitCode] { exitCode = runResults(*r); });

    auto bo = std::make_shared<LearningOptions>();
    CLI::App* board = reproduce->add_subcommand(
        "board", "Tables 'board', 'disturbstart' and 'completion': six architectures x four strings x N seeds");
    addLearningOptions(board, *bo);
    board->add_option("--seeds", bo->seeds, "Seeds per architecture and string (the paper: 20)")->capture_default_str();
    board->add_option("--archs", bo->architectures, "Comma-separated architectures")->capture_default_str();
    board->callback([bo, &exitCode] { exitCode = runBoardCommand(*bo); });

    auto ca = std::make_shared<LearningOptions>();
    CLI::App* capacity = reproduce->add_subcommand(
        "capacity", "Table 'capacity': linear map, MLP 32-32, MLP 256^3 and exact recall on A (takes a few minutes)");
    addLearningOptions(capacity, *ca);
    capacity->callback([ca, &exitCode] { exitCode = runCapacity(*ca); });

    auto c = std::make_shared<LearningOptions>();
    CLI::App* cost = reproduce->add_subcommand("cost", "Table 'archcost': parameters, MACs and time per control step");
    addLearningOptions(cost, *c);
    cost->callback([c, &exitCode] { exitCode = runCost(*c); });
}

} // namespace arco::cli
