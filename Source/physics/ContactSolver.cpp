#include "physics/ContactSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arco {

namespace {

// Bisection for the sign change of f on [lo, hi] (f(lo) and f(hi) of opposite sign, or the end
// where f is closest to zero if they are not). Setup-time only.
template <class F>
double bisect(F&& f, double lo, double hi, int iterations = 200)
{
    double fLo = f(lo);
    for (int i = 0; i < iterations && hi - lo > 0.0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        const double fMid = f(mid);
        if ((fMid < 0.0) == (fLo < 0.0)) {
            lo = mid;
            fLo = fMid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

} // namespace

ContactSolver::ContactSolver(const FrictionCurve& friction, const ContactSolverSettings& settings)
    : friction_(friction), settings_(settings)
{
    settings_.maxIterations = std::clamp(settings_.maxIterations, 1, 255);
    locateShapePoints();
    setCoefficient(0.0);
}

void ContactSolver::locateShapePoints()
{
    // Scan phi' on a logarithmic grid well past both Stribeck scales, then refine by bisection.
    const auto& c = friction_.constants();
    const double lo = c.vEps * 1e-3;
    const double hi = 100.0 * std::max(c.v1, c.v2);
    constexpr int kScan = 4000;
    const double ratio = std::pow(hi / lo, 1.0 / kScan);
    double previousV = lo;
    double previousSlope = friction_.evaluate(lo).slope;
    double minSlope = previousSlope;
    int minIndex = 0;
    bool peakFound = false;
    double v = lo;
    for (int i = 1; i <= kScan; ++i) {
        v *= ratio;
        const double slope = friction_.evaluate(v).slope;
        if (!peakFound && previousSlope > 0.0 && slope <= 0.0) {
            peakFound = true;
            peakVelocity_ = bisect([&](double x) { return friction_.evaluate(x).slope; }, previousV, v);
        }
        if (slope < minSlope) {
            minSlope = slope;
            minIndex = i;
        }
        previousV = v;
        previousSlope = slope;
    }
    hasFallingPart_ = peakFound && minSlope < 0.0;
    if (!hasFallingPart_)
        return;
    const double left = lo * std::pow(ratio, std::max(0, minIndex - 1));
    const double right = lo * std::pow(ratio, std::min(kScan, minIndex + 1));
    steepestVelocity_ = bisect([&](double x) { return friction_.curvaturePositive(x); }, left, right);
    steepestSlope_ = friction_.evaluate(steepestVelocity_).slope;
}

void ContactSolver::setCoefficient(double a)
{
    if (!(a >= 0.0) || !std::isfinite(a))
        a = 0.0;  // a NaN or negative force must never reach the iteration
    if (a == a_)
        return;
    a_ = a;
    locateFolds();
}

void ContactSolver::locateFolds()
{
    folds_ = {};
    if (!hasFallingPart_ || a_ * -steepestSlope_ <= 1.0)
        return;  // F is monotone: one root for every v*
    const double target = -1.0 / a_;
    auto excess = [&](double v) { return friction_.evaluate(v).slope - target; };
    // phi' falls from 0 at the peak to its minimum, then rises towards 0 from below.
    folds_.stickEdge = bisect(excess, peakVelocity_, steepestVelocity_, 80);
    double hi = std::max(2.0 * steepestVelocity_, 1e-3);
    for (int i = 0; i < 64 && excess(hi) < 0.0; ++i)
        hi *= 2.0;
    folds_.slipEdge = bisect(excess, steepestVelocity_, hi, 80);
    folds_.multipleRoots = true;
    folds_.stickLimit = folds_.stickEdge + a_ * friction_.phi(folds_.stickEdge);
    folds_.slipLimit = folds_.slipEdge + a_ * friction_.phi(folds_.slipEdge);
}

ContactPhase ContactSolver::phaseOf(double v) const
{
    const double stickEdge = folds_.multipleRoots ? folds_.stickEdge : peakVelocity_;
    if (std::fabs(v) <= stickEdge)
        return ContactPhase::Stick;
    return v > 0.0 ? ContactPhase::SlipPositive : ContactPhase::SlipNegative;
}

bool ContactSolver::solveOnBranch(double vStar, ContactPhase branch, double guess, ContactSolution& out) const
{
    if (!folds_.multipleRoots) {
        out = solve(vStar, branch, guess);
        return out.phase == branch;
    }
    const ContactFolds& f = folds_;
    switch (branch) {
    case ContactPhase::Stick:
        if (std::fabs(vStar) > f.stickLimit)
            return false;
        out = solveInBracket(vStar, -f.stickEdge, f.stickEdge, guess);
        break;
    case ContactPhase::SlipPositive:
        if (vStar < f.slipLimit)
            return false;
        out = solveInBracket(vStar, f.slipEdge, std::max(vStar, f.slipEdge), guess);
        break;
    case ContactPhase::SlipNegative:
        if (vStar > -f.slipLimit)
            return false;
        out = solveInBracket(vStar, std::min(vStar, -f.slipEdge), -f.slipEdge, guess);
        break;
    }
    out.phase = branch;
    return true;
}

} // namespace arco
