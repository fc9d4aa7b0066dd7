// The string table and the scheme's coefficients.

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "physics/StringScheme.h"

using namespace arco;

TEST_CASE("the A string reproduces the paper's parameter table", "[scheme]")
{
    const StringScheme s = makeStringScheme({});
    CHECK(s.sampleRate == Approx(48000.0).epsilon(1e-12));
    CHECK(s.h == Approx(6.60e-3).epsilon(1e-12));
    CHECK(s.waveSpeed == Approx(290.4).epsilon(1e-12));
    CHECK(s.linearDensity == Approx(6.89e-4).epsilon(1e-3));
    CHECK(s.tension == Approx(58.1).epsilon(1e-3));
    CHECK(s.sigma0 == Approx(1.024).epsilon(1e-3));
    CHECK(s.sigma1 == Approx(5.649e-3).epsilon(1e-3));
    CHECK(s.bowNode == 5);
    CHECK(s.lambda == Approx(0.9167).epsilon(1e-4));
}

TEST_CASE("every open string runs at the same Courant number with fs scaled by f0", "[scheme]")
{
    for (const OpenString& string : kOpenStrings) {
        const StringScheme s = makeStringScheme({string});
        CHECK(s.sampleRate == Approx(48000.0 * string.f0 / 440.0).epsilon(1e-12));
        CHECK(s.waveSpeed * s.k / s.h == Approx(kCourantNumber).epsilon(1e-12));
        // The scheme's own analytic mode-1 Q sits at the design Q.
        CHECK(schemeMode(s, 1).q == Approx(string.q1).epsilon(2e-3));
        CHECK(schemeMode(s, 2).q == Approx(string.q2).epsilon(2e-3));
    }
}

TEST_CASE("a rigid stop rescales time only: the dimensionless coefficients do not move", "[scheme]")
{
    const StringScheme open = makeStringScheme({openString("E"), 0});
    const StringScheme stopped = makeStringScheme({openString("E"), 14});
    CHECK(stopped.f0 == Approx(open.f0 * std::exp2(14.0 / 12.0)).epsilon(1e-12));
    CHECK(stopped.sampleRate / stopped.f0 == Approx(open.sampleRate / open.f0).epsilon(1e-12));
    CHECK(stopped.cU == Approx(open.cU).epsilon(1e-12));
    CHECK(stopped.cUn == Approx(open.cUn).epsilon(1e-12));
    CHECK(stopped.cP == Approx(open.cP).epsilon(1e-12));
    CHECK(stopped.cPn == Approx(open.cPn).epsilon(1e-12));
    CHECK(stopped.aPerNewton == Approx(open.aPerNewton).epsilon(1e-12));
    CHECK(stopped.bowNode == open.bowNode);
}

TEST_CASE("the implicit coefficient per newton is Gamma lambda / (2 Z)", "[scheme]")
{
    for (const OpenString& string : kOpenStrings) {
        const StringScheme s = makeStringScheme({string});
        CHECK(s.aPerNewton == Approx(s.gamma * s.lambda / (2.0 * string.impedance)).epsilon(1e-12));
    }
}

TEST_CASE("bad geometry is rejected with the value named", "[scheme]")
{
    StringGeometry g;
    g.beta = 0.5;
    CHECK_THROWS_WITH(makeStringScheme(g), Catch::Contains("beta") && Catch::Contains("0.5"));
    g.beta = 0.0;
    CHECK_THROWS_AS(makeStringScheme(g), std::invalid_argument);
    g.beta = 0.005;  // rounds onto the bridge on a 51-point grid
    CHECK_THROWS_WITH(makeStringScheme(g), Catch::Contains("fixed end"));
    CHECK_THROWS_WITH(openString("Q"), Catch::Contains("'Q'"));
}

TEST_CASE("note names map to semitones above the open string", "[scheme]")
{
    CHECK(semitonesAbove(openString("A"), "C5") == 3);
    CHECK(semitonesAbove(openString("E"), "F5") == 1);
    CHECK(semitonesAbove(openString("E"), "G6") == 15);
    CHECK(semitonesAbove(openString("G"), "Bb3") == 3);
    CHECK(semitonesAbove(openString("G"), "A#3") == 3);
    CHECK_THROWS_WITH(semitonesAbove(openString("A"), "G4"), Catch::Contains("below"));
    CHECK_THROWS_WITH(semitonesAbove(openString("A"), "H4"), Catch::Contains("H4"));
    CHECK_THROWS(semitonesAbove(openString("A"), "C"));
}
