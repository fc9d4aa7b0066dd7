// The ribbon's far edge's contact solve (BowedString::applyRibbonEdge): its seed, and how far its
// roots are from the exact solve's. docs/performance.md gives the figures
// (`build/Tests/arco_tests "[.measure]"` prints them).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/BowedString.h"

using namespace arco;

namespace {

struct EdgeSolveCheck {
    double maxRootError = 0.0;   // m/s, max |edge root - exact root| for the same v* and a
    long phaseDisagreements = 0;
    double iterationsPerSolve = 0.0;
    double bisectedShare = 0.0;
    long capped = 0;
};

// The A string bowed as the instrument bows it (the fast solve, 0.1 of the force on the edge), the
// force ramped from forceStart to forceEnd; every edge solve is repeated by the exact solver.
EdgeSolveCheck checkEdge(double forceStart, double forceEnd, double speed, double seconds)
{
    BowedStringSetup setup;
    setup.solver.method = ContactSolveMethod::Fast;
    BowedString string(setup);
    BowedString::RibbonEdge edge(string.solver());
    ContactSolverSettings exactSettings;  // the paper's solve: exact curve, tolerances at rounding
    ContactSolver exact(string.solver().friction(), string.solver().shape(), exactSettings);
    constexpr double kEdge = 0.1;
    const long n = static_cast<long>(seconds * string.sampleRate());
    EdgeSolveCheck c;
    for (long i = 0; i < n; ++i) {
        const double force = forceStart + (forceEnd - forceStart) * static_cast<double>(i) / static_cast<double>(n);
        string.step(force * (1.0 - kEdge), speed);
        const ContactPhase before = edge.phase;
        string.applyRibbonEdge(edge, force * kEdge, speed);
        exact.setCoefficient(edge.solver.coefficient());
        const ContactSolution e = exact.solve(edge.lastVStar, before, edge.lastV);
        c.maxRootError = std::max(c.maxRootError, std::fabs(e.relativeVelocity - edge.lastV));
        c.phaseDisagreements += e.phase != edge.phase;
    }
    const auto solves = static_cast<double>(edge.counters.solves);
    c.iterationsPerSolve = static_cast<double>(edge.counters.iterations) / solves;
    c.bisectedShare = static_cast<double>(edge.counters.bisections) / solves;
    c.capped = static_cast<long>(edge.counters.capped);
    return c;
}

} // namespace

TEST_CASE("measure: the ribbon edge's solve (printed for docs/performance.md)", "[.measure]")
{
    for (const auto& [f0, f1, vb] : {std::tuple{1.5, 1.5, 0.3}, {0.5, 2.0, 0.3}, {3.0, 3.0, 0.5}, {1.0, 1.0, 0.05}}) {
        const EdgeSolveCheck c = checkEdge(f0, f1, vb, 1.0);
        std::printf("edge, F %.2f->%.2f vb %.2f: root error %.3g m/s, phases differ %ld, it/solve %.3f, bisected %.3f %%, capped %ld\n",
                    f0, f1, vb, c.maxRootError, c.phaseDisagreements, c.iterationsPerSolve, 100.0 * c.bisectedShare, c.capped);
    }
}

TEST_CASE("the ribbon edge's solve finds the exact solve's root and phase, mostly in one or two steps and without bisecting", "[ribbon][fast_solve]")
{
    for (const auto& [f0, f1, vb] : {std::tuple{1.5, 1.5, 0.3}, {0.5, 2.0, 0.3}}) {
        INFO("force " << f0 << " -> " << f1 << " N, bow " << vb << " m/s");
        const EdgeSolveCheck c = checkEdge(f0, f1, vb, 0.5);
        CHECK(c.phaseDisagreements == 0);
        CHECK(c.maxRootError < 1e-6);      // m/s; the step tolerance's ~K s^3 is 2.5e-8
        CHECK(c.capped == 0);
        // The seed from rest where the last root's Halley step bends too far: with the Newton step
        // from the last root instead, 1.95 steps a solve and a bisection in 5.7 % of them (the
        // instrument's chord; docs/performance.md).
        CHECK(c.bisectedShare < 0.005);
        CHECK(c.iterationsPerSolve < 1.85);
    }
}
