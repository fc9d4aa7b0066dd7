#pragma once
// The Guettler rows of `arco reproduce guettler`: per string, at beta = 1/10 the cells that
// establish, the clean ones and the median a / F_N over each, and at beta = 1/20 the clean count,
// beside the paper's figures where it gives them.

#include <vector>

#include "experiments/GuettlerDiagram.h"
#include "experiments/ResultRow.h"

namespace arco {

// The betas the paper sweeps, and the id tag of each ("beta10", "beta20").
inline constexpr double kGuettlerBetas[] = {0.1, 0.05};
const char* guettlerBetaTag(double beta);

// Rows for every diagram given (any order); diagrams at other betas are skipped.
ResultTable guettlerRows(const std::vector<GuettlerDiagram>& diagrams);

} // namespace arco
