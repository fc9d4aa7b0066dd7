// arco reproduce <experiment>: the paper's tables, paper value beside measured value.

#include <CLI/CLI.hpp>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "analysis/ControlExperiments.h"
#include "analysis/LearningExperiments.h"
#include "io/ModelFile.h"
#include "learning/DatasetCache.h"
#include "learning/NeuralController.h"

#include <chrono>
#include "analysis/Validation.h"
#include "commands/ControllerFactory.h"
#include "control/MapFile.h"
#include "control/MapGeneration.h"
#include "commands/Commands.h"
#include "commands/OptionParsing.h"
#include "report/Progress.h"
#include "report/ResultReport.h"

namespace arco::cli {

namespace {

struct ValidationOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    std::string onset = "step";
    double rampMs = 10.0;
    std::string phaseRule = "branch";
    ValidationProtocol protocol;
};

void printTable(const ResultTable& rows, bool json)
{
    if (json)
        std::printf("%s\n", formatResultJson(rows).c_str());
    else
        std::printf("%s", formatResultTable(rows).c_str());
}

int runValidationCommand(ValidationOptions o)
{
    o.protocol.onset.kind = parseOnset(o.onset);
    o.protocol.onset.rampSeconds = o.rampMs * 1e-3;
    o.protocol.phaseRule = parsePhaseRule(o.phaseRule);
    o.protocol.threads = o.threads;
    requireRange("--ref-settle", o.protocol.referenceSettleSeconds, 0.0, 60.0, "s");
    requireRange("--ref-window", o.protocol.referenceWindowSeconds, 0.01, 60.0, "s");
    requireRange("--midband-settle", o.protocol.midBandSettlePeriods, 0.0, 1e5, "periods");
    requireRange("--midband-window", o.protocol.midBandWindowPeriods, 2.0, 1e5, "periods");
    Progress progress("reproduce validation", 8, !o.quiet);
    int reported = 0;
    const ResultTable rows = runValidation(o.protocol, [&](int done, int, const std::string&) {
        progress.advance(static_cast<std::size_t>(done - reported));
        reported = done;
    });
    progress.finish();
    printTable(rows, o.json);
    return 0;
}

struct ControlOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    bool fresh = false;   // generate maps now instead of reading the shipped ones
};

// The four strings' maps in one convention: shipped (Resources/maps) or generated now.
std::array<PlayabilityMap, 4> mapsFor(const std::string& window, const ControlOptions& o)
{
    std::array<PlayabilityMap, 4> maps;
    for (std::size_t k = 0; k < kOpenStrings.size(); ++k) {
        if (!o.fresh) {
            maps[k] = loadMap(shippedMapPath(kOpenStrings[k].name, window));
            continue;
        }
        BowedStringSetup setup;
        setup.geometry.string = kOpenStrings[k];
        MapGenerationSettings settings;
        settings.window = window == "seconds" ? secondsMapWindow() : periodsMapWindow();
        settings.threads = o.threads;
        Progress progress(std::string("map ") + kOpenStrings[k].name + " (" + window + ")",
                          static_cast<std::size_t>(settings.grid.cellCount()), !o.quiet);
        maps[k] = generateMap(setup, settings, [&](std::size_t, std::size_t) { progress.advance(); });
        progress.finish();
    }
    return maps;
}

int runMapCounts(ControlOptions o)
{
    o.fresh = true;  // the experiment is the generation itself
    std::vector<PlayabilityMap> all;
    for (const char* window : {"seconds", "periods"})
        for (PlayabilityMap& m : mapsFor(window, o))
            all.push_back(std::move(m));
    printTable(mapCountRows(all), o.json);
    return 0;
}

int runBaselines(const ControlOptions& o)
{
    const std::array<PlayabilityMap, 4> maps = mapsFor("seconds", o);
    Progress progress("reproduce baselines", 32, !o.quiet);
    int reported = 0;
    const ResultTable rows = baselineRows(maps, o.threads, [&](int done, int, const std::string&) {
        progress.advance(static_cast<std::size_t>(done - reported));
        reported = done;
    });
    progress.finish();
    printTable(rows, o.json);
    return 0;
}

