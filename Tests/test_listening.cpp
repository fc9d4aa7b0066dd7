// The listener's measuring tools on signals whose answer is known: sines and band-limited
// sawtooths at known f0 (pitch to a fraction of a cent, periodic), white noise (aperiodic), a
// sawtooth with a known noise share, a note that glides into tune (settling time), levels.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "diagnostics/Levels.h"
#include "diagnostics/NoteListening.h"
#include "diagnostics/PitchTracker.h"

using namespace arco;

namespace {

constexpr double kRate = 48000.0;

// Band-limited sawtooth: harmonics up to 20 kHz with amplitude 1/k, f0 may follow a function of time.
template <typename F0>
std::vector<float> sawtooth(F0 f0, double seconds, double amplitude = 0.3)
{
    std::vector<float> x(static_cast<std::size_t>(seconds * kRate));
    double phase = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double f = f0(static_cast<double>(i) / kRate);
        double v = 0.0;
        for (int k = 1; k * f < 20000.0; ++k)
            v += std::sin(2.0 * std::numbers::pi * k * phase) / k;
        x[i] = static_cast<float>(amplitude * 2.0 / std::numbers::pi * v);
        phase += f / kRate;
        phase -= std::floor(phase);
    }
    return x;
}

std::vector<float> sine(double f, double seconds, double amplitude = 0.5)
{
    std::vector<float> x(static_cast<std::size_t>(seconds * kRate));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = static_cast<float>(amplitude * std::sin(2.0 * std::numbers::pi * f * i / kRate));
    return x;
}

std::vector<float> noise(double seconds, double rms, unsigned seed = 1)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, rms);
    std::vector<float> x(static_cast<std::size_t>(seconds * kRate));
    for (float& v : x)
        v = static_cast<float>(g(rng));
    return x;
}

NoteMeasure whole(const std::vector<float>& x, double target)
{
    const auto frames = trackPitch(x, kRate);
    NoteWindow w;
    w.steadyFrom = 0.0;
    w.steadyTo = static_cast<double>(x.size()) / kRate;
    w.targetHz = target;
    return measureNote(frames, w);
}

} // namespace

TEST_CASE("YIN finds the pitch of sines and sawtooths to a fraction of a cent", "[listening]")
{
    // Non-integer periods on purpose: 109.09, 245.06, 36.4 samples.
    for (double f : {196.0, 440.0, 659.255, 1318.51}) {
        CAPTURE(f);
        const NoteMeasure s = whole(sine(f, 0.5), f);
        CHECK(std::fabs(s.cents) < 0.5);
        CHECK(s.periodicShare == 1.0);
        const NoteMeasure saw = whole(sawtooth([f](double) { return f; }, 0.5), f);
        CHECK(std::fabs(saw.cents) < 0.5);
        CHECK(saw.spreadCents < 1.0);
        CHECK(saw.periodicShare == 1.0);
    }
    // 30 cents flat is read as 30 cents flat.
    const double flat = 440.0 * std::exp2(-30.0 / 1200.0);
    CHECK(whole(sawtooth([flat](double) { return flat; }, 0.5), 440.0).cents == Approx(-30.0).margin(0.5));
}

TEST_CASE("YIN reads white noise as aperiodic and silence as unvoiced", "[listening]")
{
    const auto frames = trackPitch(noise(0.5, 0.1), kRate);
    REQUIRE(frames.size() > 50);
    int periodic = 0;
    for (const PitchFrame& f : frames)
        periodic += f.periodic() ? 1 : 0;
    CHECK(periodic == 0);

    const std::vector<float> silence(24000, 0.0f);
    for (const PitchFrame& f : trackPitch(silence, kRate)) {
        CHECK(std::isnan(f.f0));
        CHECK_FALSE(f.periodic());
    }
}

TEST_CASE("The aperiodicity is the noise's share of the power", "[listening]")
{
    // A sawtooth of RMS ~0.3 * 0.577 / ... plus noise: measure the share, compare with d' ~ N / (S + N).
    auto saw = sawtooth([](double) { return 440.0; }, 0.5);
    double signalPower = 0.0;
    for (float v : saw)
        signalPower += static_cast<double>(v) * v;
    signalPower /= static_cast<double>(saw.size());
    for (double share : {0.02, 0.1, 0.3}) {
        CAPTURE(share);
        const double noisePower = signalPower * share / (1.0 - share);
        auto x = saw;
        const auto n = noise(0.5, std::sqrt(noisePower), 7);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += n[i];
        double sum = 0.0;
        const auto frames = trackPitch(x, kRate);
        for (const PitchFrame& f : frames)
            sum += f.aperiodicity;
        const double mean = sum / static_cast<double>(frames.size());
        CHECK(mean == Approx(share).epsilon(0.35));
    }
    CHECK(harmonicsToNoiseDb(0.1) == Approx(9.54).margin(0.01));
}

