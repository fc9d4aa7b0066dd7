// Stick-slip diagnostics against synthetic relative-velocity signals whose answers are known in
// closed form, so a wrong threshold, a missed crossing or a coarse onset time shows as a number.

#include "diagnostics/Regime.h"
#include "diagnostics/StickSlipAnalysis.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace arco;

namespace {

constexpr double sampleRate = 48000.0;
constexpr double nominalF0 = 440.0;
constexpr double epsilon = 1e-3;
constexpr double pi = 3.14159265358979323846;

// One slip pulse, tau samples after it starts. The leading edge first falls at exactly epsilon per
// sample for two samples, so the |v_rel| = epsilon crossing (tau = 1) always has a sample on each
// side on the same straight piece: linear interpolation then recovers the crossing exactly, and
// any error in the onset time is the analyser's, not the signal's. The rest of the pulse is a deep,
// steep slip as in Helmholtz motion.
double slipPulse(double tau, double widthSamples)
{
    constexpr double gentleEdge = 2.0;
    constexpr double steepEdge = 2.0;
    constexpr double release = 2.0;
    constexpr double depth = 0.5;
    if (tau < 0.0 || tau >= widthSamples)
        return 0.0;
    if (tau < gentleEdge)
        return -epsilon * tau;
    if (tau < gentleEdge + steepEdge)
        return -gentleEdge * epsilon - (tau - gentleEdge) / steepEdge * (depth - gentleEdge * epsilon);
    if (tau < widthSamples - release)
        return -depth;
    return -depth * (widthSamples - tau) / release;
}

// Zero (sticking) everywhere except the slip pulses starting at the given times.
std::vector<double> pulseTrain(std::size_t samples, const std::vector<double>& pulseStarts,
                               double widthSamples)
{
    std::vector<double> velocity(samples, 0.0);
    for (double start : pulseStarts)
        for (auto n = static_cast<std::size_t>(std::ceil(start));
             n < samples && static_cast<double>(n) < start + widthSamples; ++n)
            velocity[n] += slipPulse(static_cast<double>(n) - start, widthSamples);
    return velocity;
}

// Pulse starts at (k + phase) * period for every phase and every whole period in the window.
std::vector<double> periodicStarts(std::size_t samples, double periodSamples,
                                   const std::vector<double>& phases)
{
    std::vector<double> starts;
    for (int k = 0; k * periodSamples < static_cast<double>(samples); ++k)
        for (double phase : phases)
            starts.push_back((k + phase) * periodSamples);
    return starts;
}

// The analyser sees a pulse's onset at the first sample at or past its crossing (start + 1), and
// only if that sample and the one before it are inside the window.
int detectableOnsets(const std::vector<double>& starts, std::size_t samples)
{
    int count = 0;
    for (double start : starts) {
        const double firstSlipSample = std::ceil(start + 1.0);
        if (firstSlipSample >= 1.0 && firstSlipSample <= static_cast<double>(samples) - 1.0)
            ++count;
    }
    return count;
}

StickSlipMetrics analyse(const std::vector<double>& velocity)
{
    StickSlipInput input;
    input.relativeVelocity = velocity;
    input.sampleRate = sampleRate;
    input.nominalF0 = nominalF0;
    input.tolerance = epsilon;
    return analyseStickSlip(input);
}

constexpr std::size_t quarterSecond = 12000;
constexpr double notANumber = std::numeric_limits<double>::quiet_NaN();

} // namespace

TEST_CASE("Helmholtz-like motion: 90% stick, one slip per period", "[diagnostics]")
{
    // A period that is not a whole number of samples, slightly flat of the nominal f0 as a bowed
    // string is: every onset falls at a different sub-sample phase.
    const double trueFrequency = 432.4;
    const double period = sampleRate / trueFrequency;
    const auto starts = periodicStarts(quarterSecond, period, {0.9});
    const auto metrics = analyse(pulseTrain(quarterSecond, starts, 0.1 * period));

    CHECK(metrics.regime == Regime::Helmholtz);
    // Stick is the 90% of zeros plus the one sample per pulse still below epsilon on the edge.
    CHECK(metrics.stickFraction == Approx(0.9 + 1.0 / period).margin(0.003));
    CHECK(metrics.slipOnsets == detectableOnsets(starts, quarterSecond));
    CHECK(metrics.slipsPerPeriod == Approx(trueFrequency / nominalF0).margin(0.01));
    // Whole-sample onset times would be off by up to a sample in ~111 and give jitter ~3e-3 and a
    // frequency error ~1e-4; only interpolated times get this close.
    CHECK(std::abs(metrics.slipFrequency / trueFrequency - 1.0) < 1e-6);
    CHECK(metrics.jitter < 1e-9);
    CHECK(metrics.windowSeconds == Approx(0.25));
}

