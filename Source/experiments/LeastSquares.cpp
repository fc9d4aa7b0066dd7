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

namespace {

// Continued fraction of the incomplete beta function (modified Lentz), valid for
// x < (a + 1) / (a + b + 2); the caller uses the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) otherwise.
double betaContinuedFraction(double x, double a, double b)
{
    constexpr double tiny = 1e-300;
    constexpr double epsilon = 1e-15;
    double c = 1.0;
    double d = 1.0 - (a + b) * x / (a + 1.0);
    d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
    double h = d;
    for (int m = 1; m <= 10000; ++m) {
        const double m2 = 2.0 * m;
        const double even = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
        d = 1.0 + even * d;
        c = 1.0 + even / c;
        d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
        c = std::fabs(c) < tiny ? tiny : c;
        h *= d * c;
        const double odd = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
        d = 1.0 + odd * d;
        c = 1.0 + odd / c;
        d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
        c = std::fabs(c) < tiny ? tiny : c;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1.0) < epsilon)
            break;
    }
    return h;
}

} // namespace

double incompleteBeta(double x, double a, double b)
{
    if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0))
        throw std::invalid_argument("incompleteBeta: needs a, b > 0 and x in [0, 1]");
    if (x == 0.0 || x == 1.0)
        return x;
    const double logFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    if (x < (a + 1.0) / (a + b + 2.0))
        return std::exp(logFront) * betaContinuedFraction(x, a, b) / a;
    return 1.0 - std::exp(logFront) * betaContinuedFraction(1.0 - x, b, a) / b;
}

double fDistributionUpperTail(double f, double d1, double d2)
{
    if (!(f > 0.0))
        return 1.0;
    return incompleteBeta(d2 / (d2 + d1 * f), 0.5 * d2, 0.5 * d1);
}

double tTestTwoSided(double t, double dof)
{
    if (!std::isfinite(t))
        return 0.0;
    return incompleteBeta(dof / (dof + t * t), 0.5 * dof, 0.5);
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
