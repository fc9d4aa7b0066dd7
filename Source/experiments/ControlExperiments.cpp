#include "experiments/ControlExperiments.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "util/Format.h"
#include "simulation/Parallel.h"
#include "control/Episode.h"
#include "control/MapLookupController.h"

namespace arco {

namespace {

constexpr std::array<Regime, 6> kRegimes{Regime::Helmholtz, Regime::MultipleSlipping, Regime::Raucous,
                                         Regime::Subharmonic, Regime::Sticking, Regime::Slipping};

// Paper section "Playability": the A string, seconds window.
ResultValue paperCount(char string, const std::string& window, Regime r)
{
    if (string != 'A')
        return std::monostate{};
    if (window == "periods")
        return r == Regime::Helmholtz ? ResultValue(163.0) : ResultValue(std::monostate{});
    switch (r) {
    case Regime::Helmholtz: return 118.0;
    case Regime::MultipleSlipping: return 459.0;
    case Regime::Raucous: return 324.0;
    case Regime::Subharmonic: return 106.0;
    default: return std::monostate{};  // the paper gives 82 for sticking and slipping together
    }
}

// Paper Table "baselines" (percent of steps in Helmholtz; negative = the dagger, stroke stalled).
// Hold has no hot row in the paper; the lookup's hot row on A is Table "ratelimit" nominal.
struct PaperBaseline {
    double value;
    bool completed;
    bool given;
};

PaperBaseline paperBaseline(bool lookup, int s, EpisodeStart start)
{
    static const PaperBaseline hold[4][4] = {
        // band, cold, hot, dist  for G, D, A, E
        {{94.3, true, true}, {0.2, false, true}, {0, false, false}, {27.3, false, true}},
        {{91.2, true, true}, {32.8, false, true}, {0, false, false}, {19.5, false, true}},
        {{80.3, true, true}, {15.0, false, true}, {0, false, false}, {5.5, false, true}},
        {{87.0, true, true}, {86.2, false, true}, {0, false, false}, {5.2, false, true}},
    };
    static const PaperBaseline look[4][4] = {
        {{98.2, true, true}, {94.8, true, true}, {0, false, false}, {94.3, true, true}},
        {{96.1, true, true}, {99.5, false, true}, {0, false, false}, {92.4, true, true}},
        {{95.0, true, true}, {99.8, false, true}, {47.7, true, true}, {77.5, true, true}},
        {{98.1, true, true}, {99.5, false, true}, {0, false, false}, {79.3, true, true}},
    };
    return (lookup ? look : hold)[s][static_cast<int>(start)];
}

constexpr std::array<EpisodeStart, 4> kStarts{EpisodeStart::Band, EpisodeStart::Cold, EpisodeStart::Hot,
                                              EpisodeStart::Disturbance};

} // namespace

ResultTable mapCountRows(const std::vector<PlayabilityMap>& maps)
{
    ResultTable rows;
    for (const PlayabilityMap& m : maps) {
        const std::string window = windowConventionName(m.window);
        const std::vector<int> counts = m.regimeCounts();
        for (Regime r : kRegimes) {
            const std::string id = std::string("map.") + m.string + "." + window + "." + std::string(regimeId(r));
            std::string note = "settle " + formatText("%g", m.window.settle) + ", window " + formatText("%g", m.window.length) + " " + window;
            if (m.string == 'A' && window == "seconds" && (r == Regime::Sticking || r == Regime::Slipping))
                note += formatText("; the paper gives 82 for sticking and slipping together (measured %d)",
                            counts[static_cast<std::size_t>(Regime::Sticking)] + counts[static_cast<std::size_t>(Regime::Slipping)]);
            rows.push_back({id, "cells classified " + std::string(regimeId(r)), "cells", paperCount(m.string, window, r),
                            static_cast<double>(counts[static_cast<std::size_t>(r)]), note});
        }
    }
    // Cells the shipped (seconds) map calls unplayable that the properly settled (periods) map calls Helmholtz.
    for (const PlayabilityMap& sec : maps) {
        if (sec.window.unit != AnalysisWindow::Unit::Seconds)
            continue;
        for (const PlayabilityMap& per : maps) {
            if (per.window.unit != AnalysisWindow::Unit::Periods || per.string != sec.string || !(per.grid == sec.grid))
                continue;
            int arriving = 0, leaving = 0, fromMultiple = 0, fromRaucous = 0;
            for (std::size_t k = 0; k < sec.cells.size(); ++k) {
                const bool hs = sec.cells[k].regime == Regime::Helmholtz, hp = per.cells[k].regime == Regime::Helmholtz;
                if (!hs && hp) {
                    ++arriving;
                    fromMultiple += sec.cells[k].regime == Regime::MultipleSlipping;
                    fromRaucous += sec.cells[k].regime == Regime::Raucous;
                }
                leaving += hs && !hp;
            }
            const std::string id = std::string("map.") + sec.string + ".mislabeled";
            rows.push_back({id, "cells unplayable in the seconds map but Helmholtz in the periods map", "cells",
                            sec.string == 'A' ? ResultValue(57.0) : ResultValue(std::monostate{}), static_cast<double>(arriving),
                            formatText("%d from multiple slipping, ", fromMultiple) + formatText("%d from raucous; ", fromRaucous) +
                                formatText("%d cells leave Helmholtz the other way", leaving) +
                                (sec.string == 'A' ? " (paper: 27 from multiple, 30 from raucous, 12 leave)" : "")});
        }
    }
    return rows;
}

ResultTable baselineRows(const std::array<PlayabilityMap, 4>& lookupMaps, unsigned threads, const ProgressCallback& progress,
                         LookupMetric metric)
{
    struct Job {
        bool lookup;
        int string;
        EpisodeStart start;
        EpisodeSummary summary;
    };
    std::vector<Job> jobs;
    for (bool lookup : {false, true})
        for (int s = 0; s < 4; ++s)
            for (EpisodeStart st : kStarts)
                jobs.push_back({lookup, s, st, {}});
    std::atomic<int> done{0};
    parallelFor(
        jobs.size(),
        [&](std::size_t k) {
            Job& j = jobs[k];
            BowedStringSetup setup;
            setup.geometry.string = kOpenStrings[static_cast<std::size_t>(j.string)];
            if (j.lookup) {
                MapLookupController c(lookupMaps[static_cast<std::size_t>(j.string)], metric);
                j.summary = runEpisode(setup, c, j.start).summary;
            } else {
                HoldController c;
                j.summary = runEpisode(setup, c, j.start).summary;
            }
        },
        threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, static_cast<int>(jobs.size()), "episodes");
        });

    ResultTable rows;
    for (const Job& j : jobs) {
        const std::string id = std::string("baselines.") + (j.lookup ? "lookup." : "hold.") +
                               kOpenStrings[static_cast<std::size_t>(j.string)].name + "." +
                               std::string(episodeStartId(j.start));
        const PaperBaseline p = paperBaseline(j.lookup, j.string, j.start);
        std::string note = formatText("%d steps, final s = %.3f", j.summary.steps, j.summary.finalPosition);
        if (!j.summary.completed)
            note += "; the stroke never reached the tip (the paper's dagger: a regime score on such a run is not meaningful)";
        if (p.given && p.completed != j.summary.completed)
            note += p.completed ? "; the paper's stroke completed" : "; the paper's stroke stalled";
        if (j.lookup && p.given && j.summary.helmholtzPercent < p.value - 10.0)
            note += "; more than 10 points below the paper: docs/maps.md, 'Why the lookup trails the paper' "
                    "(arco reproduce baselines --bound searches every rate-limited path)";
        rows.push_back({id, std::string(j.lookup ? "map lookup" : "held commands") + ", percent of steps in Helmholtz",
                        "%", p.given ? ResultValue(p.value) : ResultValue(std::monostate{}), j.summary.helmholtzPercent, note});
        rows.push_back({id + ".complete", "stroke reached the tip (1 yes, 0 no)", "",
                        p.given ? ResultValue(p.completed ? 1.0 : 0.0) : ResultValue(std::monostate{}),
                        j.summary.completed ? 1.0 : 0.0, ""});
    }
    return rows;
}

