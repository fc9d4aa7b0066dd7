// The acoustic descriptors of "arco reproduce acoustics": cepstral peak prominence and harmonicity
// on signals whose answer is known, the paper's counterexample (a string the bow never grips is
// perfectly harmonic), the contact disturbance, and Spearman's rank correlation on small examples
// computed by hand.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "control/ControlLoop.h"
#include "diagnostics/AcousticFrames.h"
#include "diagnostics/Harmonicity.h"
#include "experiments/AcousticExperiment.h"
#include "experiments/AcousticRenderings.h"
#include "experiments/RankCorrelation.h"
#include "control/MapFile.h"
#include "simulation/Render.h"
#include "util/ResourceLocator.h"
#include "util/SplitMix64.h"

using namespace arco;

namespace {

// A pure pulse train: one unit sample every `period` samples.
std::vector<double> impulses(int period, std::size_t samples)
{
    std::vector<double> x(samples, 0.0);
    for (std::size_t n = 0; n < samples; n += static_cast<std::size_t>(period))
        x[n] = 1.0;
    return x;
}

std::vector<double> noise(std::uint64_t seed, std::size_t samples)
{
    SplitMix64 random(seed);
    std::vector<double> x;
    x.reserve(samples);
    while (x.size() < samples)
        x.push_back(random.uniform(-1.0, 1.0));
    return x;
}

Trace heldNote(double force, double speed, double seconds)
{
    BowedStringSetup setup;  // A, beta 0.1, 48 kHz
    BowedString string(setup);
    HeldBowing bowing;
    bowing.force = force;
    bowing.speed = speed;
    return renderHeld(string, bowing, static_cast<std::size_t>(seconds * string.sampleRate()));
}

} // namespace

TEST_CASE("a pulse train is prominent and harmonic, white noise is neither", "[acoustics]")
{
    const double fs = 48000.0;
    const AcousticAnalysis pulses = analyseAcoustics(impulses(100, 24000), fs);  // 480 Hz
    const AcousticAnalysis white = analyseAcoustics(noise(7, 24000), fs);
    INFO("pulse train: CPP " << pulses.summary.cppMean << ", harmonicity " << pulses.summary.harmonicity
                             << "; noise: CPP " << white.summary.cppMean << ", harmonicity " << white.summary.harmonicity);
    CHECK(pulses.summary.frames == 46);  // (24000 - 2400) / 480 + 1
    CHECK(pulses.summary.cppMean > 1.0);
    CHECK(white.summary.cppMean < 0.1);
    CHECK(pulses.summary.cppMean > 10.0 * white.summary.cppMean);
    CHECK(pulses.summary.harmonicity > 0.99);
    // Noise puts on the harmonic bands about their share of the spectrum, 2 x 2/T per f0.
    CHECK(white.summary.harmonicity < 0.35);
    for (const AcousticFrame& f : pulses.frames)
        CHECK(f.f0 == Approx(480.0).epsilon(0.002));
}

TEST_CASE("the CPP of the acoustic frames is the meter's own analysis", "[acoustics]")
{
    const double fs = 48000.0;
    std::vector<double> x = impulses(160, 14400);  // 300 Hz fading into noise
    const std::vector<double> hiss = noise(3, x.size());
    for (std::size_t n = 0; n < x.size(); ++n)
        x[n] += 0.3 * hiss[n] * static_cast<double>(n) / static_cast<double>(x.size());
    const AcousticAnalysis a = analyseAcoustics(x, fs);
    const CppSummary reference = cepstralPeakProminence(x, fs);
    CHECK(a.summary.frames == reference.frames);
    CHECK(a.summary.cppMean == Approx(reference.mean).epsilon(1e-12));
    CHECK(a.summary.cppSd == Approx(reference.sd).epsilon(1e-12));
}

TEST_CASE("harmonicity rates a sinusoid 1 and a sinusoid at a non-harmonic pair low", "[acoustics]")
{
    const double fs = 48000.0;
    HarmonicityAnalyzer h(fs);
    std::vector<double> x(static_cast<std::size_t>(h.frameLength()));
    for (std::size_t n = 0; n < x.size(); ++n)
        x[n] = std::sin(2.0 * std::numbers::pi * 432.4 * static_cast<double>(n) / fs);
    const auto pure = h.analyse(x, 1.0 / 432.0);
    CHECK(pure.harmonicity > 0.999);
    CHECK(pure.f0 == Approx(432.4).epsilon(0.002));
    // Half the energy at 1.5 f0, between the first two harmonics.
    for (std::size_t n = 0; n < x.size(); ++n)
        x[n] += std::sin(2.0 * std::numbers::pi * 648.6 * static_cast<double>(n) / fs);
    CHECK(h.analyse(x, 1.0 / 432.0).harmonicity == Approx(0.5).margin(0.01));
    const std::vector<double> silence(x.size(), 0.0);
    CHECK(std::isnan(h.analyse(silence, 0.0).harmonicity));
}

TEST_CASE("a string the bow never grips is harmonic but not prominent (the paper's counterexample)", "[acoustics]")
{
    const Trace nogrip = heldNote(0.01, 0.30, 1.0);
    const Trace helmholtz = heldNote(0.91, 0.2575, 1.0);
    const StickSlipMetrics m = analyseTrace(nogrip, 440.0, 1e-3);
    const AcousticAnalysis free = analyseAcoustics(nogrip.bridgeForce, nogrip.sampleRate);
    const AcousticAnalysis bowed = analyseAcoustics(helmholtz.bridgeForce, helmholtz.sampleRate);
    INFO("never grips: eta " << m.stickFraction << ", CPP " << free.summary.cppMean << ", harmonicity "
                             << free.summary.harmonicity << "; Helmholtz: CPP " << bowed.summary.cppMean
                             << ", harmonicity " << bowed.summary.harmonicity);
    CHECK(m.stickFraction < 0.05);
    CHECK(free.summary.harmonicity > 0.98);
    CHECK(free.summary.harmonicity >= bowed.summary.harmonicity - 0.01);
    CHECK(bowed.summary.cppMean > 4.0 * free.summary.cppMean);
}

