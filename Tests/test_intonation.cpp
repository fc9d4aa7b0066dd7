// The intonation correction on its own (instrument/Intonation.h), fed string samples whose period
// is known: it hears the period the string vibrates at, averages a two-period alternation, holds
// through noise and silence, follows a change with its documented time constant and without a
// step, and at amount 0 is exactly 1.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "instrument/Intonation.h"

using namespace arco;

namespace {

constexpr double kNominal = 1200.0 / 11.0;  // 109.0909...: 2 x 50 grid steps / Courant 11/12

// A band-limited sawtooth with the given period (string samples), continuing from `phase`.
void feedSawtooth(Intonation& ear, double period, int samples, double& phase, double amplitude = 0.1)
{
    for (int i = 0; i < samples; ++i) {
        double v = 0.0;
        for (int k = 1; k / period < 0.45; ++k)
            v += std::sin(2.0 * std::numbers::pi * k * phase) / k;
        ear.push(amplitude * v + 0.05);  // with a DC pull, as the bridge force has
        phase += 1.0 / period;
        phase -= std::floor(phase);
    }
}

double centsOf(double ratio) { return 1200.0 * std::log2(ratio); }

} // namespace

TEST_CASE("Intonation hears the string's period and scales the clock by P / P0", "[intonation]")
{
    Intonation ear;
    ear.prepare(kNominal);
    CHECK(ear.clockScale(1.0) == 1.0);
    double phase = 0.0;
    for (double period : {111.0, 110.0, 108.3}) {
        CAPTURE(period);
        feedSawtooth(ear, period, 8000, phase);
        CHECK(ear.locked());
        CHECK(centsOf(ear.clockScale(1.0)) == Approx(centsOf(period / kNominal)).margin(0.3));
        // Half the amount is half the correction in cents; none is exactly none.
        CHECK(centsOf(ear.clockScale(0.5)) == Approx(0.5 * centsOf(ear.clockScale(1.0))).margin(1e-9));
        CHECK(ear.clockScale(0.0) == 1.0);
    }
}

TEST_CASE("Intonation averages a period that alternates between two whole numbers of samples", "[intonation]")
{
    Intonation ear;
    ear.prepare(kNominal);
    for (int cycle = 0; cycle < 100; ++cycle) {
        const int period = cycle % 2 ? 111 : 110;
        for (int i = 0; i < period; ++i)
            ear.push(0.2 * (1.0 - 2.0 * i / period));
    }
    CHECK(ear.heardPeriod() == Approx(110.5).margin(0.05));
}

TEST_CASE("Intonation holds its estimate through noise and silence", "[intonation]")
{
    Intonation ear;
    ear.prepare(kNominal);
    double phase = 0.0;
    feedSawtooth(ear, 111.0, 8000, phase);
    const double held = ear.clockScale(1.0);
    std::mt19937 rng(4);
    std::normal_distribution<double> noise(0.0, 0.1);
    for (int i = 0; i < 4000; ++i)
        ear.push(noise(rng));
    CHECK_FALSE(ear.locked());
    CHECK(ear.clockScale(1.0) == held);
    for (int i = 0; i < 4000; ++i)
        ear.push(0.0);
    CHECK(ear.clockScale(1.0) == held);
    ear.reset();
    CHECK(ear.clockScale(1.0) == 1.0);
}

TEST_CASE("Intonation follows a change of the period with its time constant, as a glide", "[intonation]")
{
    // The bow lifts: the period relaxes from the bowed 111 samples to the free string's P0.
    Intonation ear;
    ear.prepare(kNominal);
    double phase = 0.0;
    feedSawtooth(ear, 111.0, 8000, phase);
    const double start = centsOf(ear.clockScale(1.0));
    const double end = 0.0;
    double previous = start, largestStep = 0.0;
    double crossed = -1.0;  // string samples until 1 - 1/e of the way
    const int total = static_cast<int>(6 * Intonation::kTimeConstantPeriods * kNominal);
    for (int i = 0; i < total; i += 16) {
        feedSawtooth(ear, kNominal, 16, phase);
        const double now = centsOf(ear.clockScale(1.0));
        largestStep = std::max(largestStep, std::fabs(now - previous));
        previous = now;
        if (crossed < 0.0 && (start - now) >= (1.0 - std::exp(-1.0)) * (start - end))
            crossed = i + 16;
    }
    CHECK(previous == Approx(end).margin(0.5));
    // The measurement window (two periods) adds its own lag to the one-pole's.
    const double tau = Intonation::kTimeConstantPeriods * kNominal;
    CHECK(crossed > 0.8 * tau);
    CHECK(crossed < tau + 3.0 * kNominal + Intonation::kHop);
    // Each measurement moves the clock by at most a hop's share of the difference: ~1.6 c here.
    CHECK(largestStep < 0.1 * (start - end));
}

TEST_CASE("Intonation refuses a period it cannot hold", "[intonation]")
{
    Intonation ear;
    CHECK_THROWS_AS(ear.prepare(4.0), std::invalid_argument);
    CHECK_THROWS_AS(ear.prepare(300.0), std::invalid_argument);
    CHECK_NOTHROW(ear.prepare(kNominal));
}
