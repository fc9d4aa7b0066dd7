// arco reproduce map | baselines | ladder: the map counts, Table "baselines" and Table "ratelimit".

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
#include "experiments/ControlExperiments.h"
#include "experiments/DisturbanceBound.h"
#include "control/MapFile.h"
#include "control/MapGeneration.h"

namespace arco::cli {

namespace {

struct ControlOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    bool fresh = false;   // generate maps now instead of reading the shipped ones
    // With --fresh-maps: the seconds maps' settling and analysis window, ms (docs/maps.md measures
    // the lookup's dependence on them).
    double settleMs = 80.0, windowMs = 80.0;
    std::string nearest = "steps";  // baselines: the lookup's nearest-cell rule
    bool bound = false;   // baselines: also search every rate-limited path (DisturbanceBound.h)
    int boundDepth = 18;
};

// The four strings' maps in one convention: shipped (Resources/maps) or generated now.
std::array<PlayabilityMap, 4> mapsFor(const std::string& window, const ControlOptions& o)
{
    requireRange("--map-settle-ms", o.settleMs, 0.0, 10000.0, "ms");
    requireRange("--map-window-ms", o.windowMs, 1.0, 10000.0, "ms");
    if (!o.fresh && (o.settleMs != 80.0 || o.windowMs != 80.0))
        throw std::invalid_argument("--map-settle-ms and --map-window-ms need --fresh-maps (the shipped maps are 80 + 80 ms)");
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
        if (window == "seconds")
            settings.window = {AnalysisWindow::Unit::Seconds, o.settleMs * 1e-3, o.windowMs * 1e-3};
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
    requireRange("--bound-depth", o.boundDepth, 1, 40);
    const std::array<PlayabilityMap, 4> maps = mapsFor("seconds", o);
    Progress progress("reproduce baselines", 32, !o.quiet);
    int reported = 0;
    const ResultTable rows = baselineRows(
        maps, o.threads,
        [&](int done, int, const std::string&) {
            progress.advance(static_cast<std::size_t>(done - reported));
            reported = done;
        },
        o.nearest == "grid" ? LookupMetric::GridCells : LookupMetric::ControlSteps);
    progress.finish();
    if (!o.bound) {
        printTable(rows, o.json);
        return 0;
    }
    ResultTable all = rows;
    std::vector<DisturbanceBound> bounds;
    Progress searching("reproduce baselines (path search)", 8, !o.quiet);
    for (EpisodeStart start : {EpisodeStart::Band, EpisodeStart::Disturbance})
        for (int s = 0; s < 4; ++s) {
            bounds.push_back(searchDisturbanceBound(maps[static_cast<std::size_t>(s)], s, start, o.boundDepth, o.threads));
            searching.advance();
        }
    searching.finish();
    for (ResultRow& row : disturbanceBoundRows(bounds))
        all.push_back(std::move(row));
    printTable(all, o.json);
    return 0;
}

int runLadder(const ControlOptions& o)
{
    const std::array<PlayabilityMap, 4> maps = mapsFor("seconds", o);
    printTable(ladderRows(maps[2], o.threads), o.json);
    return 0;
}
void addControlOptions(CLI::App* sub, ControlOptions& o, bool mapsOption)
{
    sub->add_flag("--json", o.json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    addThreadsOption(sub, o.threads);
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    if (mapsOption) {
        sub->add_flag("--fresh-maps", o.fresh, "Generate the seconds maps now instead of reading Resources/maps");
        sub->add_option("--map-settle-ms", o.settleMs, "With --fresh-maps: settling of the seconds maps, ms")->capture_default_str();
        sub->add_option("--map-window-ms", o.windowMs, "With --fresh-maps: analysis window of the seconds maps, ms")
            ->capture_default_str();
    }
}

} // namespace

void registerReproduceControl(CLI::App& reproduce_, int& exitCode)
{
    CLI::App* reproduce = &reproduce_;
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
    baselines->add_flag("--bound", b->bound,
                        "Also search every rate-limited command path on the band and disturbance starts (minutes)");
    baselines->add_option("--nearest", b->nearest,
                          "The lookup's nearest-cell rule: steps (counted in rate-limit increments, the teacher's) or grid (grid cells)")
        ->check(CLI::IsMember({"steps", "grid"}))
        ->capture_default_str();
    baselines->add_option("--bound-depth", b->boundDepth, "Control steps the path search looks ahead")->capture_default_str();
    baselines->callback([b, &exitCode] { exitCode = runBaselines(*b); });

    auto l = std::make_shared<ControlOptions>();
    CLI::App* ladder = reproduce->add_subcommand(
        "ladder", "Table 'ratelimit': the lookup from the hot start on A as the increment and interval vary");
    addControlOptions(ladder, *l, true);
    ladder->callback([l, &exitCode] { exitCode = runLadder(*l); });

}

} // namespace arco::cli
