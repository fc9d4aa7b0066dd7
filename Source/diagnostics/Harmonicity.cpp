#include "diagnostics/Harmonicity.h"

#include <kiss_fftr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace arco {

namespace {

// How far from 1/q* the spectral peak of the fundamental is looked for. q* is a whole number of
// samples (0.9 % of the period at 440 Hz and 48 kHz), so the true f0 lies within about +-0.5 % of
// it; 5 % leaves room for a cepstral peak one sample off at the top of the band (1250 Hz) and is
// still well short of the next harmonic.
constexpr double kFundamentalSearch = 0.05;

struct KissDeleter {
    void operator()(kiss_fftr_state* cfg) const { kiss_fftr_free(cfg); }
};

} // namespace

struct HarmonicityAnalyzer::Fft {
    std::unique_ptr<kiss_fftr_state, KissDeleter> forward;
    std::vector<kiss_fft_cpx> spectrum;
};

HarmonicityAnalyzer::HarmonicityAnalyzer(double sampleRate, const CppSettings& settings)
    : sampleRate_(sampleRate)
{
    const CepstrumAnalyzer shape(sampleRate, settings);  // the same checks and the same sizes
    frameLength_ = shape.frameLength();
    fftSize_ = shape.fftSize();
    window_.resize(static_cast<std::size_t>(frameLength_));
    for (int n = 0; n < frameLength_; ++n)
        window_[static_cast<std::size_t>(n)] =
            static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / frameLength_));
    time_.assign(static_cast<std::size_t>(fftSize_), 0.0f);
    power_.assign(static_cast<std::size_t>(fftSize_ / 2 + 1), 0.0);
    fft_ = std::make_unique<Fft>();
    fft_->forward.reset(kiss_fftr_alloc(fftSize_, 0, nullptr, nullptr));
    if (!fft_->forward)
        throw std::bad_alloc();
    fft_->spectrum.assign(power_.size(), kiss_fft_cpx{0.0f, 0.0f});
}

HarmonicityAnalyzer::~HarmonicityAnalyzer() = default;
HarmonicityAnalyzer::HarmonicityAnalyzer(HarmonicityAnalyzer&&) noexcept = default;
HarmonicityAnalyzer& HarmonicityAnalyzer::operator=(HarmonicityAnalyzer&&) noexcept = default;

HarmonicityAnalyzer::Result HarmonicityAnalyzer::analyse(std::span<const double> frame, double peakQuefrency)
{
    if (frame.size() != static_cast<std::size_t>(frameLength_))
        throw std::invalid_argument("HarmonicityAnalyzer::analyse: the frame must hold frameLength() samples");
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double peak = 0.0;
    for (double v : frame)
        peak = std::max(peak, std::fabs(v));
    if (!std::isfinite(peak)) {
        std::fill(power_.begin(), power_.end(), nan);
        return {nan, nan};
    }
    if (peak == 0.0) {
        std::fill(power_.begin(), power_.end(), 0.0);
        return {nan, nan};
    }
    const double scale = 1.0 / peak;
    for (std::size_t n = 0; n < frame.size(); ++n)
        time_[n] = static_cast<float>(frame[n] * scale) * window_[n];
    kiss_fftr(fft_->forward.get(), time_.data(), fft_->spectrum.data());
    for (std::size_t k = 0; k < power_.size(); ++k) {
        const double re = fft_->spectrum[k].r, im = fft_->spectrum[k].i;
        power_[k] = re * re + im * im;
    }
    if (!(peakQuefrency > 0.0) || !std::isfinite(peakQuefrency))
        return {nan, nan};

    const double bin = binHertz();
    const int last = static_cast<int>(power_.size()) - 1;
    const auto binOf = [&](double hz) { return std::clamp(static_cast<int>(std::lround(hz / bin)), 0, last); };

    // The fundamental: the spectral peak near 1/q*, refined between bins.
    const double guess = 1.0 / peakQuefrency;
    const int lo = std::max(1, binOf(guess * (1.0 - kFundamentalSearch)));
    const int hi = std::min(last - 1, binOf(guess * (1.0 + kFundamentalSearch)));
    int best = lo;
    for (int k = lo; k <= hi; ++k)
        if (power_[static_cast<std::size_t>(k)] > power_[static_cast<std::size_t>(best)])
            best = k;
    double f0 = best * bin;
    const double a = power_[static_cast<std::size_t>(best - 1)], b = power_[static_cast<std::size_t>(best)],
                 c = power_[static_cast<std::size_t>(best + 1)];
    if (a > 0.0 && b > 0.0 && c > 0.0) {
        const double la = std::log(a), lb = std::log(b), lc = std::log(c);
        const double curvature = la - 2.0 * lb + lc;
        if (curvature < 0.0)
            f0 += bin * std::clamp(0.5 * (la - lc) / curvature, -0.5, 0.5);
    }

    // Energy on harmonics against all energy above the static part.
    const double halfWidth = 2.0 * sampleRate_ / frameLength_;  // Hann main lobe, Hz
    double total = 0.0, harmonic = 0.0;
    for (int k = 0; k <= last; ++k) {
        const double f = k * bin;
        if (f < halfWidth)
            continue;
        const double p = power_[static_cast<std::size_t>(k)];
        total += p;
        const double h = std::max(1.0, std::round(f / f0));
        if (std::fabs(f - h * f0) <= halfWidth)
            harmonic += p;
    }
    if (!(total > 0.0))
        return {nan, f0};
    return {harmonic / total, f0};
}

} // namespace arco
