#include "experiments/FingeringMaps.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "control/MapGeneration.h"
#include "experiments/Invariance.h"
#include "physics/StringScheme.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

BowedStringSetup setupAt(const FingeredPosition& p)
{
    BowedStringSetup setup;
    setup.geometry.string = p.string();
    setup.geometry.semitones = p.semitones;
    return setup;
}

// Index of the open position of a string in `positions`.
std::size_t openIndex(const std::vector<FingeredPosition>& positions, int stringIndex)
{
    for (std::size_t k = 0; k < positions.size(); ++k)
        if (positions[k].stringIndex == stringIndex && positions[k].open())
            return k;
    return 0;
}

bool isHelmholtz(const MapCell& c) { return c.regime == Regime::Helmholtz; }

} // namespace

FingeringMapResult runFingeringMaps(const FingeringMapSettings& settings,
                                    const std::function<void(int, int, const std::string&)>& progress)
{
    FingeringMapResult r;
    r.positions = fingeredPositions();
    r.threads = settings.threads == 0 ? defaultThreadCount() : settings.threads;
    const int n = static_cast<int>(r.positions.size());
    const int total = 2 * n + static_cast<int>(settings.secondsStopsOnA.size());
    std::atomic<int> done{0};
    const auto tick = [&](const std::string& stage) {
        const int d = ++done;
        if (progress)
            progress(d, total, stage);
    };

    // 1. Sample-by-sample invariance of every stopped position against its open string.
    r.invariance.assign(r.positions.size(), 0.0);
    auto t0 = Clock::now();
    parallelFor(
        r.positions.size(),
        [&](std::size_t k) {
            const FingeredPosition& p = r.positions[k];
            if (p.open())
                return;
            const StringScheme scheme = makeStringScheme(setupAt(p).geometry);
            const auto samples = static_cast<std::size_t>(std::ceil(settings.invariancePeriods * scheme.sampleRate / scheme.f0));
            r.invariance[k] = stoppedPositionInvariance(p.string(), 0, p.semitones, samples).maxAbsDifference;
        },
        r.threads, [&] { tick("invariance"); });
    r.invarianceWallSeconds = secondsSince(t0);

    // 2. The forty 140-period maps, each on every thread (the batch engine, eight cells a lane set).
    MapGenerationSettings mapSettings;
    mapSettings.grid = settings.grid;
    mapSettings.window = periodsMapWindow();
    mapSettings.threads = r.threads;
    t0 = Clock::now();
    for (const FingeredPosition& p : r.positions) {
        r.periodsMaps.push_back(generateMap(setupAt(p), mapSettings));
        tick("periods map " + p.note + " on " + std::string(1, p.string().name));
    }
    r.periodsMapsWallSeconds = secondsSince(t0);
    for (std::size_t k = 0; k < r.positions.size(); ++k) {
        const PlayabilityMap& open = r.periodsMaps[openIndex(r.positions, r.positions[k].stringIndex)];
        const PlayabilityMap& m = r.periodsMaps[k];
        int differing = 0;
        double stick = 0.0;
        for (std::size_t c = 0; c < m.cells.size(); ++c) {
            differing += m.cells[c].regime != open.cells[c].regime;
            stick = std::max(stick, std::fabs(m.cells[c].stickFraction - open.cells[c].stickFraction));
        }
        r.differingCells.push_back(differing);
        r.stickFractionDifference.push_back(stick);
    }

    // 3. Seconds maps on A at the chosen stops, against that position's own periods map.
    mapSettings.window = secondsMapWindow();
    t0 = Clock::now();
    const int a = 2;
    for (int stop : settings.secondsStopsOnA) {
        SecondsMapCheck check;
        check.position = {a, stop, chromaticNoteName(kOpenStrings[a], stop)};
        check.seconds = generateMap(setupAt(check.position), mapSettings);
        tick("seconds map " + check.position.note + " on A");
        r.seconds.push_back(std::move(check));
    }
    r.secondsMapsWallSeconds = secondsSince(t0);
    const auto periodsAt = [&](int stop) -> const PlayabilityMap& {
        for (std::size_t k = 0; k < r.positions.size(); ++k)
            if (r.positions[k].stringIndex == a && r.positions[k].semitones == stop)
                return r.periodsMaps[k];
        return r.periodsMaps[openIndex(r.positions, a)];
    };
    // Cells the seconds map mislabels at each stop, and whether each set sits inside the open string's.
    const auto mislabeledSet = [&](const SecondsMapCheck& c) {
        const PlayabilityMap& periods = periodsAt(c.position.semitones);
        std::vector<bool> set(c.seconds.cells.size());
        for (std::size_t k = 0; k < set.size(); ++k)
            set[k] = !isHelmholtz(c.seconds.cells[k]) && isHelmholtz(periods.cells[k]);
        return set;
    };
    const SecondsMapCheck* open = nullptr;
    for (const SecondsMapCheck& c : r.seconds)
        if (c.position.open())
            open = &c;
    const std::vector<bool> openSet = open ? mislabeledSet(*open) : std::vector<bool>{};
    for (SecondsMapCheck& c : r.seconds) {
        const std::vector<bool> set = mislabeledSet(c);
        for (std::size_t k = 0; k < set.size(); ++k) {
            c.mislabeled += set[k];
            if (set[k] && open && !openSet[k])
                c.nestedInOpen = false;
            if (open)
                c.differingFromOpen += c.seconds.cells[k].regime != open->seconds.cells[k].regime;
        }
    }
    return r;
}

