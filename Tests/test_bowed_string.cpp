// Physics on short renders: free vibration, Helmholtz at the reference point, the explicit
// contact's failure to stick, and the scheme's two scale invariances.

#include <catch2/catch.hpp>

#include <cmath>

#include <string>

#include "experiments/FreeVibration.h"
#include "experiments/Invariance.h"
#include "experiments/Validation.h"
#include "simulation/Render.h"

using namespace arco;

TEST_CASE("free vibration matches the scheme's analytic mode 1", "[physics]")
{
    for (const char* name : {"G", "A", "E"}) {
        StringGeometry g;
        g.string = openString(name);
        const FreeVibrationResult r = measureFreeVibration(g, 1.0);
        INFO("string " << name);
        CHECK(std::fabs(r.frequency - r.schemeFrequency) < 0.05);
        CHECK(r.q == Approx(r.schemeQ).epsilon(0.01));
        CHECK(r.schemeQ == Approx(900.0).epsilon(2e-3));
    }
}

TEST_CASE("Helmholtz motion at the reference point", "[physics]")
{
    BowedStringSetup setup;  // A, beta = 0.1
    HeldBowing bowing;
    bowing.force = 1.5;
    bowing.speed = 0.30;
    const SteadyState s = measureSteadyState(setup, bowing, {AnalysisWindow::Unit::Seconds, 2.0, 0.25});
    const StickSlipMetrics& m = s.metrics;
    CHECK(std::fabs(m.stickFraction - (1.0 - setup.geometry.beta)) < 0.015);
    CHECK(m.slipsPerPeriod == Approx(1.0).margin(0.02));
    CHECK(m.jitter < 1e-4);
    CHECK(m.regime == Regime::Helmholtz);
    // Flattened below the nominal 440 Hz by the bow force.
    CHECK(m.slipFrequency < 440.0);
    CHECK(m.slipFrequency > 420.0);
}

TEST_CASE("the README's headline figures at the reference point, as arco reproduce validation measures them", "[physics]")
{
    // README "What Arco is" and docs/results.md "Validation": A, 1.5 N, 0.30 m/s, beta = 0.1, 2 s
    // settled, 0.5 s window. Each figure to the digits they print (half a unit of the last digit
    // either side).
    const ResultTable rows = runValidation();
    auto measured = [&](const std::string& id) {
        for (const ResultRow& row : rows)
            if (row.id == id)
                return std::get<double>(row.measured);
        FAIL("no row " << id);
        return 0.0;
    };
    const double stickFraction = measured("ref.stick_fraction");
    const double slipFrequency = measured("ref.slip_frequency");
    const double cents08 = measured("flat.cents_0.8");
    const double cents15 = measured("flat.cents_1.5");
    CHECK(std::fabs(stickFraction - 0.8918) < 0.5e-4);
    CHECK(std::fabs(slipFrequency - 432.43) < 0.005);
    // "exactly 48000/111: the limit cycle locks to a whole number of samples"
    CHECK(std::fabs(slipFrequency - 48000.0 / 111.0) < 1e-9 * slipFrequency);
    CHECK(std::fabs(cents08 - -14.4) < 0.05);
    CHECK(std::fabs(cents15 - -30.0) < 0.05);
}

TEST_CASE("the explicit contact never sticks, whatever the force", "[physics]")
{
    BowedStringSetup setup;
    setup.contact = ContactMode::Explicit;
    for (double force : {0.05, 0.1, 0.2, 0.5, 1.0, 1.5, 2.5, 4.0}) {
        HeldBowing bowing;
        bowing.force = force;
        bowing.speed = 0.30;
        const SteadyState s = measureSteadyState(setup, bowing, {AnalysisWindow::Unit::Seconds, 0.2, 0.2});
        INFO("F_N = " << force);
        CHECK(s.metrics.stickFraction <= 0.35);
        CHECK(s.metrics.regime != Regime::Helmholtz);
    }
}

TEST_CASE("a stopped position is the open string with time relabelled", "[physics][invariance]")
{
    // F5 against G6 on E, 16 operating points.
    const InvarianceResult r = stoppedPositionInvariance(openString("E"), 1, 15, 8000);
    REQUIRE(r.perPoint.size() == 16);
    CHECK(r.maxAbsDifference < 1e-11);
}

TEST_CASE("strings bowed at forces in the ratio of their impedances are one simulation", "[physics][invariance]")
{
    const InvarianceResult r = impedanceScaling(openString("G"), openString("E"), 8000);
    REQUIRE(r.perPoint.size() == 16);
    CHECK(r.maxAbsDifference < 1e-11);

    // The control: the same force on both strings is a different simulation.
    BowedStringSetup g, e;
    g.geometry.string = openString("G");
    e.geometry.string = openString("E");
    HeldBowing same;
    same.force = 1.0;
    same.speed = 0.3;
    CHECK(compareRelativeVelocity(g, same, e, same, 8000).maxAbsDifference > 1e-3);
}

TEST_CASE("frog force is transmitted as alpha(s) and s advances with the bow", "[physics]")
{
    BowStroke stroke;
    CHECK(stroke.transmission() == 1.0);
    stroke.position = 1.0;
    CHECK(stroke.transmission() == Approx(0.5));
    stroke.position = 0.0;
    stroke.advance(0.3, 1.0);
    CHECK(stroke.position == Approx(0.3 / kBowLength));
    for (int i = 0; i < 10; ++i)
        stroke.advance(0.3, 1.0);
    CHECK(stroke.position == 1.0);
}

TEST_CASE("a copied string carries on exactly as the original, independently", "[physics]")
{
    BowedString original;
    for (int i = 0; i < 3000; ++i)
        original.step(1.5, 0.3);
    BowedString copy = original;
    BowedString assigned;
    assigned = original;
    for (int i = 0; i < 3000; ++i) {
        const double a = original.step(1.5, 0.3).relativeVelocity;
        REQUIRE(copy.step(1.5, 0.3).relativeVelocity == a);
        REQUIRE(assigned.step(1.5, 0.3).relativeVelocity == a);
    }
}
