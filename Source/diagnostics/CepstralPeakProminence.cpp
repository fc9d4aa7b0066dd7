#include "diagnostics/CepstralPeakProminence.h"

#include <kiss_fftr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arco {

namespace {

// A band edge computed as q * fs lands on a whole sample for the usual rates (6 ms at 48 kHz is
// sample 288); floating-point error must not move it to the neighbour.
constexpr double kEdgeSlack = 1e-9;

void require(bool ok, const std::string& message)
{
    if (!ok)
        throw std::invalid_argument("CepstrumAnalyzer: " + message);
}

int nextPowerOfTwo(int n)
{
    int p = 2;
    while (p < n)
        p *= 2;
    return p;
}

struct KissDeleter {
    void operator()(kiss_fftr_state* cfg) const { kiss_fftr_free(cfg); }
};
using KissConfig = std::unique_ptr<kiss_fftr_state, KissDeleter>;

} // namespace

struct CepstrumAnalyzer::Fft {
    KissConfig forward, inverse;
    std::vector<kiss_fft_cpx> spectrum;
};

CepstrumAnalyzer::CepstrumAnalyzer(double sampleRate, const CppSettings& s)
    : sampleRate_(sampleRate)
{
    require(sampleRate > 0.0 && std::isfinite(sampleRate), "sample rate must be positive and finite");
    require(s.frameSeconds > 0.0 && s.hopSeconds > 0.0 && std::isfinite(s.frameSeconds) && std::isfinite(s.hopSeconds),
            "frame and hop must be positive");
    require(s.minQuefrency > 0.0 && s.maxQuefrency > s.minQuefrency && std::isfinite(s.maxQuefrency),
            "the quefrency band must satisfy 0 < min < max");
    const double frame = std::round(s.frameSeconds * sampleRate);
    const double hop = std::round(s.hopSeconds * sampleRate);
    require(frame >= 2.0 && frame <= (1 << 24) && hop >= 1.0 && hop <= (1 << 24),
            "frame and hop must be between 2 (1) and 2^24 samples at this rate");
    frameLength_ = static_cast<int>(frame);
    hopLength_ = static_cast<int>(hop);
    fftSize_ = nextPowerOfTwo(frameLength_);
    firstBin_ = static_cast<int>(std::ceil(s.minQuefrency * sampleRate - kEdgeSlack));
    lastBin_ = static_cast<int>(std::floor(s.maxQuefrency * sampleRate + kEdgeSlack));
    require(lastBin_ - firstBin_ >= 2, "the quefrency band holds fewer than three samples at this rate");
    require(lastBin_ < fftSize_ / 2, "the quefrency band reaches past half the FFT: lengthen the frame");
    // The default, -100 dB below the frame's largest bin, is below anything a 24-bit render carries
    // that matters and well above float FFT rounding (~-140 dB re the peak), so the floor is what the
    // clamped bins hold, not noise from the arithmetic.
    require(s.magnitudeFloor > 0.0 && s.magnitudeFloor < 1.0, "the magnitude floor must be in (0, 1)");
    powerFloor_ = static_cast<float>(s.magnitudeFloor * s.magnitudeFloor);

    window_.resize(static_cast<std::size_t>(frameLength_));
    for (int n = 0; n < frameLength_; ++n)
        window_[static_cast<std::size_t>(n)] =
            static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / frameLength_));
    time_.assign(static_cast<std::size_t>(fftSize_), 0.0f);
    cepstrum_.assign(static_cast<std::size_t>(fftSize_), 0.0f);
    fft_ = std::make_unique<Fft>();
    fft_->forward.reset(kiss_fftr_alloc(fftSize_, 0, nullptr, nullptr));
    fft_->inverse.reset(kiss_fftr_alloc(fftSize_, 1, nullptr, nullptr));
    if (!fft_->forward || !fft_->inverse)
        throw std::bad_alloc();
    fft_->spectrum.assign(static_cast<std::size_t>(fftSize_ / 2 + 1), kiss_fft_cpx{0.0f, 0.0f});
}

