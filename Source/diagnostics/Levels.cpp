#include "diagnostics/Levels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace arco {

namespace {

constexpr int kOversample = 4;
constexpr int kHalfTaps = 16;  // taps on each side of the interpolated point

double besselI0(double x)
{
    double sum = 1.0, term = 1.0;
    for (int k = 1; k < 40; ++k) {
        term *= (x / (2.0 * k)) * (x / (2.0 * k));
        sum += term;
    }
    return sum;
}

// Interpolation taps for the phases 1..3 of 4 between two samples.
using Phase = std::array<double, 2 * kHalfTaps>;
std::array<Phase, kOversample - 1> designTaps()
{
    std::array<Phase, kOversample - 1> taps{};
    const double beta = 8.0;
    for (int p = 1; p < kOversample; ++p) {
        const double frac = static_cast<double>(p) / kOversample;
        for (int i = 0; i < 2 * kHalfTaps; ++i) {
            const double t = static_cast<double>(i - kHalfTaps + 1) - frac;  // distance from the point, in samples
            const double sinc = t == 0.0 ? 1.0 : std::sin(std::numbers::pi * t) / (std::numbers::pi * t);
            const double r = t / (kHalfTaps + 1.0);
            const double window = std::fabs(r) < 1.0 ? besselI0(beta * std::sqrt(1.0 - r * r)) / besselI0(beta) : 0.0;
            taps[static_cast<std::size_t>(p - 1)][static_cast<std::size_t>(i)] = sinc * window;
        }
    }
    return taps;
}

} // namespace

double rmsOf(std::span<const float> x)
{
    double s = 0.0;
    for (float v : x)
        s += static_cast<double>(v) * v;
    return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

double peakOf(std::span<const float> x)
{
    double p = 0.0;
    for (float v : x)
        p = std::max(p, static_cast<double>(std::fabs(v)));
    return p;
}

double truePeakOf(std::span<const float> x)
{
    static const auto taps = designTaps();
    double p = peakOf(x);
    const auto n = static_cast<long>(x.size());
    for (long k = 0; k + 1 < n; ++k)
        for (const Phase& phase : taps) {
            // The point between x[k] and x[k+1]: taps i = 0..2H-1 weigh x[k - H + 1 + i].
            double y = 0.0;
            for (int i = 0; i < 2 * kHalfTaps; ++i) {
                const long j = k - kHalfTaps + 1 + i;
                if (j >= 0 && j < n)
                    y += phase[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(j)];
            }
            p = std::max(p, std::fabs(y));
        }
    return p;
}

double decibels(double level)
{
    return level > 0.0 ? 20.0 * std::log10(level) : -std::numeric_limits<double>::infinity();
}

double timeBelow(std::span<const float> x, double rate, double levelDb)
{
    const auto block = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.01 * rate)));
    const double threshold = std::pow(10.0, levelDb / 20.0);
    double lastAbove = -1.0;  // end of the last block above, s
    for (std::size_t start = 0; start < x.size(); start += block) {
        const std::size_t n = std::min(block, x.size() - start);
        if (rmsOf(x.subspan(start, n)) >= threshold)
            lastAbove = static_cast<double>(start + n) / rate;
    }
    return lastAbove < 0.0 ? 0.0 : lastAbove;
}

} // namespace arco
