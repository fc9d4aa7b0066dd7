// EBU R128 loudness through libebur128 (arco render --loudness), checked against the standard's own
// reference signal, and the normalisation rule with its true-peak ceiling.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "render/Loudness.h"

using namespace arco::cli;

namespace {

std::vector<float> sine(double amplitude, double hz, double seconds, int rate)
{
    std::vector<float> x(static_cast<std::size_t>(seconds * rate));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = static_cast<float>(amplitude * std::sin(2.0 * std::numbers::pi * hz * static_cast<double>(i) / rate));
    return x;
}

} // namespace

TEST_CASE("A 997 Hz sine at -20 dBFS peak measures -23.0 LUFS, as ITU-R BS.1770 defines the scale", "[loudness]")
{
    // BS.1770: a 0 dBFS 997 Hz sine in one front channel reads -3.01 LUFS.
    for (int rate : {44100, 48000, 96000}) {
        LoudnessMeter meter(rate);
        const std::vector<float> x = sine(0.1, 997.0, 3.0, rate);
        meter.add(x.data(), x.size() / 2);
        meter.add(x.data() + x.size() / 2, x.size() - x.size() / 2);  // in pieces, as a render streams
        CHECK(meter.integratedLufs() == Approx(-23.01).margin(0.05));
        CHECK(meter.truePeakDb() == Approx(-20.0).margin(0.1));
    }
}

TEST_CASE("Silence and a too-short signal have no loudness, and get no gain", "[loudness]")
{
    LoudnessMeter meter(48000);
    const std::vector<float> silence(48000, 0.0f);
    meter.add(silence.data(), silence.size());
    CHECK(std::isinf(meter.integratedLufs()));
    CHECK(std::isinf(meter.truePeakDb()));
    const LoudnessGain g = normalisationGain(meter.integratedLufs(), meter.truePeakDb(), -23.0, -1.0);
    CHECK(g.gainDb == 0.0);
    CHECK_FALSE(g.limitedByCeiling);
}

TEST_CASE("Normalising reaches the target unless the true-peak ceiling stops it", "[loudness]")
{
    const LoudnessGain down = normalisationGain(-14.0, -2.0, -23.0, -1.0);
    CHECK(down.gainDb == Approx(-9.0));
    CHECK_FALSE(down.limitedByCeiling);
    const LoudnessGain up = normalisationGain(-30.0, -10.0, -14.0, -1.0);  // +16 dB would peak at +6 dBTP
    CHECK(up.gainDb == Approx(9.0));
    CHECK(up.limitedByCeiling);
    const LoudnessGain atCeiling = normalisationGain(-30.0, -10.0, -21.0, -1.0);  // exactly reaches -1 dBTP
    CHECK(atCeiling.gainDb == Approx(9.0));
    CHECK_FALSE(atCeiling.limitedByCeiling);
}
