#pragma once
// Table "ladder" (paper section "Capacity of the Function Approximator"): parameter budgets of
// about 1.4k, 3k, 6k and 12k for four architectures on four strings, a few seeds each; each cell the
// training mean-squared error and the % of control steps in Helmholtz motion over the four starts.
// How each architecture is widened is in learning/ModelSizing.h; the 1.4k rung is the paper's own
// board (1362-1382 parameters), the others the width whose count is nearest 3000, 6000, 12000.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "experiments/ResultRow.h"
#include "experiments/RetrainedFits.h"

namespace arco {

inline constexpr std::array<long, 4> kLadderBudgets{1400, 3000, 6000, 12000};

struct BudgetSettings {
    std::vector<Architecture> architectures{Architecture::Gru, Architecture::MinGru, Architecture::Ssm,
                                            Architecture::Mlp};
    std::vector<std::uint64_t> seeds{1, 2, 3};  // the paper's three
    std::vector<int> rungs{0, 1, 2, 3};         // indices into kLadderBudgets
    TrainingSettings training;                  // its seed is replaced by each of `seeds`
    unsigned threads = 0;
};

// The shape of a rung: the paper's widths at rung 0, the nearest count to the budget above.
ModelShape ladderShape(Architecture architecture, int rung);

// The four named starts per string; job.condition of each fit is its rung.
using BudgetRun = RetrainRun;

BudgetRun runBudgetLadder(const std::array<TrainingData, 4>& data, const BudgetSettings& settings,
                          const std::function<void(int done, int total)>& progress = {});

// budget.<S>.<arch>.<1.4k|3k|6k|12k>.<mse|helmholtz>, then the readings budget.loss_falls,
// budget.loss_fall_min|max, budget.clear_falls|ties|clear_rises, budget.mean_change[.<S>],
// budget.sd_rises (smallest against largest budget, four-point bar).
ResultTable budgetRows(const BudgetRun& run, const BudgetSettings& settings);

} // namespace arco
