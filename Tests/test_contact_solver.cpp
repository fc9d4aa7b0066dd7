// The implicit contact solve on its own: root continuation, the bracketed fallback, the cap, and
// finiteness over the whole command range.

#include <catch2/catch.hpp>

#include <cmath>

#include "physics/BowedString.h"
#include "physics/ContactSolver.h"

using namespace arco;

namespace {

// a at F_N on the open A string (a = Gamma lambda F_N / (2 Z)).
double coefficientFor(double force)
{
    return makeStringScheme({}).aPerNewton * force;
}

double residual(const ContactSolver& s, double vStar, double v)
{
    return v + s.coefficient() * s.friction().phi(v) - vStar;
}

} // namespace

TEST_CASE("folds appear once a phi' < -1 and bound the stick and slip branches", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(coefficientFor(0.001));
    CHECK_FALSE(solver.folds().multipleRoots);

    solver.setCoefficient(coefficientFor(1.5));
    const ContactFolds& f = solver.folds();
    REQUIRE(f.multipleRoots);
    CHECK(f.stickEdge > 0.0);
    CHECK(f.stickEdge < f.slipEdge);
    CHECK(f.stickLimit > f.slipLimit);
    // At each fold F'(v) = 0.
    CHECK(std::fabs(solver.slope(f.stickEdge)) < 1e-6);
    CHECK(std::fabs(solver.slope(f.slipEdge)) < 1e-6);
    // Between the folds F falls; on either side it rises.
    CHECK(solver.slope(0.5 * (f.stickEdge + f.slipEdge)) < 0.0);
    CHECK(solver.slope(0.5 * f.stickEdge) > 0.0);
    CHECK(solver.slope(2.0 * f.slipEdge) > 0.0);
}

TEST_CASE("root selection continues the current phase and never takes the intermediate root", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(coefficientFor(1.5));
    const ContactFolds& f = solver.folds();
    // A v* with three roots: above the slip branch's minimum, below the stick branch's maximum.
    const double vStar = 0.5 * (f.stickLimit + f.slipLimit);

    const ContactSolution fromStick = solver.solve(vStar, ContactPhase::Stick, 0.0);
    CHECK(fromStick.phase == ContactPhase::Stick);
    CHECK(std::fabs(fromStick.relativeVelocity) <= f.stickEdge);
    CHECK(std::fabs(residual(solver, vStar, fromStick.relativeVelocity)) < 1e-12);

    const ContactSolution fromSlip = solver.solve(vStar, ContactPhase::SlipPositive, vStar);
    CHECK(fromSlip.phase == ContactPhase::SlipPositive);
    CHECK(fromSlip.relativeVelocity >= f.slipEdge);
    CHECK(std::fabs(residual(solver, vStar, fromSlip.relativeVelocity)) < 1e-12);

    // Mirror image on the negative side.
    const ContactSolution fromNegativeSlip = solver.solve(-vStar, ContactPhase::SlipNegative, -vStar);
    CHECK(fromNegativeSlip.phase == ContactPhase::SlipNegative);
    CHECK(fromNegativeSlip.relativeVelocity == Approx(-fromSlip.relativeVelocity).epsilon(1e-12));

    // Neither root is the intermediate one, which lies between the folds.
    for (double v : {fromStick.relativeVelocity, fromSlip.relativeVelocity})
        CHECK_FALSE((v > f.stickEdge && v < f.slipEdge));
}

TEST_CASE("a phase whose branch has lost its root switches to the branch that has one", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(coefficientFor(1.5));
    const ContactFolds& f = solver.folds();

    // Beyond the stick limit the bow can no longer hold the string: it must slip.
    const ContactSolution release = solver.solve(1.01 * f.stickLimit, ContactPhase::Stick, 0.0);
    CHECK(release.phase == ContactPhase::SlipPositive);
    CHECK(std::fabs(residual(solver, 1.01 * f.stickLimit, release.relativeVelocity)) < 1e-12);

    // Below the slip branch's minimum a slipping string is recaptured.
    const ContactSolution capture = solver.solve(0.99 * f.slipLimit, ContactPhase::SlipPositive, 1.0);
    CHECK(capture.phase == ContactPhase::Stick);
    CHECK(std::fabs(residual(solver, 0.99 * f.slipLimit, capture.relativeVelocity)) < 1e-12);

    // A positive slip whose v* swings far negative goes straight to negative slip.
    const ContactSolution flip = solver.solve(-1.5 * f.stickLimit, ContactPhase::SlipPositive, 1.0);
    CHECK(flip.phase == ContactPhase::SlipNegative);
}

TEST_CASE("the roots agree with an independent bisection to rounding", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(coefficientFor(1.0));
    const ContactFolds& f = solver.folds();
    for (double vStar : {-3.0, -1.0, -0.2, -1e-3, 0.0, 1e-4, 0.05, 0.9, 2.5}) {
        const ContactSolution s = solver.solve(vStar, ContactPhase::Stick, 0.0);
        // Independent root on the chosen branch by plain bisection.
        double lo, hi;
        if (s.phase == ContactPhase::Stick) {
            lo = -f.stickEdge;
            hi = f.stickEdge;
        } else if (s.phase == ContactPhase::SlipPositive) {
            lo = f.slipEdge;
            hi = std::max(vStar, f.slipEdge);
        } else {
            lo = std::min(vStar, -f.slipEdge);
            hi = -f.slipEdge;
        }
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (residual(solver, vStar, mid) < 0.0 ? lo : hi) = mid;
        }
        INFO("v* = " << vStar);
        CHECK(s.relativeVelocity == Approx(0.5 * (lo + hi)).margin(1e-15));
    }
}

