#pragma once
// Harmonicity, the paper's "simpler harmonicity measure" (section "Acoustic Assessment"): the
// fraction of a frame's spectral energy that falls on harmonics of the detected fundamental. The
// paper gives only that sentence; docs/acoustics.md gives the reasoning behind each choice below.
//
// Per frame of L samples, the frames of the cepstral peak prominence (CppSettings):
//   x[n] * Hann          the same periodic Hann window as the CPP, zero-padded to the same N
//   P[k] = |X[k]|^2      power spectrum, bins 0..N/2
//   detected f0          from the cepstral peak quefrency q* of the same frame (CepstrumAnalyzer):
//                        the largest P[k] within +-5 % of 1/q*, refined by a parabola through the
//                        log power of that bin and its neighbours
//   harmonic bins        |f_k - h f0| <= 2/T for some h >= 1, T = L / fs the frame length: the
//                        half-width of the Hann window's main lobe, so a steady partial at h f0
//                        puts all but its side lobes (< 0.1 % of its energy) inside
//   total                every bin at f >= 2/T: the static part of the bridge force (its DC main
//                        lobe) is a load on the bridge, not sound, and is left out of both sums
//   harmonicity          sum of P over harmonic bins / total, in [0, 1]
// A frame without energy above 2/T, or whose cepstral peak is 0 (silence), has harmonicity NaN.

#include <memory>
#include <span>
#include <vector>

#include "diagnostics/CepstralPeakProminence.h"

namespace arco {

class HarmonicityAnalyzer {
public:
    // Frame, hop and FFT size as CepstrumAnalyzer(sampleRate, settings). Throws as it does.
    explicit HarmonicityAnalyzer(double sampleRate, const CppSettings& settings = {});
    ~HarmonicityAnalyzer();
    HarmonicityAnalyzer(HarmonicityAnalyzer&&) noexcept;
    HarmonicityAnalyzer& operator=(HarmonicityAnalyzer&&) noexcept;

    int frameLength() const { return frameLength_; }
    int fftSize() const { return fftSize_; }
    double binHertz() const { return sampleRate_ / fftSize_; }

    struct Result {
        double harmonicity = 0.0;  // in [0, 1]; NaN for a frame with nothing to measure
        double f0 = 0.0;           // Hz, the detected fundamental; NaN with it
    };

    // One frame of frameLength() samples and the quefrency (s) of its cepstral peak. Allocates
    // nothing. Throws std::invalid_argument for a wrong length.
    Result analyse(std::span<const double> frame, double peakQuefrency);

    // The power spectrum of the last analysed frame, bins 0..N/2, normalised to the frame's
    // largest |x| (for spectrograms).
    std::span<const double> powerSpectrum() const { return power_; }

private:
    struct Fft;
    double sampleRate_ = 0.0;
    int frameLength_ = 0, fftSize_ = 0;
    std::vector<float> window_, time_;
    std::vector<double> power_;
    std::unique_ptr<Fft> fft_;
};

} // namespace arco
