#pragma once
// A note's level follows the bow, not which body mode it lands on. The violin body (ViolinBody.h)
// is a bank of resonances: a note whose harmonics fall on A0 (275 Hz), B1- (470 Hz) or B1+
// (540 Hz) comes out up to ~6 dB louder than its neighbours, and the open G (below A0) and the
// highest notes come out quieter. NoteLevel measures that from the body itself, once in prepare():
// the body's RMS gain for a Helmholtz-like bridge force (a 1/k sawtooth) at each frequency,
// averaged over +-50 cents (so vibrato and bends still shimmer through the modes, as on a real
// violin, and a note is judged by its neighbourhood, not by one sharp peak), in dB against the
// mean over the violin's range G3-E6. The gain it gives a string's signal into the body removes
// kStrength of that deviation: the hot notes are bounded and the cold ones lifted, and the
// body's colour of each note (its spectrum) is untouched, only its level moves.
//
// Real time: prepare() fills a fixed table (no allocation, ~30 k body responses); gain()
// interpolates it.

#include <array>

namespace arco {

class ViolinBody;

class NoteLevel {
public:
    static constexpr double kStrength = 0.75;        // share of the body's level deviation removed
    static constexpr double kLowestHz = 150.0;
    static constexpr int kStepsPerOctave = 96;       // 12.5 cents
    static constexpr int kSteps = 416;               // 150 Hz to 3 kHz: E6 bent up an octave
    static constexpr int kSmoothingSteps = 4;        // +-50 cents around each frequency

    // Measures the prepared body.
    void prepare(const ViolinBody& body);
    // Linear gain for a string sounding at `hz` (1 where the body is at its mean).
    double gain(double hz) const;
    // The body's smoothed level at `hz` against its mean over G3-E6, dB (for tests and docs).
    double bodyLevelDb(double hz) const;

private:
    double interpolate(double hz) const;
    std::array<double, kSteps> levelDb_{};
};

} // namespace arco
