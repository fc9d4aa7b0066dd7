#include "diagnostics/AcousticFrames.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "diagnostics/Harmonicity.h"

namespace arco {

AcousticSummary summariseFrames(std::span<const AcousticFrame> frames)
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    AcousticSummary s;
    s.frames = static_cast<int>(frames.size());
    if (frames.empty()) {
        s.cppMean = s.cppSd = s.harmonicity = nan;
        return s;
    }
    double sum = 0.0, harmonic = 0.0;
    int defined = 0;
    for (const AcousticFrame& f : frames) {
        sum += f.cpp;
        if (std::isfinite(f.harmonicity)) {
            harmonic += f.harmonicity;
            ++defined;
        }
    }
    s.cppMean = sum / s.frames;
    double squares = 0.0;
    for (const AcousticFrame& f : frames)
        squares += (f.cpp - s.cppMean) * (f.cpp - s.cppMean);
    s.cppSd = s.frames > 1 ? std::sqrt(squares / (s.frames - 1)) : 0.0;
    s.harmonicity = defined > 0 ? harmonic / defined : nan;
    return s;
}

namespace {

void keepImages(std::span<const double> signal, double sampleRate, const FrameImages& images, AcousticAnalysis& out)
{
    CepstrumAnalyzer cepstra(sampleRate, images.settings);
    HarmonicityAnalyzer spectra(sampleRate, images.settings);
    const std::size_t frame = static_cast<std::size_t>(cepstra.frameLength());
    const std::size_t hop = static_cast<std::size_t>(cepstra.hopLength());
    out.binHertz = spectra.binHertz();
    const std::size_t bins =
        images.maxFrequency > 0.0
            ? std::min(spectra.powerSpectrum().size(), static_cast<std::size_t>(images.maxFrequency / out.binHertz) + 1)
            : 0;
    const std::size_t quefrencies =
        images.maxQuefrency > 0.0
            ? std::min(cepstra.cepstrum().size(), static_cast<std::size_t>(images.maxQuefrency * sampleRate) + 1)
            : 0;
    for (std::size_t start = 0; start + frame <= signal.size(); start += hop) {
        const std::span<const double> x = signal.subspan(start, frame);
        const CepstrumAnalyzer::Result r = cepstra.analyse(x);
        spectra.analyse(x, r.quefrency);
        out.imageTimes.push_back((static_cast<double>(start) + 0.5 * static_cast<double>(frame)) / sampleRate);
        std::vector<float> power(bins), cepstrum(quefrencies);
        for (std::size_t k = 0; k < bins; ++k)
            power[k] = static_cast<float>(std::log(std::max(spectra.powerSpectrum()[k], 1e-30)));
        std::copy_n(cepstra.cepstrum().begin(), quefrencies, cepstrum.begin());
        out.logPower.push_back(std::move(power));
        out.cepstrum.push_back(std::move(cepstrum));
    }
}

} // namespace

AcousticAnalysis analyseAcoustics(std::span<const double> signal, double sampleRate, const CppSettings& settings,
                                  const FrameImages& images)
{
    AcousticAnalysis out;
    out.sampleRate = sampleRate;
    CepstrumAnalyzer cepstrum(sampleRate, settings);
    HarmonicityAnalyzer harmonicity(sampleRate, settings);
    const std::size_t frame = static_cast<std::size_t>(cepstrum.frameLength());
    const std::size_t hop = static_cast<std::size_t>(cepstrum.hopLength());
    for (std::size_t start = 0; start + frame <= signal.size(); start += hop) {
        const std::span<const double> x = signal.subspan(start, frame);
        const CepstrumAnalyzer::Result c = cepstrum.analyse(x);
        const HarmonicityAnalyzer::Result h = harmonicity.analyse(x, c.quefrency);
        out.frames.push_back({(static_cast<double>(start) + 0.5 * static_cast<double>(frame)) / sampleRate, c.prominence,
                              c.quefrency, h.harmonicity, h.f0});
    }
    out.summary = summariseFrames(out.frames);
    if (images.maxFrequency > 0.0 || images.maxQuefrency > 0.0)
        keepImages(signal, sampleRate, images, out);
    return out;
}

} // namespace arco
