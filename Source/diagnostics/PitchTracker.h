#pragma once
// What a listener hears, frame by frame: the pitch and how periodic the sound is, by YIN
// (de Cheveigné & Kawahara, "YIN, a fundamental frequency estimator for speech and music", JASA
// 111(4), 2002). The tool the instrument's sound is judged with (tests, Tests/tools/listen.cpp);
// offline, it allocates.
//
// Per frame of W samples starting at n (W = windowSeconds x rate):
//   d(tau)   = sum_{j<W} (x[n+j] - x[n+j+tau])^2            the difference function
//   d'(tau)  = d(tau) tau / sum_{k=1..tau} d(k), d'(0) = 1  cumulative mean normalised (CMNDF)
//   tau*     the first tau in [rate/maxF0, rate/minF0] with d' < dipThreshold, moved down to its
//            local minimum; the global minimum of d' in that range when no dip is deep enough
//   period   tau* refined by a parabola through d at tau*-1, tau*, tau*+1 (the raw d, not d':
//            the normalisation's slope would bias the vertex)
//   aperiodicity  d'(tau*) at the parabola's vertex through d', clamped to [0, 1].
//
// Aperiodicity and noise: for a periodic signal s plus uncorrelated noise of power N,
// E d(T) = 2 W N while the mean of d over the lags is about 2 W (S + N), so d'(T) ~ N / (S + N):
// the aperiodicity is the noise's share of the power, and harmonics-to-noise ratio
// HNR = 10 log10((1 - a) / a). A frame is *periodic* when a < kPeriodicAperiodicity = 0.1, which
// is HNR > 9.5 dB: the noise at most a tenth of the power. A clean bowed note measures 0.001-0.02;
// a scratch, a raucous multiple-slip or a sub-harmonic tone measures 0.15-0.6; white noise ~1.
// Frames quieter than silenceRms are silent: f0 NaN, aperiodicity 1, not periodic.

#include <span>
#include <vector>

namespace arco {

inline constexpr double kPeriodicAperiodicity = 0.1;

struct PitchTrackSettings {
    double windowSeconds = 0.025;  // W: at least two periods of minF0
    double hopSeconds = 0.005;
    double minF0 = 150.0;          // Hz: a bent-down G3 and a sub-harmonic of the G string are still in range
    double maxF0 = 2200.0;         // Hz: E string's highest notes with a bend up
    double dipThreshold = 0.15;    // YIN's absolute threshold for the first dip
    double silenceRms = 1e-5;      // full scale = 1
};

struct PitchFrame {
    double time = 0.0;          // s, the centre of the frame's window
    double f0 = 0.0;            // Hz; NaN when silent
    double aperiodicity = 1.0;  // d' at the period, in [0, 1]
    double rms = 0.0;           // of the frame's window
    bool periodic() const { return aperiodicity < kPeriodicAperiodicity; }
};

// Frames every hop over the whole signal (frames whose window and lags would run past the end
// are left out). Throws std::invalid_argument naming the value for a non-positive rate, a window
// shorter than two periods of minF0, or minF0 >= maxF0.
std::vector<PitchFrame> trackPitch(std::span<const float> signal, double sampleRate, const PitchTrackSettings& settings = {});

// Harmonics-to-noise ratio (dB) of an aperiodicity, as above (capped at 60 dB).
double harmonicsToNoiseDb(double aperiodicity);

} // namespace arco