TEST_CASE("Two slips per period is multiple slipping", "[diagnostics]")
{
    const double period = sampleRate / nominalF0;
    const auto starts = periodicStarts(quarterSecond, period, {0.4, 0.9});
    const auto metrics = analyse(pulseTrain(quarterSecond, starts, 0.1 * period));

    CHECK(metrics.regime == Regime::MultipleSlipping);
    CHECK(metrics.slipsPerPeriod == Approx(2.0).margin(0.02));
    CHECK(metrics.stickFraction == Approx(0.8).margin(0.03));
    CHECK(metrics.slipFrequency == Approx(2.0 * nominalF0).epsilon(1e-6));
}

TEST_CASE("One slip every two periods is sub-harmonic", "[diagnostics]")
{
    const double doublePeriod = 2.0 * sampleRate / nominalF0;
    const auto starts = periodicStarts(quarterSecond, doublePeriod, {0.9});
    const auto metrics = analyse(pulseTrain(quarterSecond, starts, 0.1 * doublePeriod));

    CHECK(metrics.regime == Regime::Subharmonic);
    CHECK(metrics.slipsPerPeriod == Approx(0.5).margin(0.02));
    CHECK(metrics.slipFrequency == Approx(nominalF0 / 2.0).epsilon(1e-6));
}

TEST_CASE("Constant sticking: no onsets, no slip frequency", "[diagnostics]")
{
    // Creep well inside the tolerance, so the test is about the threshold and not about exact zeros.
    std::vector<double> velocity(quarterSecond);
    for (std::size_t n = 0; n < velocity.size(); ++n)
        velocity[n] = 0.5 * epsilon * std::sin(2.0 * pi * nominalF0 * n / sampleRate);
    const auto metrics = analyse(velocity);

    CHECK(metrics.regime == Regime::Sticking);
    CHECK(metrics.stickFraction == 1.0);
    CHECK(metrics.slipOnsets == 0);
    CHECK(metrics.slipsPerPeriod == 0.0);
    CHECK(std::isnan(metrics.slipFrequency));
    CHECK(std::isnan(metrics.jitter));
}

TEST_CASE("Continuous slipping", "[diagnostics]")
{
    std::vector<double> velocity(quarterSecond);
    for (std::size_t n = 0; n < velocity.size(); ++n)
        velocity[n] = -0.3 + 0.01 * std::sin(2.0 * pi * nominalF0 * n / sampleRate);
    const auto metrics = analyse(velocity);

    CHECK(metrics.regime == Regime::Slipping);
    CHECK(metrics.stickFraction == 0.0);
    CHECK(metrics.slipOnsets == 0);
    CHECK(std::isnan(metrics.slipFrequency));
}

namespace {

// v_rel = A sin(2 pi f0 t) - (A - peak): periodic at f0, with its top `peak` < epsilon, so |v_rel|
// dips below epsilon once per period, for the share of the period where sin > 1 - (peak + eps)/A.
std::vector<double> smallAmplitudeSlipping(double amplitude, double peak)
{
    std::vector<double> velocity(quarterSecond);
    for (std::size_t n = 0; n < velocity.size(); ++n)
        velocity[n] = amplitude * std::sin(2.0 * pi * nominalF0 * n / sampleRate) - (amplitude - peak);
    return velocity;
}

double expectedDipShare(double amplitude, double peak)
{
    return std::acos(1.0 - (peak + epsilon) / amplitude) / pi;
}

} // namespace