CepstrumAnalyzer::~CepstrumAnalyzer() = default;
CepstrumAnalyzer::CepstrumAnalyzer(CepstrumAnalyzer&&) noexcept = default;
CepstrumAnalyzer& CepstrumAnalyzer::operator=(CepstrumAnalyzer&&) noexcept = default;

std::span<const float> CepstrumAnalyzer::cepstrum() const
{
    return {cepstrum_.data(), static_cast<std::size_t>(fftSize_ / 2 + 1)};
}

CepstrumAnalyzer::Result CepstrumAnalyzer::analyse(std::span<const float> frame)
{
    return analyseWindowed<float>(frame, {});
}

CepstrumAnalyzer::Result CepstrumAnalyzer::analyse(std::span<const double> frame)
{
    return analyseWindowed<double>(frame, {});
}

CepstrumAnalyzer::Result CepstrumAnalyzer::analyse(std::span<const float> older, std::span<const float> newer)
{
    return analyseWindowed<float>(older, newer);
}

template <class Sample>
CepstrumAnalyzer::Result CepstrumAnalyzer::analyseWindowed(std::span<const Sample> older, std::span<const Sample> newer)
{
    if (older.size() + newer.size() != static_cast<std::size_t>(frameLength_))
        throw std::invalid_argument("CepstrumAnalyzer::analyse: the frame must hold frameLength() samples");

    double peak = 0.0;
    bool finite = true;
    for (std::span<const Sample> part : {older, newer})
        for (Sample v : part) {
            finite = finite && std::isfinite(v);
            peak = std::max(peak, static_cast<double>(std::fabs(v)));
        }
    if (!finite)
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (peak == 0.0) {
        std::fill(cepstrum_.begin(), cepstrum_.end(), 0.0f);
        return {};
    }

    const double scale = 1.0 / peak;
    std::size_t n = 0;
    for (std::span<const Sample> part : {older, newer})
        for (Sample v : part) {
            time_[n] = static_cast<float>(static_cast<double>(v) * scale) * window_[n];
            ++n;
        }
    return prominenceOfSpectrum();
}

CepstrumAnalyzer::Result CepstrumAnalyzer::prominenceOfSpectrum()
{
    std::vector<kiss_fft_cpx>& spectrum = fft_->spectrum;
    kiss_fftr(fft_->forward.get(), time_.data(), spectrum.data());

    // Float is enough here: the frame's peak is 1, so the power is at most frameLength^2, and the
    // floor keeps the smallest far above float's range. The logs are most of the analysis's cost.
    float largestPower = 0.0f;
    for (kiss_fft_cpx& bin : spectrum) {
        const float power = bin.r * bin.r + bin.i * bin.i;
        bin.r = power;
        largestPower = std::max(largestPower, power);
    }
    if (largestPower == 0.0f) {  // every nonzero sample fell on the window's zero
        std::fill(cepstrum_.begin(), cepstrum_.end(), 0.0f);
        return {};
    }
    const float floorPower = powerFloor_ * largestPower;
    for (kiss_fft_cpx& bin : spectrum) {
        // ln|X| = ln(|X|^2) / 2, from the power kept in .r above.
        bin.r = 0.5f * std::log(std::max(bin.r, floorPower));
        bin.i = 0.0f;
    }
    kiss_fftri(fft_->inverse.get(), spectrum.data(), cepstrum_.data());
    const float inverseN = 1.0f / static_cast<float>(fftSize_);
    for (float& c : cepstrum_)
        c *= inverseN;

    // Least squares on the bin index, centred so the sums do not cancel.
    const int count = lastBin_ - firstBin_ + 1;
    const double centre = 0.5 * (firstBin_ + lastBin_);
    double meanC = 0.0;
    for (int q = firstBin_; q <= lastBin_; ++q)
        meanC += cepstrum_[static_cast<std::size_t>(q)];
    meanC /= count;
    double sxy = 0.0, sxx = 0.0;
    int best = firstBin_;
    for (int q = firstBin_; q <= lastBin_; ++q) {
        const double dx = q - centre;
        const float c = cepstrum_[static_cast<std::size_t>(q)];
        sxy += dx * (c - meanC);
        sxx += dx * dx;
        if (c > cepstrum_[static_cast<std::size_t>(best)])
            best = q;
    }
    const double slope = sxy / sxx;
    const double line = meanC + slope * (best - centre);
    return {cepstrum_[static_cast<std::size_t>(best)] - line, best / sampleRate_};
}