int runLadder(const ControlOptions& o)
{
    const std::array<PlayabilityMap, 4> maps = mapsFor("seconds", o);
    printTable(ladderRows(maps[2], o.threads), o.json);
    return 0;
}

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
        const PlayabilityMap map = loadMap(shippedMapPath(kOpenStrings[k].name, "seconds"));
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
            throw std::invalid_argument("unknown architecture '" + id + "' in --archs");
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
    const PlayabilityMap map = loadMap(shippedMapPath('A', "seconds"));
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
    sub->add_option("--threads", o.threads, "Worker threads (0 = all cores)")->capture_default_str();
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    sub->add_option("--cache", o.cache, "Dataset cache directory (default $ARCO_CACHE or ~/.cache/arco)");
}

void addControlOptions(CLI::App* sub, ControlOptions& o, bool mapsOption)
{
    sub->add_flag("--json", o.json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    sub->add_option("--threads", o.threads, "Worker threads (0 = all cores)")->capture_default_str();
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    if (mapsOption)
        sub->add_flag("--fresh-maps", o.fresh, "Generate the seconds maps now instead of reading Resources/maps");
}

} // namespace

void registerReproduce(CLI::App& app, int& exitCode)
{
    CLI::App* reproduce = app.add_subcommand("reproduce", "Reproduce an experiment of the paper (paper vs measured)");
    reproduce->require_subcommand(1);

    auto v = std::make_shared<ValidationOptions>();
    CLI::App* validation = reproduce->add_subcommand(
        "validation", "The four validation checks: free vibration, reference point and flattening, explicit contact, "
                      "four strings at mid-band, stopped-position invariance");
    validation->add_flag("--json", v->json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    validation->add_option("--threads", v->threads, "Worker threads (0 = all cores)")->capture_default_str();
    validation->add_flag("--quiet", v->quiet, "No progress on stderr");
    validation->add_option("--onset", v->onset, "How the bow starts: step or ramp")->capture_default_str();
    validation->add_option("--ramp-ms", v->rampMs, "Ramp length with --onset ramp, ms")->capture_default_str();
    validation->add_option("--phase-rule", v->phaseRule, "Root selection: branch or tolerance")->capture_default_str();
    validation->add_option("--ref-settle", v->protocol.referenceSettleSeconds, "Reference point: settling, s")
        ->capture_default_str();
    validation->add_option("--ref-window", v->protocol.referenceWindowSeconds, "Reference point: analysis window, s")
        ->capture_default_str();
    validation->add_option("--midband-settle", v->protocol.midBandSettlePeriods, "Mid-band runs: settling, periods")
        ->capture_default_str();
    validation->add_option("--midband-window", v->protocol.midBandWindowPeriods, "Mid-band runs: window, periods")
        ->capture_default_str();
    validation->callback([v, &exitCode] { exitCode = runValidationCommand(*v); });

    auto m = std::make_shared<ControlOptions>();
    CLI::App* map = reproduce->add_subcommand(
        "map", "Regime counts of the eight maps (four strings x seconds/periods windows), generated now, and the "
               "cells the seconds map mislabels");
    addControlOptions(map, *m, false);
    map->callback([m, &exitCode] { exitCode = runMapCounts(*m); });

    auto b = std::make_shared<ControlOptions>();
    CLI::App* baselines = reproduce->add_subcommand(
        "baselines", "Table 'baselines': held commands and the map lookup, four strings x four starts");
    addControlOptions(baselines, *b, true);
    baselines->callback([b, &exitCode] { exitCode = runBaselines(*b); });

    auto l = std::make_shared<ControlOptions>();
    CLI::App* ladder = reproduce->add_subcommand(
        "ladder", "Table 'ratelimit': the lookup from the hot start on A as the increment and interval vary");
    addControlOptions(ladder, *l, true);
    ladder->callback([l, &exitCode] { exitCode = runLadder(*l); });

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