TEST_CASE("Small-amplitude periodic slipping is not Helmholtz motion", "[diagnostics]")
{
    SECTION("a short stick-like dip each period is raucous")
    {
        const double amplitude = 0.01, peak = 0.5 * epsilon;
        REQUIRE(expectedDipShare(amplitude, peak) > 0.05);
        REQUIRE(expectedDipShare(amplitude, peak) < 0.35);
        const auto metrics = analyse(smallAmplitudeSlipping(amplitude, peak));

        // Right period, regular: a periodicity test alone would call this Helmholtz.
        CHECK(metrics.slipsPerPeriod == Approx(1.0).margin(0.01));
        CHECK(metrics.jitter < 1e-3);
        CHECK(metrics.stickFraction == Approx(expectedDipShare(amplitude, peak)).margin(0.005));
        CHECK(metrics.regime == Regime::Raucous);
    }
    SECTION("a dip under 5% of each period is slipping")
    {
        const double amplitude = 0.34, peak = 0.5 * epsilon;
        REQUIRE(expectedDipShare(amplitude, peak) < 0.05);
        const auto metrics = analyse(smallAmplitudeSlipping(amplitude, peak));

        CHECK(metrics.slipsPerPeriod == Approx(1.0).margin(0.01));
        CHECK(metrics.stickFraction == Approx(expectedDipShare(amplitude, peak)).margin(0.005));
        CHECK(metrics.regime == Regime::Slipping);
    }
}

TEST_CASE("Irregular slip intervals are raucous", "[diagnostics]")
{
    const double period = sampleRate / nominalF0;
    const std::size_t samples = 4 * quarterSecond;
    // Intervals uniform in [0.4, 1.6] periods: mean one period, relative spread 1.2/sqrt(12) = 0.35.
    std::mt19937 generator(20240611);
    std::uniform_real_distribution<double> interval(0.4 * period, 1.6 * period);
    std::vector<double> starts;
    for (double start = 0.3 * period; start < static_cast<double>(samples); start += interval(generator))
        starts.push_back(start);
    const auto metrics = analyse(pulseTrain(samples, starts, 0.2 * period));

    CHECK(metrics.regime == Regime::Raucous);
    CHECK(metrics.jitter > 0.3);
    CHECK(metrics.jitter < 0.4);
    CHECK(metrics.stickFraction == Approx(0.8).margin(0.03));
    CHECK(metrics.slipsPerPeriod == Approx(1.0).margin(0.1));
}

TEST_CASE("Onset times are interpolated between samples", "[diagnostics]")
{
    SECTION("hand-computed onsets, frequency and jitter")
    {
        std::vector<double> velocity(30, 0.0);
        velocity[2] = 0.0005; // crossing halfway to the next sample: onset at 2.5
        velocity[3] = 0.0015;
        velocity[4] = 0.5;
        velocity[11] = 0.002; // from 0 at sample 10: onset at 10.5
        velocity[12] = 0.3;
        velocity[22] = -0.0008; // the magnitude crosses, whatever the sign: onset at 22.5
        velocity[23] = -0.0012;
        velocity[24] = -0.4;
        StickSlipInput input;
        input.relativeVelocity = velocity;
        input.sampleRate = 8.0;
        input.nominalF0 = 1.0;
        const auto metrics = analyseStickSlip(input);

        CHECK(metrics.slipOnsets == 3);
        // Spacings 8 and 12 samples: mean 10 samples at 8 Hz, population std 2.
        CHECK(metrics.slipFrequency == Approx(0.8).epsilon(1e-12));
        CHECK(metrics.jitter == Approx(0.2).epsilon(1e-12));
        CHECK(metrics.stickFraction == Approx(24.0 / 30.0).epsilon(1e-12));
        CHECK(metrics.slipsPerPeriod == Approx(3.0 / 3.75).epsilon(1e-12));
        CHECK(metrics.windowSeconds == Approx(3.75).epsilon(1e-12));
    }
    SECTION("a sample exactly at the tolerance is slipping")
    {
        const std::vector<double> velocity{0.0, epsilon, 0.0, 0.0, epsilon};
        const auto metrics = analyse(velocity);
        CHECK(metrics.stickFraction == Approx(0.6));
        CHECK(metrics.slipOnsets == 2);
        CHECK(metrics.slipFrequency == Approx(sampleRate / 3.0).epsilon(1e-12));
        CHECK(std::isnan(metrics.jitter)); // one spacing has no spread
    }
    SECTION("a window that opens mid-slip has no onset at its first sample")
    {
        const std::vector<double> velocity{0.5, 0.5, 0.0, 0.5};
        CHECK(analyse(velocity).slipOnsets == 1);
    }
}

