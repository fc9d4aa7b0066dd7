#include "experiments/RankCorrelation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace arco {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


double pearson(std::span<const double> x, std::span<const double> y)
{
    const double n = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

} // namespace

std::vector<double> fractionalRanks(std::span<const double> x)
{
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    std::vector<double> ranks(x.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]])
            ++j;
        const double rank = 0.5 * static_cast<double>(i + j) + 1.0;  // mean of ranks i+1 .. j+1
        for (std::size_t k = i; k <= j; ++k)
            ranks[order[k]] = rank;
        i = j + 1;
    }
    return ranks;
}

RankCorrelation spearman(std::span<const double> x, std::span<const double> y)
{
    if (x.size() != y.size())
        throw std::invalid_argument("spearman: the two samples differ in length");
    std::vector<double> a, b;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isnan(x[i]) && !std::isnan(y[i])) {
            a.push_back(x[i]);
            b.push_back(y[i]);
        }
    RankCorrelation r;
    r.n = static_cast<int>(a.size());
    if (r.n < 3) {
        r.rho = r.p = kNaN;
        return r;
    }
    r.rho = pearson(fractionalRanks(a), fractionalRanks(b));
    if (std::isnan(r.rho)) {
        r.p = kNaN;
        return r;
    }
    const double dof = r.n - 2.0;
    const double rho = std::clamp(r.rho, -1.0, 1.0);
    r.p = std::fabs(rho) == 1.0 ? 0.0 : studentTwoSidedP(rho * std::sqrt(dof / (1.0 - rho * rho)), dof);
    return r;
}

} // namespace arco
