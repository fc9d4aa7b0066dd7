#pragma once
// Levels as a DAW's meters read them, full scale = 1: RMS, sample peak, an inter-sample ("true")
// peak, and how long a ring-down takes to fall below a level.
//
// True peak: the signal is upsampled 4x by a Kaiser-windowed sinc (32 taps a phase, beta 8) and
// the largest |value| of the original and interpolated samples is taken, as ITU-R BS.1770's
// true-peak meter does; it reads within ~0.1 dB of the analogue peak for content below 0.45 fs.

#include <span>

namespace arco {

double rmsOf(std::span<const float> x);
double peakOf(std::span<const float> x);
double truePeakOf(std::span<const float> x);
// 20 log10(level); -inf for 0.
double decibels(double level);

// The time (s from the signal's start) after which |x| stays below `levelDb` dBFS, measured in
// 10 ms RMS blocks so a single zero crossing is not a decay; 0 when it always is below, and the
// signal's length when its last block is above.
double timeBelow(std::span<const float> x, double sampleRate, double levelDb);

} // namespace arco