TEST_CASE("Bow-point displacement peak to peak", "[diagnostics]")
{
    // A sawtooth of whole-sample period whose ramp hits both extremes exactly.
    const std::size_t period = 100;
    const double span = 2e-4;
    std::vector<double> velocity(10 * period, 0.0);
    std::vector<double> displacement(velocity.size());
    for (std::size_t n = 0; n < displacement.size(); ++n)
        displacement[n] = 3e-5 + span * (static_cast<double>(n % period) / (period - 1) - 0.5);

    StickSlipInput input;
    input.relativeVelocity = velocity;
    input.bowDisplacement = displacement;
    input.sampleRate = sampleRate;
    input.nominalF0 = nominalF0;
    CHECK(analyseStickSlip(input).displacementPeakToPeak == Approx(span).epsilon(1e-12));

    input.bowDisplacement = {};
    CHECK(analyseStickSlip(input).displacementPeakToPeak == 0.0);
}

TEST_CASE("classifyRegime applies the rules in order, thresholds exclusive", "[diagnostics]")
{
    SECTION("each threshold value itself does not trigger its rule")
    {
        CHECK(classifyRegime(0.98, 1.0, 0.0) == Regime::Helmholtz);
        CHECK(classifyRegime(0.05, 1.0, 0.0) == Regime::Raucous); // eta < 0.35 still applies
        CHECK(classifyRegime(0.9, 1.5, 0.0) == Regime::Helmholtz);
        CHECK(classifyRegime(0.9, 0.6, 0.0) == Regime::Helmholtz);
        CHECK(classifyRegime(0.9, 1.0, 0.25) == Regime::Helmholtz);
        CHECK(classifyRegime(0.35, 1.0, 0.0) == Regime::Helmholtz);
    }
    SECTION("just past each threshold triggers it")
    {
        CHECK(classifyRegime(0.9801, 1.0, 0.0) == Regime::Sticking);
        CHECK(classifyRegime(0.0499, 1.0, 0.0) == Regime::Slipping);
        CHECK(classifyRegime(0.9, 1.5001, 0.0) == Regime::MultipleSlipping);
        CHECK(classifyRegime(0.9, 0.5999, 0.0) == Regime::Subharmonic);
        CHECK(classifyRegime(0.9, 1.0, 0.2501) == Regime::Raucous);
        CHECK(classifyRegime(0.3499, 1.0, 0.0) == Regime::Raucous);
    }
    SECTION("earlier rules win")
    {
        CHECK(classifyRegime(0.99, 3.0, 1.0) == Regime::Sticking);
        CHECK(classifyRegime(0.01, 3.0, 1.0) == Regime::Slipping);
        CHECK(classifyRegime(0.2, 3.0, 1.0) == Regime::MultipleSlipping);
        CHECK(classifyRegime(0.2, 0.3, 1.0) == Regime::Subharmonic);
    }
    SECTION("NaN jitter never makes a regime raucous")
    {
        CHECK(classifyRegime(0.9, 1.0, notANumber) == Regime::Helmholtz);
        CHECK(classifyRegime(0.2, 1.0, notANumber) == Regime::Raucous); // but the stick rule still does
    }
    SECTION("custom thresholds are honoured")
    {
        RegimeThresholds strict;
        strict.raucousJitter = 0.01;
        strict.minimumStick = 0.5;
        CHECK(classifyRegime(0.9, 1.0, 0.02) == Regime::Helmholtz);
        CHECK(classifyRegime(0.9, 1.0, 0.02, strict) == Regime::Raucous);
        CHECK(classifyRegime(0.4, 1.0, 0.0, strict) == Regime::Raucous);
    }
}

TEST_CASE("Stick tolerance", "[diagnostics]")
{
    StickTolerance tolerance;
    CHECK(tolerance.at(0.0) == 1e-3);
    CHECK(tolerance.at(0.5) == 1e-3);

    tolerance.mode = StickTolerance::Mode::ProportionalToBowSpeed;
    CHECK(tolerance.at(0.2) == Approx(2e-3));
    CHECK(tolerance.at(-0.2) == Approx(2e-3));
    CHECK(tolerance.at(1e-4) == 1e-5); // a bow barely moving still has a usable tolerance
    CHECK(tolerance.at(0.0) == 1e-5);
}