TEST_CASE("the bracketed fallback is taken when Newton would leave the bracket, and stays finite", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(coefficientFor(1.5));
    const ContactFolds& f = solver.folds();
    // Just inside the stick limit the root sits next to the fold, where F' -> 0 and Newton/Halley
    // steps from the far end of the bracket overshoot.
    const double vStar = f.stickLimit * (1.0 - 1e-9);
    const ContactSolution s = solver.solve(vStar, ContactPhase::Stick, -f.stickEdge);
    CHECK(s.bisected);
    CHECK(std::isfinite(s.relativeVelocity));
    CHECK(s.phase == ContactPhase::Stick);
    CHECK(std::fabs(residual(solver, vStar, s.relativeVelocity)) < 1e-9);
}

TEST_CASE("the iteration cap is honoured and still returns a finite point of the bracket", "[solver]")
{
    ContactSolverSettings settings;
    settings.maxIterations = 2;
    ContactSolver solver{FrictionCurve{}, settings};
    solver.setCoefficient(coefficientFor(3.0));
    const ContactFolds& f = solver.folds();
    const ContactSolution s = solver.solve(0.999999 * f.stickLimit, ContactPhase::Stick, -f.stickEdge);
    CHECK(s.iterations <= 2);
    CHECK(s.capped);
    CHECK(std::isfinite(s.relativeVelocity));
    CHECK(std::fabs(s.relativeVelocity) <= f.stickEdge);
}

TEST_CASE("no NaN anywhere in the command range: forces 0-10 N, speeds 0-1 m/s", "[solver][string]")
{
    ContactSolver solver{FrictionCurve{}};
    for (double force = 0.0; force <= 10.0; force += 0.25) {
        solver.setCoefficient(coefficientFor(force));
        for (double vStar = -40.0; vStar <= 40.0; vStar += 0.37)
            for (ContactPhase phase : {ContactPhase::Stick, ContactPhase::SlipPositive, ContactPhase::SlipNegative}) {
                const ContactSolution s = solver.solve(vStar, phase, vStar);
                REQUIRE(std::isfinite(s.relativeVelocity));
                REQUIRE(std::isfinite(s.phi));
                REQUIRE_FALSE(s.capped);
            }
    }
    // And on the string itself, briefly at each point of a coarse grid.
    for (double force : {0.0, 0.05, 0.5, 2.0, 5.0, 10.0})
        for (double speed : {0.0, 0.02, 0.3, 1.0}) {
            BowedString string;
            for (int i = 0; i < 2000; ++i) {
                const StringSample out = string.step(force, speed);
                REQUIRE(std::isfinite(out.bridgeForce));
                REQUIRE(std::isfinite(out.relativeVelocity));
            }
            CHECK(string.counters().capped == 0);
        }
}

TEST_CASE("non-finite inputs cannot poison the solve", "[solver]")
{
    ContactSolver solver{FrictionCurve{}};
    solver.setCoefficient(std::nan(""));
    CHECK(solver.coefficient() == 0.0);
    solver.setCoefficient(coefficientFor(1.5));
    const ContactSolution s = solver.solve(std::nan(""), ContactPhase::Stick, std::nan(""));
    CHECK(std::isfinite(s.relativeVelocity));
}

TEST_CASE("a solve that finds the folds from the table gives the root the located folds give, bit for bit", "[solver]")
{
    // Two solvers see the same coefficients; one has its folds located before every solve, the
    // other locates them only when the table's bounds cannot decide. A sweep of v* through both
    // limits, at forces moving every step, from every phase: every root, phase and iteration
    // count must agree exactly, including those right at the table's bounds.
    ContactSolver lazy{FrictionCurve{}}, located{FrictionCurve{}};
    // The table is built by the first few solves of a friction law, and kept across forces.
    for (const double force : {1.0, 1.1, 1.2, 1.3}) {
        lazy.setCoefficient(coefficientFor(force));
        lazy.solve(0.0, ContactPhase::Stick, 0.0);
    }
    int compared = 0, differing = 0;
    for (int step = 0; step < 4000; ++step) {
        const double a = coefficientFor(0.3 + 2.5 * step / 4000.0);
        lazy.setCoefficient(a);
        located.setCoefficient(a);
        const ContactFolds& f = located.folds();
        if (!f.multipleRoots)
            continue;
        // Points across the whole range, and a few ulps either side of each limit.
        const double limits[] = {f.stickLimit, f.slipLimit};
        const double x = -1.2 * f.stickLimit + 2.4 * f.stickLimit * ((step * 37) % 101) / 100.0;
        for (const double limit : limits)
            for (const double vStar : {x, limit, std::nextafter(limit, 0.0), std::nextafter(limit, 1.0), -limit,
                                       limit * (1.0 + 1e-9), limit * (1.0 - 1e-9)})
                for (const ContactPhase phase : {ContactPhase::Stick, ContactPhase::SlipPositive, ContactPhase::SlipNegative})
                    for (const double guess : {0.0, 0.999 * f.stickEdge, 1.001 * f.stickEdge, -1.001 * f.stickEdge,
                                              0.999 * f.slipEdge, 1.001 * f.slipEdge, vStar}) {
                        // A copy per solve: each starts with the folds not located.
                        const ContactSolver fresh = lazy;
                        const ContactSolution l = fresh.solve(vStar, phase, guess);
                        const ContactSolution e = located.solve(vStar, phase, guess);
                        ++compared;
                        differing += l.relativeVelocity != e.relativeVelocity || l.phase != e.phase ||
                                     l.iterations != e.iterations || l.bisected != e.bisected;
                    }
    }
    INFO(compared << " solves compared");
    CHECK(compared > 100000);
    CHECK(differing == 0);
}
