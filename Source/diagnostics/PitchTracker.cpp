#include "diagnostics/PitchTracker.h"

#include "diagnostics/Parabola.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace arco {

namespace {

double difference(const float* x, std::size_t window, std::size_t lag)
{
    double sum = 0.0;
    for (std::size_t j = 0; j < window; ++j) {
        const double e = static_cast<double>(x[j]) - x[j + lag];
        sum += e * e;
    }
    return sum;
}

// The period, to a fraction of a sample. Near its minimum the difference function of a bowed
// string (a sawtooth-like wave, whose spectrum falls as 1/k) is V-shaped rather than parabolic,
// so a parabola through three lags misplaces the vertex by up to a tenth of a sample. The error
// is in samples, not in periods: refining at the m-th multiple of the period (the largest that
// fits in the lags searched) divides it by m.
double refinedPeriod(const float* x, std::size_t window, const std::vector<double>& d, std::size_t best, std::size_t tauMax)
{
    const ParabolaVertex first = parabolaMinimum(d[best - 1], d[best], d[best + 1]);
    const double period = static_cast<double>(best) + first.offset;
    const auto m = static_cast<std::size_t>(std::floor((static_cast<double>(tauMax) - 1.0) / period));
    if (m < 2)
        return period;
    const auto lag = static_cast<long>(std::lround(m * period));
    const double multiple = refinedMinimum([&](long tau) { return difference(x, window, static_cast<std::size_t>(tau)); },
                                           lag, 1, static_cast<long>(tauMax));
    return multiple / static_cast<double>(m);
}

} // namespace

double harmonicsToNoiseDb(double aperiodicity)
{
    if (!(aperiodicity > 1e-6))
        return 60.0;
    if (aperiodicity >= 1.0)
        return -60.0;
    return std::clamp(10.0 * std::log10((1.0 - aperiodicity) / aperiodicity), -60.0, 60.0);
}

std::vector<PitchFrame> trackPitch(std::span<const float> signal, double rate, const PitchTrackSettings& s)
{
    if (!(rate > 0.0) || !std::isfinite(rate))
        throw std::invalid_argument("pitch tracker: sample rate must be positive, got " + std::to_string(rate));
    if (!(s.minF0 > 0.0) || !(s.maxF0 > s.minF0))
        throw std::invalid_argument("pitch tracker: need 0 < minF0 < maxF0, got " + std::to_string(s.minF0) + " and " +
                                    std::to_string(s.maxF0));
    if (!(s.windowSeconds * s.minF0 >= 2.0))
        throw std::invalid_argument("pitch tracker: the window (" + std::to_string(s.windowSeconds) +
                                    " s) must hold two periods of minF0 (" + std::to_string(s.minF0) + " Hz)");
    if (!(s.hopSeconds > 0.0))
        throw std::invalid_argument("pitch tracker: hop must be positive, got " + std::to_string(s.hopSeconds));

    const auto window = static_cast<std::size_t>(std::lround(s.windowSeconds * rate));
    const auto tauMin = std::max<std::size_t>(2, static_cast<std::size_t>(std::floor(rate / s.maxF0)));
    const auto tauMax = static_cast<std::size_t>(std::ceil(rate / s.minF0)) + 1;  // +1: the parabola's right neighbour
    const double hop = s.hopSeconds * rate;
    std::vector<double> d(tauMax + 1, 0.0), cmnd(tauMax + 1, 1.0);
    std::vector<PitchFrame> frames;
    if (signal.size() < window + tauMax)
        return frames;
    const std::size_t lastStart = signal.size() - window - tauMax;
    for (std::size_t k = 0;; ++k) {
        const auto start = static_cast<std::size_t>(std::lround(k * hop));
        if (start > lastStart)
            break;
        const float* x = signal.data() + start;
        PitchFrame f;
        f.time = (static_cast<double>(start) + 0.5 * static_cast<double>(window)) / rate;
        double energy = 0.0;
        for (std::size_t j = 0; j < window; ++j)
            energy += static_cast<double>(x[j]) * x[j];
        f.rms = std::sqrt(energy / static_cast<double>(window));
        if (!(f.rms >= s.silenceRms)) {
            f.f0 = std::numeric_limits<double>::quiet_NaN();
            frames.push_back(f);
            continue;
        }
        double running = 0.0;
        for (std::size_t tau = 1; tau <= tauMax; ++tau) {
            const double sum = difference(x, window, tau);
            d[tau] = sum;
            running += sum;
            cmnd[tau] = running > 0.0 ? sum * static_cast<double>(tau) / running : 1.0;
        }
        const std::size_t last = tauMax - 1;  // the highest lag that still has a right neighbour
        std::size_t best = 0;
        for (std::size_t tau = tauMin; tau <= last; ++tau)
            if (cmnd[tau] < s.dipThreshold) {
                while (tau + 1 <= last && cmnd[tau + 1] < cmnd[tau])
                    ++tau;
                best = tau;
                break;
            }
        if (best == 0) {
            best = tauMin;
            for (std::size_t tau = tauMin; tau <= last; ++tau)
                if (cmnd[tau] < cmnd[best])
                    best = tau;
        }
        const ParabolaVertex dip = parabolaMinimum(cmnd[best - 1], cmnd[best], cmnd[best + 1]);
        f.f0 = rate / refinedPeriod(x, window, d, best, tauMax);
        f.aperiodicity = std::clamp(dip.value, 0.0, 1.0);
        frames.push_back(f);
    }
    return frames;
}

} // namespace arco