TEST_CASE("Analysis window in samples", "[diagnostics]")
{
    AnalysisWindow periods; // defaults: settle 140, length 60 periods
    CHECK(periods.settleSamples(48000.0, 440.0) == 15273); // 15272.73 rounds up
    CHECK(periods.lengthSamples(48000.0, 440.0) == 6545);  // 6545.45 rounds down

    AnalysisWindow seconds{AnalysisWindow::Unit::Seconds, 0.5, 2.0};
    CHECK(seconds.settleSamples(48000.0, 440.0) == 24000);
    CHECK(seconds.lengthSamples(44100.0, 196.0) == 88200);
    CHECK(seconds.lengthSamples(44100.0, 0.0) == 88200); // f0 plays no part in seconds

    AnalysisWindow empty{AnalysisWindow::Unit::Periods, 0.0, 0.0};
    CHECK(empty.lengthSamples(48000.0, 440.0) == 0);
}

TEST_CASE("Analysis window rejects bad values", "[diagnostics]")
{
    using Catch::Contains;
    AnalysisWindow window;
    CHECK_THROWS_AS(window.settleSamples(0.0, 440.0), std::invalid_argument);
    CHECK_THROWS_WITH(window.settleSamples(-48000.0, 440.0), Contains("sampleRate"));
    CHECK_THROWS_WITH(window.lengthSamples(notANumber, 440.0), Contains("sampleRate"));
    CHECK_THROWS_WITH(window.lengthSamples(48000.0, 0.0), Contains("nominalF0"));
    CHECK_THROWS_WITH(window.lengthSamples(48000.0, -440.0), Contains("nominalF0"));

    window.settle = -1.0;
    CHECK_THROWS_WITH(window.settleSamples(48000.0, 440.0), Contains("settle"));
    CHECK_NOTHROW(window.lengthSamples(48000.0, 440.0));
    window.settle = 140.0;
    window.length = notANumber;
    CHECK_THROWS_WITH(window.lengthSamples(48000.0, 440.0), Contains("length"));
    window.length = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(window.lengthSamples(48000.0, 440.0), std::invalid_argument);
    window.length = 1e300;
    CHECK_THROWS_AS(window.lengthSamples(48000.0, 440.0), std::invalid_argument);
}

TEST_CASE("analyseStickSlip rejects bad input", "[diagnostics]")
{
    using Catch::Contains;
    const std::vector<double> velocity{0.0, 0.5, 0.0, 0.5};
    const std::vector<double> shortDisplacement{0.0, 1e-4};
    StickSlipInput input;
    input.relativeVelocity = velocity;
    input.sampleRate = sampleRate;
    input.nominalF0 = nominalF0;
    REQUIRE_NOTHROW(analyseStickSlip(input));

    SECTION("rates and tolerance")
    {
        input.sampleRate = 0.0;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("sampleRate"));
        input.sampleRate = sampleRate;
        input.nominalF0 = -440.0;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("nominalF0"));
        input.nominalF0 = notANumber;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("nominalF0"));
        input.nominalF0 = nominalF0;
        input.tolerance = 0.0;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("tolerance"));
        input.tolerance = notANumber;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("tolerance"));
    }
    SECTION("signals")
    {
        input.bowDisplacement = shortDisplacement;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("bowDisplacement"));
        input.bowDisplacement = {};
        input.relativeVelocity = {};
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("relativeVelocity"));

        std::vector<double> diverged = velocity;
        diverged[2] = notANumber;
        input.relativeVelocity = diverged;
        CHECK_THROWS_WITH(analyseStickSlip(input), Contains("relativeVelocity[2]"));
        diverged[2] = std::numeric_limits<double>::infinity();
        CHECK_THROWS_AS(analyseStickSlip(input), std::invalid_argument);
    }
}

TEST_CASE("Regime ids round-trip", "[diagnostics]")
{
    const std::vector<std::pair<Regime, const char*>> expected{
        {Regime::Helmholtz, "helmholtz"},     {Regime::MultipleSlipping, "multiple"},
        {Regime::Raucous, "raucous"},         {Regime::Subharmonic, "subharmonic"},
        {Regime::Sticking, "sticking"},       {Regime::Slipping, "slipping"}};
    for (const auto& [regime, id] : expected) {
        CHECK(regimeId(regime) == id);
        Regime parsed = regime == Regime::Helmholtz ? Regime::Slipping : Regime::Helmholtz;
        CHECK(regimeFromId(id, parsed));
        CHECK(parsed == regime);
    }

    Regime untouched = Regime::Raucous;
    CHECK_FALSE(regimeFromId("Helmholtz", untouched)); // ids are lower case
    CHECK_FALSE(regimeFromId("", untouched));
    CHECK_FALSE(regimeFromId("unknown", untouched));
    CHECK(untouched == Regime::Raucous);
}