template CepstrumAnalyzer::Result CepstrumAnalyzer::analyseWindowed<float>(std::span<const float>, std::span<const float>);
template CepstrumAnalyzer::Result CepstrumAnalyzer::analyseWindowed<double>(std::span<const double>, std::span<const double>);

CppMeter::CppMeter() = default;
CppMeter::~CppMeter() = default;

void CppMeter::prepare(double sampleRate, const CppSettings& settings)
{
    analyzer_ = std::make_unique<CepstrumAnalyzer>(sampleRate, settings);
    ring_.assign(static_cast<std::size_t>(analyzer_->frameLength()), 0.0f);
    reset();
}

void CppMeter::reset()
{
    std::fill(ring_.begin(), ring_.end(), 0.0f);
    writeIndex_ = filled_ = sinceHop_ = frames_ = 0;
    latest_ = {};
}

void CppMeter::push(const float* samples, int count)
{
    if (!analyzer_ || count <= 0)
        return;
    const std::size_t frame = ring_.size();
    const std::size_t hop = static_cast<std::size_t>(analyzer_->hopLength());
    std::size_t remaining = static_cast<std::size_t>(count);
    // Frames end at frame, frame + hop, frame + 2 hop, ... samples: the offline frames exactly.
    while (remaining > 0) {
        const std::size_t due = filled_ < frame ? frame - filled_ : hop - sinceHop_;
        const std::size_t take = std::min(remaining, due);
        for (std::size_t i = 0; i < take; ++i) {
            ring_[writeIndex_] = samples[i];
            writeIndex_ = writeIndex_ + 1 == frame ? 0 : writeIndex_ + 1;
        }
        samples += take;
        remaining -= take;
        bool analyse = false;
        if (filled_ < frame) {
            filled_ += take;
            analyse = filled_ == frame;
        } else {
            sinceHop_ += take;
            analyse = sinceHop_ == hop;
            if (analyse)
                sinceHop_ = 0;
        }
        if (analyse) {
            // Oldest sample first: it sits where the next one will be written.
            const std::span<const float> ring(ring_);
            latest_ = analyzer_->analyse(ring.subspan(writeIndex_), ring.first(writeIndex_));
            ++frames_;
        }
    }
}

CppSummary cepstralPeakProminence(std::span<const double> signal, double sampleRate, const CppSettings& settings)
{
    CepstrumAnalyzer analyzer(sampleRate, settings);
    const std::size_t frame = static_cast<std::size_t>(analyzer.frameLength());
    const std::size_t hop = static_cast<std::size_t>(analyzer.hopLength());
    CppSummary summary;
    if (signal.size() < frame) {
        summary.mean = summary.sd = std::numeric_limits<double>::quiet_NaN();
        return summary;
    }
    // Welford: one pass, no per-frame storage.
    double mean = 0.0, squares = 0.0;
    for (std::size_t start = 0; start + frame <= signal.size(); start += hop) {
        const double x = analyzer.analyse(signal.subspan(start, frame)).prominence;
        ++summary.frames;
        const double before = x - mean;
        mean += before / summary.frames;
        squares += before * (x - mean);
    }
    summary.mean = mean;
    summary.sd = summary.frames > 1 ? std::sqrt(squares / (summary.frames - 1)) : 0.0;
    return summary;
}

} // namespace arco
