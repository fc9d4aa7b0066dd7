// arco map: generate a playability map for one string and window convention, store it, draw it.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands/Commands.h"
#include "commands/CommonOptions.h"
#include "commands/OptionParsing.h"
#include "control/MapFile.h"
#include "control/MapGeneration.h"
#include "io/OutputSet.h"
#include "plot/Canvas.h"
#include "plot/MapFigure.h"
#include "report/Progress.h"

namespace arco::cli {

namespace {

struct MapOptions {
    std::string string = "A";
    std::string note;
    std::string window = "periods";
    std::string out;
    std::string png;
    bool noPng = false;
    double beta = kDefaultBeta;
    unsigned threads = 0;
    bool quiet = false;
};

int runMap(const MapOptions& o)
{
    BowedStringSetup setup;
    setup.geometry.string = openString(o.string);
    if (!o.note.empty())
        setup.geometry.semitones = semitonesAbove(setup.geometry.string, o.note);
    if (!(o.beta > 0.0 && o.beta < 0.5))
        throw std::invalid_argument("--beta must lie in (0, 0.5), got " + number(o.beta));
    setup.geometry.beta = o.beta;
    MapGenerationSettings settings;
    settings.threads = o.threads;
    const AnalysisWindow::Unit unit = parseWindowUnit(o.window);
    settings.window = unit == AnalysisWindow::Unit::Seconds ? secondsMapWindow() : periodsMapWindow();
    const std::string out = o.out.empty() ? std::string("map-") + setup.geometry.string.name + "-" + o.window + ".csv" : o.out;
    std::string png = o.png;
    // The figure's default name comes from the map file's; a map written to stdout has none.
    if (png.empty() && !o.noPng && !isStandardOutput(out))
        png = std::filesystem::path(out).replace_extension(".png").string();
    OutputSet outputs;
    AtomicFile& mapFile = outputs.add("--out", out);
    AtomicFile* pngFile = png.empty() ? nullptr : &outputs.add(o.png.empty() ? "--png (by default --out with .png)" : "--png", png);

    Progress progress(std::string("map ") + setup.geometry.string.name + " (" + o.window + ")",
                      static_cast<std::size_t>(settings.grid.cellCount()), !o.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const PlayabilityMap map = generateMap(setup, settings, [&](std::size_t, std::size_t) { progress.advance(); });
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    writeTextFile(mapFile, formatMap(map));
    if (pngFile)
        writePng(renderPlayabilityMap(map), *pngFile);
    outputs.commitAll();
    std::FILE* report = outputs.reportStream();
    const std::vector<int> counts = map.regimeCounts();
    std::fprintf(report, "map %c%s, window %s (settle %g, length %g), %d x %d cells in %.2f s\n", map.string,
                o.note.empty() ? "" : (" at " + o.note).c_str(), o.window.c_str(), map.window.settle, map.window.length,
                map.grid.forces, map.grid.speeds, seconds);
    for (Regime r : {Regime::Helmholtz, Regime::MultipleSlipping, Regime::Raucous, Regime::Subharmonic, Regime::Sticking,
                     Regime::Slipping})
        std::fprintf(report, "  %-12s %4d\n", std::string(regimeId(r)).c_str(), counts[static_cast<std::size_t>(r)]);
    std::fprintf(report, "wrote %s%s%s\n", out.c_str(), png.empty() ? "" : ", ", png.c_str());
    return 0;
}

} // namespace

void registerMap(CLI::App& app, int& exitCode)
{
    auto o = std::make_shared<MapOptions>();
    CLI::App* sub = app.add_subcommand("map", "Generate a 33 x 33 playability map (contact force x bow speed)");
    sub->add_option("--string", o->string, "String: G, D, A or E")->capture_default_str();
    sub->add_option("--note", o->note, "Stopped note on that string, e.g. C5");
    sub->add_option("--window", o->window,
                    "seconds (80 ms settling, 80 ms window: the shipped map) or periods (140 settling periods, 60-period window)")
        ->capture_default_str();
    sub->add_option("--beta", o->beta, "Bow position, fraction of the sounding length")->capture_default_str();
    sub->add_option("--out", o->out, "Map file (default map-<S>-<window>.csv)");
    auto* png = sub->add_option("--png", o->png, "Figure (default: the map file's name with .png)");
    sub->add_flag("--no-png", o->noPng, "Do not draw the figure")->excludes(png);
    addThreadsOption(sub, o->threads);
    sub->add_flag("--quiet", o->quiet, "No progress on stderr");
    sub->callback([o, &exitCode] { exitCode = runMap(*o); });
}

} // namespace arco::cli
