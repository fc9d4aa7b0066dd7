#pragma once
// The violinist's ear and left hand: a continuous correction of a string's clock that makes the
// bowed note sound at its target pitch. docs/intonation.md explains why it is needed (the bowed
// limit cycle locks to a whole number of string samples, about 30 cents flat) and how it works.
//
// Pitch is the string's clock: every note runs the open string's scheme, and its rate, f_s(open)
// x pitch ratio, is brought to the host's by the resampler (instrument/StringVoice.h). The free
// string's period is P0 = f_s(open) / f0(open) string samples (109.09 on every string: the grid
// and Courant number are the same), so a note of target f sounds at f exactly when the string
// vibrates with period P0. Bowed, it vibrates with a period P of its own (110 or 111 samples, the
// limit cycle's lock), whatever the clock: the scheme, the bow's force and speed per sample do not
// depend on the pitch ratio. So the ear's measurement is made in string samples, and the hand's
// correction is a factor on the clock:
//
//   heard f = f_s(open) x ratio x scale / P,  scale = P / P0  =>  heard f = f0(open) x ratio = target
//
// Measuring in string samples is what keeps vibrato and bends untouched: they change the clock,
// never P, so the correction neither sees nor fights them.
//
// The ear. Every kHop string samples the last kWindow samples of the string's bridge force are
// compared with themselves one and two periods back: the YIN difference
// d(tau) = sum (x[n] - x[n - tau])^2 over lags within +-10 % of P0 (or +-4 samples of the last
// estimate once locked), the minimum refined by a parabola at the second multiple of the period
// (halving a V-shaped minimum's bias, see diagnostics/PitchTracker.cpp), and normalised by
// 2 W var(x) into an aperiodicity (the noise's share of the power). Only periodic windows
// (aperiodicity < kPeriodicAperiodicity) above a force floor update the estimate: a scratchy
// attack, a bow change's multiple slipping or silence leave the last estimate in place.
//
// The hand. log(P / P0) is smoothed by a one-pole of time constant kTimeConstantPeriods periods
// (18 ms at A4, 41 ms at G3, 12 ms at E5): long enough to average the slip-to-slip alternation of
// 110 and 111 samples into one steady pitch and to make every change a glide (no audible step),
// short enough to follow force, stroke and ring-down changes of the lock within a few tens of ms.
// As the bow lifts, the free string's period relaxes to P0 and the ear follows it, so the
// correction fades out at the pace the string itself does: no jump at note-off.
//
// The amount a in [0, 1] interpolates in log: scale = (P / P0)^a. a = 0 gives exactly 1.0, the
// raw physics, bit-identical to the uncorrected string.
//
// Real time: fixed-size storage, no allocation; push() is O(1) except every kHop samples, when
// measure() costs about 20 lags x kWindow multiply-adds.

#include <array>

namespace arco {

class Intonation {
public:
    static constexpr int kRingLength = 512;            // holds kWindow + 2 x the longest lag
    static constexpr int kHop = 64;                    // string samples between measurements
    static constexpr double kTimeConstantPeriods = 8.0;
    static constexpr double kPeriodicAperiodicity = 0.1;  // as diagnostics/PitchTracker.h: HNR > 9.5 dB
    // The bridge force against itself half a period back, as a share of its power, below which the
    // note is heard an octave up (octaveHeard). Measured: E5 heard +1200 c on the body's output
    // (YIN) left 0.17-0.31 of the string's force; two unequal slips heard at the note's pitch
    // 1.0-1.25; Helmholtz motion 1.4-1.6. The body, loudest over 2-3 kHz, hears the octave before
    // the string's own force repeats at half its period.
    static constexpr double kOctaveAperiodicity = 0.4;
    static constexpr double kSearchSpan = 0.1;         // lags within P0 (1 +- span) while unlocked
    static constexpr double kForceFloor = 1e-5;        // N RMS: below it, a string at rest or nearly

    // nominalPeriod: P0, the free string's period in string samples (> 8, < kRingLength / 5).
    // Throws std::invalid_argument otherwise.
    void prepare(double nominalPeriod);
    // Forgets the estimate: scale 1.
    void reset();

    // One string sample of the bridge force (N).
    void push(double bridgeForce)
    {
        // Twice, so that the newest kRingLength samples always lie in one contiguous run (below).
        ring_[static_cast<std::size_t>(write_)] = ring_[static_cast<std::size_t>(write_ + kRingLength)] = bridgeForce;
        write_ = (write_ + 1) & (kRingLength - 1);
        if (filled_ < kRingLength)
            ++filled_;
        if (++sinceMeasure_ >= kHop) {
            sinceMeasure_ = 0;
            measure();
        }
    }

    // The factor on the string's clock for an amount in [0, 1].
    double clockScale(double amount) const;
    // The smoothed period the string is heard at, in string samples (P0 before any measurement).
    double heardPeriod() const;
    // The last window's measured period and aperiodicity (for tests and meters).
    double lastPeriod() const { return lastPeriod_; }
    double lastAperiodicity() const { return lastAperiodicity_; }
    bool locked() const { return locked_; }
    // The last periodic window nearly repeated at half its period too: the string sounds an octave
    // above its note (two equal slips a period, a stable motion near the bridge at a light force).
    bool octaveHeard() const { return octaveHeard_; }
    // Whether to listen for it (two more lags a measurement); off, octaveHeard() stays false.
    void listenForOctave(bool listen)
    {
        listensForOctave_ = listen;
        octaveHeard_ = octaveHeard_ && listen;
    }

private:
    static constexpr int kMaxWindow = 256;
    void measure();
    // The newest sample; newest()[-back] is the one `back` samples older, for back < kRingLength.
    const double* newest() const { return ring_.data() + write_ - 1 + kRingLength; }
    double sample(int back) const { return newest()[-back]; }
    double difference(int lag) const;
    // difference(lag) for every lag in [from, to] (at most kMaxLags of them), into out: the same
    // sums in the same order, the window read once for all of them.
    void differences(int from, int to, double* out) const;
    static constexpr int kMaxLags = 32;

    std::array<double, 2 * kRingLength> ring_{};
    int write_ = 0, filled_ = 0, sinceMeasure_ = 0;
    double nominal_ = 109.0;
    int window_ = 218;
    double smoothing_ = 0.07;  // one-pole coefficient per measurement
    double logRatio_ = 0.0;    // smoothed log(P / P0)
    bool locked_ = false;
    bool octaveHeard_ = false;
    bool listensForOctave_ = true;
    double lastPeriod_ = 0.0, lastAperiodicity_ = 1.0;
    double mean_ = 0.0;
};

} // namespace arco
