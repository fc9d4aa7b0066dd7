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
#include "control/MapFile.h"
#include "control/MapGeneration.h"

namespace arco::cli {

namespace {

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
void addControlOptions(CLI::App* sub, ControlOptions& o, bool mapsOption)
{
    sub->add_flag("--json", o.json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    addThreadsOption(sub, o.threads);
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    if (mapsOption)
        sub->add_flag("--fresh-maps", o.fresh, "Generate the seconds maps now instead of reading Resources/maps");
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
    baselines->callback([b, &exitCode] { exitCode = runBaselines(*b); });

    auto l = std::make_shared<ControlOptions>();
    CLI::App* ladder = reproduce->add_subcommand(
        "ladder", "Table 'ratelimit': the lookup from the hot start on A as the increment and interval vary");
    addControlOptions(ladder, *l, true);
    ladder->callback([l, &exitCode] { exitCode = runLadder(*l); });

}

} // namespace arco::cli
