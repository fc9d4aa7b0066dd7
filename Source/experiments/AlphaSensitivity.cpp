#include "experiments/AlphaSensitivity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "experiments/LearningExperiments.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

namespace {

// Paper Table "alpha": [string G D A E][architecture mlp gru mingru ssm][alpha_tip 1.00 .. 0.25].
constexpr double kPaperAlpha[4][4][5] = {
    {{92.5, 94.5, 94.5, 90.1, 78.7}, {86.1, 86.3, 79.9, 84.5, 86.3}, {65.3, 63.3, 71.2, 88.0, 85.6}, {43.3, 40.9, 37.2, 39.7, 64.1}},
    {{37.4, 48.1, 41.1, 31.8, 24.1}, {83.6, 71.8, 87.4, 91.7, 90.1}, {71.3, 66.7, 80.0, 65.6, 62.8}, {57.6, 72.5, 84.8, 89.8, 82.3}},
    {{65.1, 69.2, 82.2, 81.7, 79.2}, {36.6, 62.5, 69.9, 70.7, 71.6}, {37.7, 52.4, 81.6, 72.5, 79.8}, {63.3, 67.6, 76.9, 77.1, 78.9}},
    {{47.4, 44.0, 78.9, 74.6, 84.1}, {47.6, 77.5, 90.4, 84.0, 87.5}, {39.9, 72.6, 82.9, 69.2, 80.5}, {52.8, 75.2, 76.7, 78.7, 70.6}},
};

int alphaArchitectureIndex(Architecture a)
{
    for (std::size_t k = 0; k < kAlphaArchitectures.size(); ++k)
        if (kAlphaArchitectures[k] == a)
            return static_cast<int>(k);
    return -1;
}

int tipIndex(double tip)
{
    for (std::size_t k = 0; k < kAlphaTips.size(); ++k)
        if (kAlphaTips[k] == tip)
            return static_cast<int>(k);
    return -1;
}

// The readings the paper takes from one table of five scores per cell.
struct CellReadings {
    bool tipOneWorstOrSecond = false;  // alpha_tip = 1.00 is the worst or second worst of the five
    double tipOneCost = 0.0;           // the cell's best minus its 1.00 score
    bool nominalBest = false;          // 0.50 is (one of) the best
    double overestimateCost = 0.0;     // score(0.50) - score(1.00)
    double underestimateCost = 0.0;    // score(0.50) - score(0.25)
};

CellReadings readCell(const double (&score)[5])
{
    CellReadings r;
    const double best = *std::max_element(score, score + 5);
    int lower = 0;
    for (int k = 1; k < 5; ++k)
        lower += score[k] < score[0];
    r.tipOneWorstOrSecond = lower <= 1;
    r.tipOneCost = best - score[0];
    r.nominalBest = score[2] == best;
    r.overestimateCost = score[2] - score[0];
    r.underestimateCost = score[2] - score[4];
    return r;
}

struct ReadingTotals {
    int cells = 0, tipOneWorst = 0, nominalBest = 0;
    double minCost = INFINITY, maxCost = -INFINITY, over = 0.0, under = 0.0;
    void add(const CellReadings& r)
    {
        ++cells;
        if (r.tipOneWorstOrSecond) {
            ++tipOneWorst;
            minCost = std::min(minCost, r.tipOneCost);
            maxCost = std::max(maxCost, r.tipOneCost);
        }
        nominalBest += r.nominalBest;
        over += r.overestimateCost;
        under += r.underestimateCost;
    }
};

} // namespace

std::vector<AlphaEpisode> runAlphaSensitivity(const std::vector<TrainedNetwork>& networks, const AlphaSettings& settings,
                                              const std::function<void()>& progress)
{
    std::vector<AlphaEpisode> episodes;
    for (std::size_t n = 0; n < networks.size(); ++n)
        for (double tip : kAlphaTips)
            for (EpisodeStart start : settings.starts)
                episodes.push_back({static_cast<int>(n), tip, start, {}});
    parallelFor(
        episodes.size(),
        [&](std::size_t k) {
            AlphaEpisode& e = episodes[k];
            const TrainedNetwork& network = networks[static_cast<std::size_t>(e.network)];
            BowedStringSetup setup;
            setup.geometry.string = kOpenStrings[static_cast<std::size_t>(network.stringIndex)];
            EpisodeOptions options;
            options.control.alphaTip = e.alphaTip;  // the plant; the network still expects 0.5
            e.summary = runEpisode(setup, *network.controller(), e.start, options).summary;
        },
        settings.threads, progress);
    return episodes;
}

