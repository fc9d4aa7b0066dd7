#pragma once
// Cepstral peak prominence, the paper's eq. (cpp): the height of the tallest peak of the real
// cepstrum in a quefrency band above the least-squares line fitted to the cepstrum over that band.
// One implementation serves the instrument's live meter (CppMeter) and offline reports
// (cepstralPeakProminence). docs/cepstral-peak-prominence.md gives the reasoning behind each
// choice below.
//
// Per frame of L samples (L = round(frameSeconds * fs)):
//   x[n] / max|x|        the frame scaled to a peak of 1, so the float FFT never underflows and
//                        the result does not depend on level
//   * Hann               w[n] = 0.5 - 0.5 cos(2 pi n / L), n = 0..L-1 (periodic form)
//   zero-padded to N     N = the smallest power of two >= L (4096 for 50 ms at 48 kHz)
//   X = FFT, N/2+1 bins  kissfft, float
//   S[k] = ln max(|X[k]|, floor max|X|), floor = magnitudeFloor (1e-5)
//                        natural log of the magnitude; the floor (-100 dB below the frame's
//                        largest bin) keeps empty bins from reaching -inf and dominating
//   C[n] = (1/N) sum_k S[k] e^{+2 pi i k n / N}
//                        the real cepstrum, 1/N normalised, so a log spectrum S[k] = a cos(2 pi k n0 / N)
//                        gives C[n0] = a/2
//   band                 n1 = ceil(minQuefrency fs) .. n2 = floor(maxQuefrency fs) samples
//   line                 least squares of C[n] on n (linear in quefrency) over n1..n2
//   CPP                  C[n*] - line(n*), n* = the argmax of C over n1..n2 (first one on ties)
// The unit is that of the natural-log magnitude (nepers); a 20/ln(10) factor would give dB.
// A silent frame (all zeros) has prominence 0; a frame holding a NaN or infinity gives NaN.
//
// Real time: the analyser and the meter allocate in their constructor / prepare() only.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace arco {

struct CppSettings {
    double frameSeconds = 0.05;    // the paper's 50 ms frames
    double hopSeconds = 0.01;      // at a 10 ms hop
    double minQuefrency = 0.8e-3;  // s, q1
    double maxQuefrency = 6e-3;    // s, q2
    // |X| is clamped to this fraction of the frame's largest bin (1e-5: -100 dB). The paper gives no
    // floor; the CPP of a clean simulated signal depends on it (docs/acoustics.md), so offline
    // reports can vary it. Below ~1e-7 the float FFT's rounding, not the signal, fills the gaps.
    double magnitudeFloor = 1e-5;
};

class CepstrumAnalyzer {
public:
    // Throws std::invalid_argument when the rate or settings cannot make a frame whose band fits
    // inside half the FFT (q2 fs < N/2) with at least three quefrency bins.
    explicit CepstrumAnalyzer(double sampleRate, const CppSettings& settings = {});
    ~CepstrumAnalyzer();
    CepstrumAnalyzer(CepstrumAnalyzer&&) noexcept;
    CepstrumAnalyzer& operator=(CepstrumAnalyzer&&) noexcept;

    int frameLength() const { return frameLength_; }
    int hopLength() const { return hopLength_; }
    int fftSize() const { return fftSize_; }
    double sampleRate() const { return sampleRate_; }
    int minQuefrencyBin() const { return firstBin_; }
    int maxQuefrencyBin() const { return lastBin_; }

    struct Result {
        double prominence = 0.0;  // C(q*) - line(q*), natural-log units
        double quefrency = 0.0;   // s, q* (a whole number of samples); 0 for a silent frame
    };

    // One frame of exactly frameLength() samples, oldest first. No allocation. Throws
    // std::invalid_argument for a wrong length (a programming error, never a signal property).
    Result analyse(std::span<const float> frame);
    Result analyse(std::span<const double> frame);
    // The frame as two pieces, `older` then `newer`, summing to frameLength(): what a ring buffer
    // holds, analysed without first copying it straight.
    Result analyse(std::span<const float> older, std::span<const float> newer);

    // The cepstrum of the last analysed frame, bins 0..N/2 (for plots and tests).
    std::span<const float> cepstrum() const;

private:
    template <class Sample>
    Result analyseWindowed(std::span<const Sample> older, std::span<const Sample> newer);
    Result prominenceOfSpectrum();

    struct Fft;
    double sampleRate_ = 0.0;
    int frameLength_ = 0, hopLength_ = 0, fftSize_ = 0, firstBin_ = 0, lastBin_ = 0;
    float powerFloor_ = 1e-10f;  // magnitudeFloor squared
    std::vector<float> window_, time_, cepstrum_;
    std::unique_ptr<Fft> fft_;
};

// The streaming meter: feed it every sample; every hop it analyses the newest full frame.
class CppMeter {
public:
    CppMeter();
    ~CppMeter();
    // Allocates. Any later prepare() starts over (as reset()).
    void prepare(double sampleRate, const CppSettings& settings = {});
    // No allocation. Runs one analysis per hop boundary crossed, so a call of n samples costs at
    // most n / hopLength + 1 analyses. Ignored before prepare().
    void push(const float* samples, int count);
    // CPP of the newest full frame; 0 until the first frame is full.
    double latest() const { return latest_.prominence; }
    double latestQuefrency() const { return latest_.quefrency; }
    // Frames analysed since prepare or reset.
    std::size_t frames() const { return frames_; }
    // Forgets the signal (the next value comes one whole frame later). No allocation.
    void reset();
    bool prepared() const { return analyzer_ != nullptr; }

private:
    std::unique_ptr<CepstrumAnalyzer> analyzer_;
    std::vector<float> ring_;
    std::size_t writeIndex_ = 0, filled_ = 0, sinceHop_ = 0, frames_ = 0;
    CepstrumAnalyzer::Result latest_;
};

struct CppSummary {
    double mean = 0.0;  // over frames; NaN when there is no whole frame
    double sd = 0.0;    // sample standard deviation (n - 1); 0 for one frame, NaN for none
    int frames = 0;
};

// Offline: frames start at 0, hop, 2 hop, ... while a whole frame fits. Allocates.
CppSummary cepstralPeakProminence(std::span<const double> signal, double sampleRate,
                                  const CppSettings& settings = {});

} // namespace arco
