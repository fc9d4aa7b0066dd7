#include "experiments/LeastSquares.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace arco {

LinearFit fitLinear(const std::vector<std::vector<double>>& columns, const std::vector<double>& y)
{
    const auto n = static_cast<Eigen::Index>(y.size());
    const auto p = static_cast<Eigen::Index>(columns.size());
    if (p == 0 || n <= p)
        throw std::invalid_argument("fitLinear: " + std::to_string(n) + " observations for " + std::to_string(p) +
                                    " parameters; need more observations than parameters");
    Eigen::MatrixXd x(n, p);
    for (Eigen::Index c = 0; c < p; ++c) {
        if (static_cast<Eigen::Index>(columns[static_cast<std::size_t>(c)].size()) != n)
            throw std::invalid_argument("fitLinear: column " + std::to_string(c) + " has a different length from y");
        for (Eigen::Index i = 0; i < n; ++i)
            x(i, c) = columns[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
    if (qr.rank() < p)
        throw std::invalid_argument("fitLinear: the regressors are collinear (rank " + std::to_string(qr.rank()) + " of " +
                                    std::to_string(p) + ")");
    const Eigen::VectorXd b = qr.solve(yv);
    const Eigen::VectorXd residual = yv - x * b;
    LinearFit fit;
    fit.observations = static_cast<int>(n);
    fit.parameters = static_cast<int>(p);
    fit.residualSumOfSquares = residual.squaredNorm();
    fit.totalSumOfSquares = (yv.array() - yv.mean()).square().sum();
    const double s2 = fit.residualSumOfSquares / static_cast<double>(n - p);
    const Eigen::MatrixXd covariance = s2 * (x.transpose() * x).inverse();
    for (Eigen::Index c = 0; c < p; ++c) {
        fit.coefficients.push_back(b(c));
        fit.standardErrors.push_back(std::sqrt(std::max(0.0, covariance(c, c))));
    }
    return fit;
}

LinearFit fitLine(const std::vector<double>& x, const std::vector<double>& y)
{
    return fitLinear({std::vector<double>(x.size(), 1.0), x}, y);
}

NestedFTest nestedFTest(const LinearFit& full, double restrictedRss, int restrictions)
{
    NestedFTest test;
    test.numeratorDof = restrictions;
    test.denominatorDof = full.degreesOfFreedom();
    if (restrictions <= 0 || test.denominatorDof <= 0 || !(full.residualSumOfSquares > 0.0)) {
        test.f = std::numeric_limits<double>::quiet_NaN();
        test.p = std::numeric_limits<double>::quiet_NaN();
        return test;
    }
    test.f = ((restrictedRss - full.residualSumOfSquares) / restrictions) / (full.residualSumOfSquares / test.denominatorDof);
    test.p = fDistributionUpperTail(test.f, restrictions, test.denominatorDof);
    return test;
}

double mean(const std::vector<double>& v)
{
    double s = 0.0;
    for (double x : v)
        s += x;
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : s / static_cast<double>(v.size());
}

double median(std::vector<double> v)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double akaike(double rss, int observations, int parameters)
{
    return observations * std::log(rss / observations) + 2.0 * parameters;
}

double bayesian(double rss, int observations, int parameters)
{
    return observations * std::log(rss / observations) + std::log(static_cast<double>(observations)) * parameters;
}

} // namespace arco
