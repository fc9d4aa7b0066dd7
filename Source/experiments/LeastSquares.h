#pragma once
// Ordinary least squares with the usual standard errors, and the few distributions its tests need:
// what the power-law fits of the Schelleng experiment (log force on log Z, log v_b, log beta) use.

#include <stdexcept>
#include <vector>

#include "experiments/Distributions.h"

namespace arco {

struct LinearFit {
    std::vector<double> coefficients;     // in the order of the design's columns
    std::vector<double> standardErrors;   // sqrt of the diagonal of s^2 (X'X)^-1
    double residualSumOfSquares = 0.0;
    double totalSumOfSquares = 0.0;       // about the mean of y
    int observations = 0;
    int parameters = 0;
    double rSquared() const { return totalSumOfSquares > 0.0 ? 1.0 - residualSumOfSquares / totalSumOfSquares : 0.0; }
    int degreesOfFreedom() const { return observations - parameters; }
};

// y = X b + e, least squares; `columns[c][i]` is regressor c at observation i (put a column of
// ones in to have an intercept). Throws std::invalid_argument unless there are more observations
// than columns, every column has y's length, and X has full column rank.
LinearFit fitLinear(const std::vector<std::vector<double>>& columns, const std::vector<double>& y);

// Slope and intercept of y on x (coefficients {intercept, slope}).
LinearFit fitLine(const std::vector<double>& x, const std::vector<double>& y);


// The nested F test of a restriction that removes `restrictions` parameters from `full`, whose
// residual sum of squares becomes `restrictedRss`.
struct NestedFTest {
    double f = 0.0;
    int numeratorDof = 0;
    int denominatorDof = 0;
    double p = 0.0;
};
NestedFTest nestedFTest(const LinearFit& full, double restrictedRss, int restrictions);

// The fit `fit()` returns, or one without coefficients where the data cannot carry it (too few
// points, collinear regressors: a coarse scan can leave every cell at one value of a regressor).
template <class Fit>
LinearFit fitOrEmpty(Fit&& fit)
{
    try {
        return fit();
    } catch (const std::invalid_argument&) {
        return {};
    }
}

// Mean and median; NaN for no values.
double mean(const std::vector<double>& values);
double median(std::vector<double> values);

// Gaussian-likelihood information criteria up to a shared constant: n ln(RSS/n) + penalty * k.
double akaike(double rss, int observations, int parameters);
double bayesian(double rss, int observations, int parameters);

} // namespace arco