ResultTable ladderRows(const PlayabilityMap& mapA, unsigned threads)
{
    struct Rung {
        const char* id;
        double increment;
        double intervalMs;
        double paperSteps;
        double paperHelmholtz;
        EpisodeSummary summary;
    };
    std::vector<Rung> rungs{{"nominal", 1, 35.0, 44, 47.7, {}},        {"increment_x2", 2, 35.0, 44, 63.6, {}},
                            {"increment_x4", 4, 35.0, 44, 79.5, {}},   {"increment_x8", 8, 35.0, 44, 88.6, {}},
                            {"interval_17.5ms", 1, 17.5, 87, 74.7, {}}, {"interval_8.75ms", 1, 8.75, 175, 82.2, {}}};
    parallelFor(
        rungs.size(),
        [&](std::size_t k) {
            Rung& r = rungs[k];
            BowedStringSetup setup;  // A
            EpisodeOptions options;
            options.control.stepSeconds = r.intervalMs * 1e-3;
            options.control.maxFrogForceStep *= r.increment;
            options.control.maxBowSpeedStep *= r.increment;
            MapLookupController c(mapA);
            r.summary = runEpisode(setup, c, EpisodeStart::Hot, options).summary;
        },
        threads);
    ResultTable rows;
    for (const Rung& r : rungs) {
        const std::string id = std::string("ladder.") + r.id;
        const std::string what = formatText("increment x%g, interval %g ms", r.increment, r.intervalMs);
        const double periods = r.intervalMs * 1e-3 * 440.0;
        rows.push_back({id + ".helmholtz", "map lookup from the hot start on A, percent of steps in Helmholtz", "%",
                        r.paperHelmholtz, r.summary.helmholtzPercent,
                        what + formatText(" (%.1f nominal periods per step)", periods) +
                            (r.summary.completed ? "" : "; stroke did not reach the tip")});
        rows.push_back({id + ".steps", "control steps in the stroke", "steps", r.paperSteps,
                        static_cast<double>(r.summary.steps), what});
    }
    return rows;
}

} // namespace arco
