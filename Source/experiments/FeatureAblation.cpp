#include "experiments/FeatureAblation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/Format.h"

namespace arco {

namespace {

// Table "ablation": [group][string G D A E][architecture MLP GRU minGRU SSM], full minus ablated.
constexpr double kPaper[3][4][4] = {
    {{-1.1, 1.0, -5.2, -22.3}, {-3.7, 11.5, 1.6, 16.7}, {12.0, 8.0, 15.6, 14.0}, {1.2, 15.1, 15.1, 11.7}},
    {{6.9, 0.8, 17.1, -9.9}, {-1.8, 6.9, 3.6, 12.9}, {2.3, 3.2, 6.0, 5.8}, {3.6, 4.4, 14.1, 4.0}},
    {{3.4, -2.1, 7.5, -7.6}, {-7.3, 7.6, -3.8, 5.7}, {5.1, 2.9, 8.9, -2.8}, {2.5, -3.8, 9.4, 3.8}},
};
// The text's readings: cells (of 16) where removing the group hurts; the string state pooled per
// string (A and E are in the text, G and D are the means of the table's cells); its spread
// (range of the per-string means) across strings and across architectures.
constexpr double kPaperHurts[3] = {12, 14, 10};
constexpr double kPaperPooledState[4] = {-6.9, 6.525, 12.4, 10.8};
constexpr double kPaperSpreadStrings = 19.3, kPaperSpreadArchitectures = 6.8;

int paperColumn(Architecture a)
{
    switch (a) {
    case Architecture::Mlp: return 0;
    case Architecture::Gru: return 1;
    case Architecture::MinGru: return 2;
    case Architecture::Ssm: return 3;
    default: return -1;
    }
}

ResultValue paperCell(int group, int string, Architecture a)
{
    const int c = paperColumn(a);
    return c < 0 ? ResultValue(std::monostate{}) : ResultValue(kPaper[group][string][c]);
}

// The paired differences full - ablated of one cell, per seed and start, and the two means.
struct Cell {
    std::vector<double> differences;
    double full = 0.0, ablated = 0.0;
    int fullTips = 0, ablatedTips = 0, episodes = 0;
    long parameters = 0;
    double value() const { return full - ablated; }
};

Cell cellOf(const AblationRun& run, Architecture a, int string, int condition)
{
    Cell cell;
    std::vector<double> full, ablated;
    for (const RetrainResult& f : run.fits) {
        if (f.job.shape.architecture != a || f.job.stringIndex != string || f.job.condition != condition)
            continue;
        cell.parameters = f.parameters;
        for (const RetrainResult& g : run.fits) {
            const std::uint64_t pairedSeed = condition == kNullCondition ? f.job.seed - kNullSeedOffset : f.job.seed;
            if (g.job.shape.architecture != a || g.job.stringIndex != string || g.job.condition != 0 || g.job.seed != pairedSeed)
                continue;
            for (std::size_t k = 0; k < f.episodes.size(); ++k) {
                full.push_back(g.episodes[k].helmholtzPercent);
                ablated.push_back(f.episodes[k].helmholtzPercent);
                cell.differences.push_back(full.back() - ablated.back());
                cell.fullTips += g.episodes[k].completed;
                cell.ablatedTips += f.episodes[k].completed;
                ++cell.episodes;
            }
        }
    }
    cell.full = meanOf(full);
    cell.ablated = meanOf(ablated);
    return cell;
}

double range(const std::vector<double>& x)
{
    return x.empty() ? std::nan("") : *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
}

} // namespace

AblationRun runAblation(const std::array<TrainingData, 4>& data, const AblationSettings& settings,
                        const std::function<void(int, int)>& progress)
{
    std::array<std::vector<StrokeStart>, 4> starts;
    for (std::size_t s = 0; s < 4; ++s) {
        starts[s] = namedStarts(kOpenStrings[s]);
        for (StrokeStart& r : randomStarts(kOpenStrings[s], settings.randomStarts, settings.startSeed))
            starts[s].push_back(r);
    }
    std::vector<RetrainJob> jobs;
    for (Architecture a : settings.architectures)
        for (int s = 0; s < 4; ++s)
            for (int condition = 0; condition <= (settings.nullControl ? kNullCondition : kNullCondition - 1); ++condition)
                for (std::uint64_t seed : settings.seeds) {
                    const bool full = condition == 0 || condition == kNullCondition;
                    std::vector<int> columns =
                        full ? allFeatures() : featuresWithout(kAblationGroups[static_cast<std::size_t>(condition - 1)]);
                    const ModelShape shape{a, 0, static_cast<int>(columns.size())};
                    const std::uint64_t trainingSeed = condition == kNullCondition ? seed + kNullSeedOffset : seed;
                    jobs.push_back({shape, std::move(columns), s, trainingSeed, condition});
                }
    return runRetrainJobs(data, std::move(starts), jobs, settings.training, settings.threads, progress);
}

ResultTable ablationRows(const AblationRun& run, const AblationSettings& settings)
{
    ResultTable rows;
    const int starts = static_cast<int>(run.starts[0].size());
    const std::string protocol =
        formatText("%d starts (4 named + %d uniform in the box, start seed %llu), training seed(s) ", starts,
                   settings.randomStarts, static_cast<unsigned long long>(settings.startSeed)) +
        joinSeeds(settings.seeds) + (settings.seeds.size() == 1 ? " (one fit per cell)" : "");
    std::array<int, 3> hurts{}, cells{};
    // String state only: per-string and per-architecture collections for the pooled readings.
    std::array<std::vector<double>, 4> stateByString, stateDiffsByString;
    std::vector<std::vector<double>> stateByArch(settings.architectures.size());

    for (std::size_t g = 0; g < kAblationGroups.size(); ++g) {
        const FeatureGroup group = kAblationGroups[g];
        for (int s = 0; s < 4; ++s)
            for (std::size_t ai = 0; ai < settings.architectures.size(); ++ai) {
                const Architecture a = settings.architectures[ai];
                const Cell cell = cellOf(run, a, s, static_cast<int>(g) + 1);
                if (cell.episodes == 0)
                    continue;
                ++cells[g];
                hurts[g] += cell.value() > 0.0;
                if (group == FeatureGroup::StringState) {
                    stateByString[static_cast<std::size_t>(s)].push_back(cell.value());
                    stateByArch[ai].push_back(cell.value());
                    for (double d : cell.differences)
                        stateDiffsByString[static_cast<std::size_t>(s)].push_back(d);
                }
                const std::string id = std::string("ablation.") + kOpenStrings[static_cast<std::size_t>(s)].name + "." +
                                       std::string(architectureId(a)) + "." + std::string(featureGroupId(group));
                const std::string note =
                    formatText("full %.1f%%, without %.1f%% (paired p = %.3f, sign flips); tips %d and %d of %d; ", cell.full,
                               cell.ablated, signFlipPValue(cell.differences), cell.fullTips, cell.ablatedTips,
                               cell.episodes) +
                    formatText("retrained from scratch on %zu inputs, %ld parameters; ", featuresWithout(group).size(),
                               cell.parameters) +
                    protocol;
                rows.push_back({id, "full minus ablated mean % Helmholtz, without " + std::string(featureGroupName(group)),
                                "points", paperCell(static_cast<int>(g), s, a), cell.value(), note});
            }
    }

    for (std::size_t g = 0; g < kAblationGroups.size(); ++g) {
        if (cells[g] == 0)
            continue;
        const FeatureGroup group = kAblationGroups[g];
        const bool most = 2 * hurts[g] > cells[g];
        std::string verdict = formatText("removing it hurts in %d of %d cells: ", hurts[g], cells[g]);
        if (group == FeatureGroup::PreviousCommands)
            verdict += most ? "the paper's reading (it hurts in most cells, 14 of 16, the one near-consistent sign) holds"
                            : "the paper's reading (it hurts in most cells, 14 of 16) does not hold";
        else
            verdict += most ? "it hurts in most cells, as in the paper" : "it does not hurt in most cells, unlike the paper";
        rows.push_back({"ablation.hurts." + std::string(featureGroupId(group)),
                        "cells in which removing " + std::string(featureGroupName(group)) + " hurts", "cells",
                        cells[g] == 16 ? ResultValue(kPaperHurts[g]) : ResultValue(std::monostate{}),
                        static_cast<double>(hurts[g]), verdict + (cells[g] == 16 ? "" : "; the paper counts 16 cells")});
    }

    // The null control: what retraining with another seed alone does to each cell.
    std::vector<double> nulls;
    for (int s = 0; s < 4; ++s)
        for (Architecture a : settings.architectures) {
            const Cell cell = cellOf(run, a, s, kNullCondition);
            if (cell.episodes == 0)
                continue;
            nulls.push_back(cell.value());
            rows.push_back({std::string("ablation.") + kOpenStrings[static_cast<std::size_t>(s)].name + "." +
                                std::string(architectureId(a)) + ".null",
                            "full minus the same full model retrained with seed + 1000 (retraining noise)", "points",
                            std::monostate{}, cell.value(),
                            formatText("full %.1f%%, reseeded %.1f%% (paired p = %.3f); not in the paper: an ablation entry "
                                       "of this size is what retraining alone produces; ",
                                       cell.full, cell.ablated, signFlipPValue(cell.differences)) +
                                protocol});
        }
    if (!nulls.empty()) {
        double squares = 0.0, largest = 0.0;
        for (double v : nulls) {
            squares += v * v;
            largest = std::max(largest, std::fabs(v));
        }
        const double rms = std::sqrt(squares / static_cast<double>(nulls.size()));
        const std::string note = formatText("over %zu cells; the same model, the same data and starts, another training seed: "
                                            "entries of Table 'ablation' smaller than this are not distinguishable from "
                                            "reseeding at one fit per cell",
                                            nulls.size());
        rows.push_back({"ablation.null.rms", "root mean square of the retraining-noise differences", "points",
                        std::monostate{}, rms, note});
        rows.push_back({"ablation.null.max", "largest retraining-noise difference", "points", std::monostate{}, largest, note});
    }

    std::vector<double> perString, perArch;
    std::array<double, 4> pooled{};
    for (std::size_t s = 0; s < 4; ++s) {
        if (stateByString[s].empty())
            continue;
        pooled[s] = meanOf(stateByString[s]);
        perString.push_back(pooled[s]);
        rows.push_back({std::string("ablation.pooled.state.") + kOpenStrings[s].name,
                        "full minus ablated, string state removed, mean over the architectures", "points",
                        kPaperPooledState[s], pooled[s],
                        formatText("paired p = %.3f over %zu paired episodes (sign flips)", signFlipPValue(stateDiffsByString[s]),
                                   stateDiffsByString[s].size()) +
                            (s < 2 ? "; paper value: the mean of the table's four cells (the text gives A and E)" : "")});
    }
    for (const std::vector<double>& a : stateByArch)
        if (!a.empty())
            perArch.push_back(meanOf(a));
    if (perString.size() == 4 && perArch.size() >= 2) {
        const double byString = range(perString), byArch = range(perArch);
        const bool signs = pooled[0] < 0.0 && pooled[2] > 0.0 && pooled[3] > 0.0;
        const std::string reading =
            std::string("the paper's reading that the effect is a property of the string (spread across strings above the "
                        "spread across architectures) ") +
            (byString > byArch ? "holds" : "does not hold") +
            formatText(" (%.1f against %.1f points); ", byString, byArch) +
            "that removing the string state hurts on A and E and helps on G " + (signs ? "holds" : "does not hold");
        rows.push_back({"ablation.spread.state.strings", "range of the per-string means, string state removed", "points",
                        kPaperSpreadStrings, byString, reading});
        rows.push_back({"ablation.spread.state.architectures", "range of the per-architecture means, string state removed",
                        "points", perArch.size() == 4 ? ResultValue(kPaperSpreadArchitectures) : ResultValue(std::monostate{}),
                        byArch, reading});
    }
    rows.push_back(wallTimeRow(run, "ablation.wall_seconds"));
    return rows;
}

} // namespace arco