TEST_CASE("A tone that alternates between two periods is heard at their mean", "[listening]")
{
    // Period 110 and 111 samples in turn (the string's two locked periods at A4): the frames hear
    // 110.5 samples, 22.2 c below 440 Hz, not either period and not a jumble of both.
    std::vector<float> x;
    for (int cycle = 0; cycle < 240; ++cycle) {
        const int period = cycle % 2 ? 111 : 110;
        for (int i = 0; i < period; ++i)
            x.push_back(static_cast<float>(0.3 * (1.0 - 2.0 * i / period)));  // a naive sawtooth cycle
    }
    const NoteMeasure m = whole(x, 440.0);
    CHECK(m.cents == Approx(centsBetween(kRate / 110.5, 440.0)).margin(0.5));
    CHECK(m.spreadCents < 1.0);
}

TEST_CASE("Attack settling: the time from the onset until the note stays periodic and in tune", "[listening]")
{
    // 100 ms of noise, then a sawtooth that glides from 100 c flat to the target over 150 ms and stays.
    const double target = 440.0;
    auto glide = sawtooth(
        [target](double t) {
            const double c = t < 0.25 ? -100.0 * (1.0 - t / 0.25) : 0.0;
            return target * std::exp2(c / 1200.0);
        },
        1.0);
    const auto n = noise(0.1, 0.1, 3);
    for (std::size_t i = 0; i < n.size(); ++i)
        glide[i] = n[i];
    const auto frames = trackPitch(glide, kRate);
    NoteWindow w;
    w.onset = 0.0;
    w.steadyFrom = 0.5;
    w.steadyTo = 0.95;
    w.targetHz = target;
    const NoteMeasure m = measureNote(frames, w);
    // Within 15 c from t = 0.25 (1 - 15/100) = 0.2125 s; the 25 ms window centred there still
    // reads a little flatter, so allow a window's length.
    CHECK(m.settlingSeconds > 0.20);
    CHECK(m.settlingSeconds < 0.24);
    CHECK(std::fabs(m.cents) < 0.5);

    // A note that never settles (its last frame is noise) reports NaN.
    auto bad = sawtooth([](double) { return 440.0; }, 1.0);
    const auto tailNoise = noise(0.2, 0.2, 5);
    for (std::size_t i = 0; i < tailNoise.size(); ++i)
        bad[bad.size() - tailNoise.size() + i] = tailNoise[i];
    CHECK(std::isnan(measureNote(trackPitch(bad, kRate), w).settlingSeconds));
    CHECK_THROWS_AS(measureNote(frames, NoteWindow{0.0, 0.5, 0.5, 440.0, 15.0}), std::invalid_argument);
}

TEST_CASE("Levels: RMS, peak, the inter-sample peak, and the time a decay falls below a level", "[listening]")
{
    const auto s = sine(1000.0, 0.5, 0.5);
    CHECK(rmsOf(s) == Approx(0.5 / std::sqrt(2.0)).epsilon(1e-3));
    CHECK(peakOf(s) <= 0.5);
    // A sine at fs/4 sampled at +-45 degrees: every sample is 0.707 of the true peak.
    std::vector<float> quarter(4800);
    for (std::size_t i = 0; i < quarter.size(); ++i)
        quarter[i] = static_cast<float>(std::sin(2.0 * std::numbers::pi * (i / 4.0 + 0.125)));
    CHECK(peakOf(quarter) == Approx(std::sqrt(0.5)).epsilon(1e-3));
    CHECK(truePeakOf(quarter) == Approx(1.0).margin(0.015));  // 0.1 dB, BS.1770's tolerance is 0.3 dB
    CHECK(decibels(1.0) == 0.0);

    // A decay of 60 dB per second from 0 dBFS falls below -90 dBFS at 1.5 s.
    std::vector<float> decay(static_cast<std::size_t>(3.0 * kRate));
    for (std::size_t i = 0; i < decay.size(); ++i) {
        const double t = i / kRate;
        decay[i] = static_cast<float>(std::sqrt(2.0) * std::pow(10.0, -3.0 * t) * std::sin(2.0 * std::numbers::pi * 440.0 * t));
    }
    CHECK(timeBelow(decay, kRate, -90.0) == Approx(1.5).margin(0.015));
    CHECK(timeBelow(decay, kRate, 10.0) == 0.0);
}

TEST_CASE("The pitch tracker refuses settings it cannot honour", "[listening]")
{
    const auto s = sine(440.0, 0.1);
    PitchTrackSettings bad;
    bad.minF0 = 50.0;  // a 25 ms window holds 1.25 periods
    CHECK_THROWS_AS(trackPitch(s, kRate, bad), std::invalid_argument);
    CHECK_THROWS_AS(trackPitch(s, 0.0), std::invalid_argument);
}