ResultTable fingeringMapRows(const FingeringMapResult& r)
{
    ResultTable rows;
    const std::size_t n = r.positions.size();

    double worst = 0.0;
    std::string worstNote;
    int stopped = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (r.positions[k].open())
            continue;
        ++stopped;
        if (r.invariance[k] >= worst) {
            worst = r.invariance[k];
            worstNote = r.positions[k].note + " on " + std::string(1, r.positions[k].string().name);
        }
    }
    rows.push_back({"fingering.invariance.max_abs_diff",
                    "largest |dv_rel| of any stopped position against its open string, 16 operating points", "m/s", 6.8e-13,
                    worst,
                    formatText("%d stopped positions; worst at ", stopped) + worstNote +
                        "; the paper compares F5 with G6 on E only; here every stopped position against its open string, "
                        "sample by sample from rest over 175 periods of the sounding note"});

    int differing = 0, positionsDiffering = 0;
    double stick = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        differing += r.differingCells[k];
        positionsDiffering += r.differingCells[k] > 0;
        stick = std::max(stick, r.stickFractionDifference[k]);
    }
    const int cells = r.periodsMaps.empty() ? 0 : r.periodsMaps.front().grid.cellCount();
    rows.push_back({"fingering.maps.differing_cells",
                    "cells of a stopped position's 140-period map whose regime differs from its open string's", "cells", 0.0,
                    static_cast<double>(differing),
                    formatText("summed over %d stopped positions x %d cells; ", stopped, cells) +
                        formatText("%d positions differ anywhere; largest |d stick fraction| in any cell %.3g", positionsDiffering,
                                   stick)});
    for (std::size_t k = 0; k < n; ++k) {
        if (!r.positions[k].open())
            continue;
        const char s = r.positions[k].string().name;
        const int helmholtz = r.periodsMaps[k].regimeCounts()[static_cast<std::size_t>(Regime::Helmholtz)];
        int minH = helmholtz, maxH = helmholtz;
        for (std::size_t j = 0; j < n; ++j)
            if (r.positions[j].stringIndex == r.positions[k].stringIndex) {
                const int h = r.periodsMaps[j].regimeCounts()[static_cast<std::size_t>(Regime::Helmholtz)];
                minH = std::min(minH, h);
                maxH = std::max(maxH, h);
            }
        rows.push_back({std::string("fingering.maps.helmholtz.") + s,
                        std::string("Helmholtz cells of the 140-period map at every position on ") + s, "cells",
                        s == 'A' ? ResultValue(163.0) : ResultValue(std::monostate{}), static_cast<double>(helmholtz),
                        formatText("open string; the string's positions range %d to %d", minH, maxH) +
                            (s == 'A' ? "; the paper: 163 at every position" : "")});
    }

    static const struct {
        int stop;
        double paper;
    } kPaperMislabeled[] = {{0, 57.0}, {3, 40.0}, {7, 28.0}};
    for (const SecondsMapCheck& c : r.seconds) {
        ResultValue paper = std::monostate{};
        for (const auto& p : kPaperMislabeled)
            if (p.stop == c.position.semitones)
                paper = p.paper;
        const int helmholtz = c.seconds.regimeCounts()[static_cast<std::size_t>(Regime::Helmholtz)];
        rows.push_back({"fingering.mislabeled." + c.position.note,
                        "cells unplayable in the seconds map at " + c.position.note + " on A but Helmholtz in its 140-period map",
                        "cells", paper, static_cast<double>(c.mislabeled),
                        formatText("seconds map (80 ms settling, 80 ms window) has %d Helmholtz cells; ", helmholtz) +
                            (c.nestedInOpen ? "nested inside the open string's set" : "NOT nested inside the open string's set")});
        if (!c.position.open())
            rows.push_back({"fingering.seconds.differing_percent." + c.position.note,
                            "cells of the seconds map at " + c.position.note + " whose regime differs from the open A seconds map",
                            "%", std::monostate{}, 100.0 * c.differingFromOpen / std::max(1, c.seconds.grid.cellCount()),
                            formatText("%d cells; the paper: seconds maps disagree with their open string by as much as 27%% "
                                       "of their cells, growing with the pitch ratio",
                                       c.differingFromOpen)});
    }

    rows.push_back({"fingering.maps.wall_seconds", "wall time of the forty 140-period maps", "s", std::monostate{},
                    r.periodsMapsWallSeconds,
                    formatText("%u threads, batch engine; the invariance checks took %.1f s and the seconds maps %.1f s",
                               r.threads, r.invarianceWallSeconds, r.secondsMapsWallSeconds)});
    return rows;
}

} // namespace arco