TEST_CASE("a plucked string ringing freely is harmonic", "[acoustics]")
{
    BowedStringSetup setup;
    BowedString string(setup);
    const StringScheme& s = string.scheme();
    std::vector<double> pluck(static_cast<std::size_t>(s.intervals + 1), 0.0);
    for (int l = 1; l < s.intervals; ++l)
        pluck[static_cast<std::size_t>(l)] =
            l <= s.bowNode ? 1e-3 * l / s.bowNode : 1e-3 * (s.intervals - l) / static_cast<double>(s.intervals - s.bowNode);
    string.setDisplacement(pluck);
    std::vector<double> bridge(static_cast<std::size_t>(0.3 * s.sampleRate));
    for (double& b : bridge)
        b = string.step(0.0, 0.0).bridgeForce;
    const AcousticAnalysis a = analyseAcoustics(bridge, s.sampleRate);
    INFO("plucked: CPP " << a.summary.cppMean << ", harmonicity " << a.summary.harmonicity);
    CHECK(a.summary.harmonicity > 0.98);
}

TEST_CASE("the contact disturbance lowers the friction at mid-stroke and only then", "[acoustics]")
{
    BowedStringSetup setup;
    HoldController hold;
    const ContactDisturbance disturbance = kAcousticContactDisturbance;
    const RenderedStroke plain = renderBandStroke(setup, hold, nullptr);
    const RenderedStroke disturbed = renderBandStroke(setup, hold, &disturbance);
    REQUIRE(disturbed.disturbanceSeconds > 0.0);
    CHECK(plain.disturbanceSeconds < 0.0);
    const auto onset = static_cast<std::size_t>(std::lround(disturbed.disturbanceSeconds * disturbed.sampleRate));
    REQUIRE(onset < plain.bridgeForce.size());
    for (std::size_t n = 0; n < onset; ++n)
        REQUIRE(plain.bridgeForce[n] == disturbed.bridgeForce[n]);
    CHECK(plain.bridgeForce[onset + 500] != disturbed.bridgeForce[onset + 500]);
    // The onset is the first step beginning at s >= 0.5.
    for (const ControlStepRecord& r : disturbed.episode.steps)
        if (r.strokePosition >= 0.5) {
            CHECK(r.step * 0.035 == Approx(disturbed.disturbanceSeconds).margin(1e-9));
            break;
        }
}

TEST_CASE("the regime strokes come from inside their regions of the A map", "[acoustics]")
{
    const PlayabilityMap map = loadMap(shippedMapPath('A', "seconds"));
    const std::vector<RegimeStroke> strokes = chooseRegimeStrokes(map);
    REQUIRE(strokes.size() == 6);
    CHECK(strokes[0].id == "helmholtz");
    for (std::size_t i = 0; i + 1 < strokes.size(); ++i) {
        const RegimeStroke& s = strokes[i];
        CHECK(map.at(s.forceIndex, s.speedIndex).regime == s.mapRegime);
        CHECK(s.interior >= 1);
    }
    CHECK(strokes[0].contactForce == Approx(0.914).margin(0.01));  // the paper's column, 0.91 N
    CHECK(strokes[5].id == "nogrip");
    CHECK(strokes[5].contactForce == 0.01);
    CHECK(strokes[5].bowSpeed == 0.30);
}

TEST_CASE("Spearman's rho and its p value on examples worked by hand", "[acoustics]")
{
    // Ranks of y with a tie: 1, 2, 3.5, 5, 3.5; rho = 8 / sqrt(10 x 9.5).
    const std::vector<double> x{1, 2, 3, 4, 5}, y{5, 6, 7, 8, 7};
    const std::vector<double> ranks = fractionalRanks(y);
    CHECK(ranks == std::vector<double>{1, 2, 3.5, 5, 3.5});
    const RankCorrelation r = spearman(x, y);
    CHECK(r.n == 5);
    CHECK(r.rho == Approx(8.0 / std::sqrt(95.0)).epsilon(1e-12));
    // Student's t with 3 degrees of freedom has a closed form: p = 1 - (2/pi)(atan u + u / (1 + u^2)), u = t / sqrt 3.
    CHECK(r.p == Approx(0.0885870053135438).epsilon(1e-9));
    CHECK(studentTwoSidedP(1.0, 1.0) == Approx(0.5).epsilon(1e-12));  // Cauchy
    // Any monotone map is a perfect rank correlation; reversed, perfectly negative.
    const std::vector<double> cubed{1, 8, 27, 64, 125}, reversed{9, 7, 5, 3, 1};
    CHECK(spearman(x, cubed).rho == Approx(1.0));
    CHECK(spearman(x, reversed).rho == Approx(-1.0));
    // NaN pairs are left out; a constant sample has no correlation.
    const std::vector<double> withNan{1, 8, std::nan(""), 64, 125};
    CHECK(spearman(x, withNan).n == 4);
    CHECK(std::isnan(spearman(x, std::vector<double>(5, 2.0)).rho));
    CHECK_THROWS_AS(spearman(x, std::vector<double>{1, 2}), std::invalid_argument);
}
