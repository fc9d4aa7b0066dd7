#include "instrument/Intonation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "diagnostics/Parabola.h"

namespace arco {

void Intonation::prepare(double nominalPeriod)
{
    window_ = static_cast<int>(std::lround(2.0 * nominalPeriod));
    const double longest = std::ceil((1.0 + kSearchSpan) * nominalPeriod) + 6.0;
    const int lags = static_cast<int>(std::ceil((1.0 + kSearchSpan) * nominalPeriod) - std::floor((1.0 - kSearchSpan) * nominalPeriod)) + 1;
    if (!(nominalPeriod > 8.0) || window_ > kMaxWindow || window_ + 2.0 * longest + 2.0 > kRingLength || lags > kMaxLags)
        throw std::invalid_argument("intonation: the string's period must be 8.." +
                                    std::to_string(kMaxWindow / 2) + " samples, got " + std::to_string(nominalPeriod));
    nominal_ = nominalPeriod;
    smoothing_ = 1.0 - std::exp(-static_cast<double>(kHop) / (kTimeConstantPeriods * nominalPeriod));
    reset();
}

void Intonation::reset()
{
    ring_.fill(0.0);
    write_ = filled_ = sinceMeasure_ = 0;
    logRatio_ = 0.0;
    locked_ = false;
    octaveHeard_ = false;
    lastPeriod_ = 0.0;
    lastAperiodicity_ = 1.0;
}

double Intonation::clockScale(double amount) const
{
    if (!(amount > 0.0))
        return 1.0;
    return std::exp(std::min(amount, 1.0) * logRatio_);
}

double Intonation::heardPeriod() const { return nominal_ * std::exp(logRatio_); }

double Intonation::difference(int lag) const
{
    const double* x = newest();
    double sum = 0.0;
    for (int j = 0; j < window_; ++j) {
        const double e = x[-j] - x[-j - lag];
        sum += e * e;
    }
    return sum;
}

void Intonation::differences(int from, int to, double* out) const
{
    // Four lags at a time, each lag's sum in a register of its own and accumulated over the window
    // in the same order as difference(): the same sums, bit for bit, with four independent chains
    // (the sums kept in memory and updated lag by lag were a store and a load per term).
    const double* x = newest();
    const int count = to - from + 1;
    int k = 0;
    for (; k + 4 <= count; k += 4) {
        const double* lagged = x - from - k;
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
        for (int j = 0; j < window_; ++j) {
            const double a = x[-j];
            const double* b = lagged - j;
            const double e0 = a - b[0], e1 = a - b[-1], e2 = a - b[-2], e3 = a - b[-3];
            s0 += e0 * e0;
            s1 += e1 * e1;
            s2 += e2 * e2;
            s3 += e3 * e3;
        }
        out[k] = s0;
        out[k + 1] = s1;
        out[k + 2] = s2;
        out[k + 3] = s3;
    }
    for (; k < count; ++k)
        out[k] = difference(from + k);
}

void Intonation::measure()
{
    const int lo = static_cast<int>(std::floor((1.0 - kSearchSpan) * nominal_));
    const int hi = static_cast<int>(std::ceil((1.0 + kSearchSpan) * nominal_));
    // Two periods back at the longest lag, and one lag beyond for the parabola.
    if (filled_ < window_ + 2 * hi + 3)
        return;
    // The window's variance, its DC (the bow's static pull on the bridge) removed.
    double sum = 0.0, squares = 0.0;
    for (int j = 0; j < window_ + hi; ++j) {
        const double x = sample(j);
        sum += x;
        squares += x * x;
    }
    const double count = window_ + hi;
    const double variance = std::max(0.0, squares / count - (sum / count) * (sum / count));
    if (std::sqrt(variance) < kForceFloor)
        return;  // at rest: hold

    // The lags to search: near the last period once locked, the whole span otherwise.
    int from = lo, to = hi;
    if (locked_) {
        const auto centre = static_cast<int>(std::lround(lastPeriod_));
        from = std::max(lo, centre - 4);
        to = std::min(hi, centre + 4);
    }
    std::array<double, kMaxLags> values{};
    differences(from, to, values.data());
    int best = from;
    double bestValue = values[0];
    for (int lag = from + 1; lag <= to; ++lag) {
        const double v = values[static_cast<std::size_t>(lag - from)];
        if (v < bestValue) {
            bestValue = v;
            best = lag;
        }
    }
    if (locked_ && (best == from || best == to) && (from > lo || to < hi)) {
        locked_ = octaveHeard_ = false;  // the period moved out of the narrow search: look everywhere next time
        return;
    }
    lastAperiodicity_ = bestValue / (2.0 * window_ * variance);
    if (!(lastAperiodicity_ < kPeriodicAperiodicity) || best <= lo || best >= hi) {
        locked_ = octaveHeard_ = false;
        return;  // not a periodic window (or no period in the span): hold
    }
    // Refined at twice the period (see the header).
    // best is inside [from, to] here, so its neighbours' differences are already in `values`.
    const double first = refinedMinimum(
        [&](long lag) { return lag >= from && lag <= to ? values[static_cast<std::size_t>(lag - from)] : difference(static_cast<int>(lag)); },
        best, best - 1, best + 1, 0);
    const double period =
        0.5 * refinedMinimum([this](long lag) { return difference(static_cast<int>(lag)); }, std::lround(2.0 * first),
                             2L * lo, 2L * hi + 2);
    lastPeriod_ = period;
    locked_ = true;
    if (listensForOctave_) {
        // Half a period back, at the nearer of the two whole lags around it.
        const int half = static_cast<int>(std::floor(0.5 * period));
        const double halfDifference = std::min(difference(half), difference(half + 1));
        octaveHeard_ = halfDifference / (2.0 * window_ * variance) < kOctaveAperiodicity;
    }
    logRatio_ += smoothing_ * (std::log(period / nominal_) - logRatio_);
}

} // namespace arco