ResultTable alphaRows(const std::vector<TrainedNetwork>& networks, const std::vector<AlphaEpisode>& episodes,
                      const AlphaSettings& settings)
{
    ResultTable rows;
    ReadingTotals paperTotals, measuredTotals;
    std::string startIds;
    for (EpisodeStart s : settings.starts)
        startIds.append(startIds.empty() ? "" : "/").append(episodeStartId(s));
    for (std::size_t n = 0; n < networks.size(); ++n) {
        const TrainedNetwork& network = networks[n];
        const int ai = alphaArchitectureIndex(network.architecture);
        const int si = network.stringIndex;
        double measured[5] = {}, paper[5] = {};
        std::string perStart[5];
        int stalled[5] = {};
        for (const AlphaEpisode& e : episodes) {
            const int t = tipIndex(e.alphaTip);
            if (e.network != static_cast<int>(n) || t < 0)
                continue;
            measured[t] += e.summary.helmholtzPercent / static_cast<double>(settings.starts.size());
            perStart[t] += formatText(perStart[t].empty() ? "%.1f" : "/%.1f", e.summary.helmholtzPercent);
            stalled[t] += !e.summary.completed;
        }
        for (int t = 0; t < 5; ++t) {
            paper[t] = ai >= 0 ? kPaperAlpha[si][ai][t] : NAN;
            const std::string id = std::string("alpha.") + kOpenStrings[static_cast<std::size_t>(si)].name + "." +
                                   std::string(architectureId(network.architecture)) + "." + twoDecimals(kAlphaTips[t]);
            std::string note = network.origin + "; " + startIds + " = " + perStart[t];
            if (stalled[t])
                note += formatText("; %d stroke(s) did not reach the tip", stalled[t]);
            if (ai >= 0 && std::fabs(measured[t] - paper[t]) > 4.0)
                note += formatText("; misses the paper by %+.1f points", measured[t] - paper[t]);
            rows.push_back({id, "mean % of control steps in Helmholtz over the " + startIds + " starts, trained at alpha_tip 0.5",
                            "%", ai >= 0 ? ResultValue(paper[t]) : ResultValue(std::monostate{}), measured[t], note});
        }
        if (ai >= 0)
            paperTotals.add(readCell(paper));
        measuredTotals.add(readCell(measured));
    }

    const std::string cells = formatText("over %d cells of string x architecture", measuredTotals.cells) +
                              (measuredTotals.cells == 16 ? "" : " (the paper's 16)");
    const bool asymmetric = measuredTotals.over > measuredTotals.under;
    rows.push_back({"alpha.summary.tip1_worst_or_second", "cells where alpha_tip = 1.00 is the worst or second worst setting",
                    "cells", static_cast<double>(paperTotals.tipOneWorst), static_cast<double>(measuredTotals.tipOneWorst),
                    cells + (2 * measuredTotals.tipOneWorst > measuredTotals.cells
                                 ? "; holds: over-estimating the loss is expensive in most cells"
                                 : "; does not hold: 1.00 is the worst or second worst in at most half the cells")});
    rows.push_back({"alpha.summary.tip1_cost_min", "smallest cost of alpha_tip = 1.00 against the cell's best, in those cells",
                    "points", paperTotals.minCost,
                    measuredTotals.tipOneWorst ? ResultValue(measuredTotals.minCost) : ResultValue(std::monostate{}), cells});
    rows.push_back({"alpha.summary.tip1_cost_max", "largest cost of alpha_tip = 1.00 against the cell's best, in those cells",
                    "points", paperTotals.maxCost,
                    measuredTotals.tipOneWorst ? ResultValue(measuredTotals.maxCost) : ResultValue(std::monostate{}), cells});
    rows.push_back({"alpha.summary.nominal_best", "cells where the nominal 0.50 is the best setting (ties count)", "cells",
                    static_cast<double>(paperTotals.nominalBest), static_cast<double>(measuredTotals.nominalBest),
                    cells + "; the paper's text says five, its table has six with G's MLP tied at 0.75" +
                        (2 * measuredTotals.nominalBest < measuredTotals.cells
                                 ? "; holds: the nominal value is not generally the best"
                                 : "; does not hold: the nominal value is best in most cells")});
    const double pc = paperTotals.cells ? paperTotals.cells : 1.0, mc = measuredTotals.cells ? measuredTotals.cells : 1.0;
    rows.push_back({"alpha.summary.overestimate_cost", "mean of score(0.50) - score(1.00): assuming too much loss", "points",
                    paperTotals.over / pc, measuredTotals.over / mc, cells + "; the paper's value is computed from its table"});
    rows.push_back({"alpha.summary.underestimate_cost", "mean of score(0.50) - score(0.25): assuming too little loss", "points",
                    paperTotals.under / pc, measuredTotals.under / mc,
                    cells + (asymmetric ? "; the asymmetry holds: over-estimating costs more than under-estimating"
                                        : "; the asymmetry does not hold here: under-estimating costs as much or more")});
    return rows;
}

} // namespace arco
