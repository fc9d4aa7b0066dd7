#pragma once
// Spearman's rank correlation, as the paper quotes it for the acoustic measures against the
// mechanical Helmholtz percentage: the Pearson correlation of the ranks, ties given the mean of the
// ranks they span, with the usual two-sided p value from Student's t with n - 2 degrees of freedom,
// t = rho sqrt((n - 2) / (1 - rho^2)) (what scipy.stats.spearmanr reports).

#include <span>
#include <vector>

#include "experiments/Distributions.h"

namespace arco {

// Ranks 1..n, ties averaged ("fractional" ranking).
std::vector<double> fractionalRanks(std::span<const double> x);

struct RankCorrelation {
    double rho = 0.0;   // NaN when either variable is constant or n < 3
    double p = 0.0;     // two-sided; NaN with rho
    int n = 0;
};

// Pairs with a NaN on either side are left out. Throws std::invalid_argument for unequal lengths.
RankCorrelation spearman(std::span<const double> x, std::span<const double> y);

} // namespace arco
