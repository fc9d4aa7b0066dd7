#pragma once
// Table "ablation" (paper section "Feature Ablation"): the controller retrained from scratch with
// one feature group removed, per string and architecture, against the full model over the same
// ten starts (the four named ones and six drawn from the command box), so the comparison is paired.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "experiments/ResultRow.h"
#include "experiments/RetrainedFits.h"
#include "learning/FeatureSubset.h"

namespace arco {

struct AblationSettings {
    std::vector<Architecture> architectures{Architecture::Mlp, Architecture::Gru, Architecture::MinGru,
                                            Architecture::Ssm};
    // Training seeds; every condition of a cell uses the same ones. The paper's table is one fit per
    // cell (it gives no seed count), so one seed is the default; with more, each cell's entry is the
    // mean over seeds of the paired difference.
    std::vector<std::uint64_t> seeds{1};
    int randomStarts = 6;            // the paper's six, beside the four named starts
    bool nullControl = true;         // also fit the reseeded full model (kNullCondition)
    std::uint64_t startSeed = 1;     // the stream the random starts are drawn from
    TrainingSettings training;       // its seed is replaced by each of `seeds`
    unsigned threads = 0;
};

// Condition 0 is the full model; 1 + g removes kAblationGroups[g]; kNullCondition is the full model
// again, retrained with seed + kNullSeedOffset: its difference from the full model is what retraining
// alone does to a cell, the yardstick for the ablation entries (the paper gives no such control).
inline constexpr std::array<FeatureGroup, 3> kAblationGroups{FeatureGroup::StringState, FeatureGroup::PreviousCommands,
                                                             FeatureGroup::StrokePosition};
inline constexpr int kNullCondition = 4;
inline constexpr std::uint64_t kNullSeedOffset = 1000;

// Ten starts per string; job.condition of each fit is 0 (full) or 1 + the removed group's index.
using AblationRun = RetrainRun;

// The jobs (architectures x 4 strings x (1 + 3 [+ 1 null]) conditions x seeds) and their results.
AblationRun runAblation(const std::array<TrainingData, 4>& data, const AblationSettings& settings,
                        const std::function<void(int done, int total)>& progress = {});

// ablation.<S>.<arch>.<state|commands|position>: full minus ablated mean Helmholtz %, in points;
// ablation.<S>.<arch>.null (full minus the reseeded full model); then the table's readings:
// ablation.hurts.<group> (cells where removing the group hurts), ablation.pooled.state.<S>,
// ablation.spread.state.strings|architectures, ablation.null.rms|max.
ResultTable ablationRows(const AblationRun& run, const AblationSettings& settings);

} // namespace arco
