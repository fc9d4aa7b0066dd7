#include "experiments/BudgetLadder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "learning/FeatureSubset.h"
#include "util/Format.h"

namespace arco {

namespace {

constexpr const char* kRungIds[4] = {"1.4k", "3k", "6k", "12k"};

// Table "ladder": [string G D A E][architecture GRU minGRU SSM MLP][rung] = {mse, helmholtz %}.
constexpr double kPaper[4][4][4][2] = {
    {{{0.185, 85.4}, {0.155, 70.8}, {0.134, 77.7}, {0.101, 36.0}},
     {{0.206, 87.5}, {0.177, 73.6}, {0.158, 69.9}, {0.148, 84.4}},
     {{0.209, 70.9}, {0.177, 74.1}, {0.158, 62.8}, {0.131, 47.8}},
     {{0.123, 90.5}, {0.102, 68.2}, {0.094, 69.4}, {0.089, 57.0}}},
    {{{0.240, 78.1}, {0.211, 66.9}, {0.166, 72.6}, {0.120, 57.7}},
     {{0.268, 69.4}, {0.233, 68.6}, {0.211, 65.0}, {0.194, 58.4}},
     {{0.270, 74.6}, {0.232, 59.4}, {0.204, 70.1}, {0.173, 63.0}},
     {{0.167, 57.0}, {0.139, 68.0}, {0.124, 61.3}, {0.117, 70.4}}},
    {{{0.194, 73.2}, {0.170, 69.8}, {0.130, 63.1}, {0.080, 59.7}},
     {{0.207, 59.8}, {0.190, 62.1}, {0.180, 68.4}, {0.174, 64.8}},
     {{0.220, 73.3}, {0.204, 64.8}, {0.190, 65.1}, {0.171, 69.6}},
     {{0.165, 72.2}, {0.148, 63.1}, {0.133, 68.8}, {0.120, 70.8}}},
    {{{0.187, 70.4}, {0.166, 61.9}, {0.137, 70.6}, {0.087, 66.5}},
     {{0.213, 56.1}, {0.197, 56.3}, {0.188, 56.5}, {0.183, 55.5}},
     {{0.219, 66.4}, {0.205, 68.7}, {0.198, 54.0}, {0.176, 52.3}},
     {{0.176, 67.1}, {0.158, 64.4}, {0.145, 59.5}, {0.132, 60.8}}},
};
// The text's readings, smallest against largest budget over the 16 cells.
constexpr double kPaperLossFalls = 16, kPaperLossFallMin = 14.3, kPaperLossFallMax = 59.0;
constexpr double kPaperClearFalls = 9, kPaperTies = 5, kPaperClearRises = 2, kPaperMeanChange = -11.1;
constexpr double kPaperMeanChangeByString[4] = {-27.2, -7.4, -3.4, -6.2};
constexpr double kPaperSdRises = 13;
// The paper's interpretability bar: closed-loop differences below it are ties (section
// "Architecture Comparison").
constexpr double kBar = 4.0;

int paperRow(Architecture a)
{
    switch (a) {
    case Architecture::Gru: return 0;
    case Architecture::MinGru: return 1;
    case Architecture::Ssm: return 2;
    case Architecture::Mlp: return 3;
    default: return -1;
    }
}

struct LadderCell {
    std::vector<double> mse, helmholtz;  // per seed
    long parameters = 0;
    ModelShape shape;
    int tips = 0, episodes = 0;
    int epochs = 0;  // summed over the seeds
};

LadderCell cellOf(const BudgetRun& run, Architecture a, int string, int rung)
{
    LadderCell c;
    for (const RetrainResult& f : run.fits)
        if (f.job.shape.architecture == a && f.job.stringIndex == string && f.job.condition == rung) {
            c.mse.push_back(f.trainingLoss);
            c.helmholtz.push_back(f.meanHelmholtz());
            c.parameters = f.parameters;
            c.shape = f.job.shape;
            c.epochs += f.epochs;
            for (const EpisodeSummary& e : f.episodes) {
                c.tips += e.completed;
                ++c.episodes;
            }
        }
    return c;
}

ResultValue paperOrNone(bool known, double v) { return known ? ResultValue(v) : ResultValue(std::monostate{}); }

} // namespace

ModelShape ladderShape(Architecture architecture, int rung)
{
    if (rung == 0)
        return {architecture, 0, kModelInputs};
    return shapeForBudget(architecture, kLadderBudgets[static_cast<std::size_t>(rung)]);
}

BudgetRun runBudgetLadder(const std::array<TrainingData, 4>& data, const BudgetSettings& settings,
                          const std::function<void(int, int)>& progress)
{
    std::array<std::vector<StrokeStart>, 4> starts;
    for (std::size_t s = 0; s < 4; ++s)
        starts[s] = namedStarts(kOpenStrings[s]);
    std::vector<RetrainJob> jobs;
    for (Architecture a : settings.architectures)
        for (int s = 0; s < 4; ++s)
            for (int rung : settings.rungs)
                for (std::uint64_t seed : settings.seeds)
                    jobs.push_back({ladderShape(a, rung), allFeatures(), s, seed, rung});
    return runRetrainJobs(data, std::move(starts), jobs, settings.training, settings.threads, progress);
}

ResultTable budgetRows(const BudgetRun& run, const BudgetSettings& settings)
{
    ResultTable rows;
    const std::string protocol = "mean of training seed(s) " + joinSeeds(settings.seeds) +
                                 (settings.seeds.size() == 3 ? "" : " (the paper: three)") +
                                 "; MSE of the normalised outputs over the training split, best-validation parameters";
    // Smallest against largest budget, per cell, when both were run.
    const bool ends = std::find(settings.rungs.begin(), settings.rungs.end(), 0) != settings.rungs.end() &&
                      std::find(settings.rungs.begin(), settings.rungs.end(), 3) != settings.rungs.end();
    int cells = 0, lossFalls = 0, clearFalls = 0, ties = 0, clearRises = 0, sdRises = 0;
    double minFall = INFINITY, maxFall = -INFINITY;
    std::vector<double> changes;
    std::array<std::vector<double>, 4> changesByString;

    for (int s = 0; s < 4; ++s)
        for (Architecture a : settings.architectures) {
            const int pr = paperRow(a);
            const std::string key =
                std::string("budget.") + kOpenStrings[static_cast<std::size_t>(s)].name + "." + std::string(architectureId(a));
            std::array<LadderCell, 4> rung{};
            for (int r : settings.rungs) {
                const LadderCell c = cellOf(run, a, s, r);
                rung[static_cast<std::size_t>(r)] = c;
                if (c.mse.empty())
                    continue;
                const double* paper = pr < 0 ? nullptr : kPaper[s][pr][r];
                const std::string spread =
                    c.mse.size() < 2 ? std::string("one seed, no spread; ")
                                     : formatText("sd across seeds %.1f points, loss sd %.3f; ",
                                                  sampleStandardDeviation(c.helmholtz), sampleStandardDeviation(c.mse));
                const std::string note =
                    describeShape(c.shape) + formatText(" (%ld parameters); ", c.parameters) + spread +
                    formatText("tips %d of %d; %.0f epochs per fit; ", c.tips, c.episodes,
                               static_cast<double>(c.epochs) / static_cast<double>(c.mse.size())) +
                    protocol;
                rows.push_back({key + "." + kRungIds[r] + ".mse", "training mean-squared error (normalised units)", "",
                                paperOrNone(paper, paper ? paper[0] : 0.0), meanOf(c.mse), note});
                rows.push_back({key + "." + kRungIds[r] + ".helmholtz", "% of steps in Helmholtz, mean over the four starts",
                                "%", paperOrNone(paper, paper ? paper[1] : 0.0), meanOf(c.helmholtz), note});
            }
            if (!ends || rung[0].mse.empty() || rung[3].mse.empty())
                continue;
            ++cells;
            const double lossSmall = meanOf(rung[0].mse), lossLarge = meanOf(rung[3].mse);
            lossFalls += lossLarge < lossSmall;
            const double fall = 100.0 * (lossSmall - lossLarge) / lossSmall;
            minFall = std::min(minFall, fall);
            maxFall = std::max(maxFall, fall);
            const double change = meanOf(rung[3].helmholtz) - meanOf(rung[0].helmholtz);
            changes.push_back(change);
            changesByString[static_cast<std::size_t>(s)].push_back(change);
            clearFalls += change < -kBar;
            clearRises += change > kBar;
            ties += std::fabs(change) <= kBar;
            sdRises += sampleStandardDeviation(rung[3].helmholtz) > sampleStandardDeviation(rung[0].helmholtz);
        }

    if (cells > 0) {
        const bool full = cells == 16;
        const std::string of = formatText(" (of %d cells, 1.4k against 12k%s)", cells, full ? "" : "; the paper's are of 16");
        rows.push_back({"budget.loss_falls", "cells whose training loss falls from the smallest to the largest budget",
                        "cells", paperOrNone(full, kPaperLossFalls), static_cast<double>(lossFalls),
                        std::string("the paper's reading that more parameters lower the training loss everywhere ") +
                            (lossFalls == cells ? "holds" : "does not hold") + of});
        rows.push_back({"budget.loss_fall_min", "smallest fall of the training loss, 1.4k to 12k", "%",
                        paperOrNone(full, kPaperLossFallMin), minFall, of});
        rows.push_back({"budget.loss_fall_max", "largest fall of the training loss, 1.4k to 12k", "%",
                        paperOrNone(full, kPaperLossFallMax), maxFall, of});
        const double mean = meanOf(changes);
        const bool notRaised = clearRises < cells / 2 && mean <= kBar;
        const bool falls = clearFalls > clearRises && mean < -kBar;
        const std::string reading =
            std::string("the reading that the extra parameters do not raise the closed-loop score ") +
            (notRaised ? "holds" : "does not hold") + "; the stronger one that it falls (paper: 9 clear falls, 5 ties, 2 rises, "
            "mean -11.1) " + (falls ? "holds" : "does not hold") +
            formatText(" (here %d falls, %d ties, %d rises, mean %+.1f; a change within %.0f points is a tie)", clearFalls,
                       ties, clearRises, mean, kBar) + of;
        rows.push_back({"budget.clear_falls", "cells whose Helmholtz % falls by more than 4 points, 1.4k to 12k", "cells",
                        paperOrNone(full, kPaperClearFalls), static_cast<double>(clearFalls), reading});
        rows.push_back({"budget.ties", "cells whose Helmholtz % changes by at most 4 points", "cells",
                        paperOrNone(full, kPaperTies), static_cast<double>(ties), reading});
        rows.push_back({"budget.clear_rises", "cells whose Helmholtz % rises by more than 4 points", "cells",
                        paperOrNone(full, kPaperClearRises), static_cast<double>(clearRises), reading});
        rows.push_back({"budget.mean_change", "mean change of the Helmholtz %, 1.4k to 12k", "points",
                        paperOrNone(full, kPaperMeanChange), mean, reading});
        for (std::size_t s = 0; s < 4; ++s)
            if (!changesByString[s].empty())
                rows.push_back({std::string("budget.mean_change.") + kOpenStrings[s].name,
                                "mean change of the Helmholtz % on this string, 1.4k to 12k", "points",
                                paperOrNone(changesByString[s].size() == 4, kPaperMeanChangeByString[s]),
                                meanOf(changesByString[s]), formatText("over %zu architectures", changesByString[s].size())});
        rows.push_back({"budget.sd_rises", "cells whose seed spread of the Helmholtz % rises, 1.4k to 12k", "cells",
                        paperOrNone(full, kPaperSdRises), static_cast<double>(sdRises),
                        std::string("the paper's reading that extra capacity makes the outcome less reproducible ") +
                            (2 * sdRises > cells ? "holds" : "does not hold") +
                            formatText(" (%d of %d cells; sd over %zu seeds)", sdRises, cells, settings.seeds.size()) +
                            (settings.seeds.size() < 2 ? "; one seed has no spread" : "")});
    }
    rows.push_back(wallTimeRow(run, "budget.wall_seconds"));
    return rows;
}

} // namespace arco
