#include "physics/ContactSolver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/BracketedNewton.h"

namespace arco {

namespace {

// A fold search gets the same budget as a bisection from the widest bracket to full precision.
constexpr int kFoldEvaluations = 100;

} // namespace

ContactSolver::ContactSolver(const FrictionCurve& friction, const ContactSolverSettings& settings)
    : ContactSolver(friction, locateFrictionShape(friction), settings)
{
}

ContactSolver::ContactSolver(const FrictionCurve& friction, const FrictionShape& shape,
                             const ContactSolverSettings& settings)
    : friction_(friction), settings_(settings), shape_(shape)
{
    if (!shape.describes(friction))
        throw std::invalid_argument("ContactSolver: the friction shape was located for another friction law");
    settings_.maxIterations = std::clamp(settings_.maxIterations, 1, 255);
    if (settings_.method == ContactSolveMethod::Fast)
        frictionTable_ = sharedFrictionTable(friction.constants());
    setCoefficient(0.0);
}

void ContactSolver::setCoefficient(double a)
{
    if (!(a >= 0.0) || !std::isfinite(a))
        a = 0.0;  // a NaN or negative force must never reach the iteration
    if (a == a_)
        return;
    a_ = a;
    forgetFolds();
}

void ContactSolver::setFrictionScale(double scale)
{
    if (scale == friction_.scale())
        return;
    const FrictionCurve friction(friction_.constants(), scale);  // may throw: before anything changes
    shape_ = updateFrictionShape(shape_, friction);
    friction_ = friction;
    table_.built = false;
    tableRequests_ = 0;
    rangeLow_ = 1.0;
    rangeHigh_ = -1.0;  // the bounds were for the old law
    forgetFolds();
}

void ContactSolver::reset()
{
    a_ = 0.0;
    forgetFolds();
}

void ContactSolver::forgetFolds()
{
    // F has folds once a phi' < -1 somewhere: at the steepest point first.
    multipleRoots_ = shape_.hasFallingPart && a_ * -shape_.steepestSlope > 1.0;
    foldsExact_ = stickLocated_ = slipLocated_ = false;
    boundsReady_ = multipleRoots_ && a_ >= rangeLow_ && a_ <= rangeHigh_;  // the last bounds still hold
    if (boundsReady_)
        bounds_ = rangeBounds_;
}

void ContactSolver::buildTable() const
{
    FoldTable& t = table_;
    t.built = true;
    t.usable = false;
    if (!shape_.hasFallingPart)
        return;
    constexpr int n = FoldTable::kPoints;
    const double peak = shape_.peakVelocity, steepest = shape_.steepestVelocity;
    // The slip side is geometric: 2^6 intervals, the ratio from six correctly rounded square roots.
    double ratio = shape_.searchEnd / steepest;
    for (int i = 0; i < 6; ++i)
        ratio = std::sqrt(ratio);
    bool monotone = true;
    for (int k = 0; k < n; ++k) {
        const double v = k == n - 1 ? steepest : peak + (steepest - peak) * k / (n - 1);
        const FrictionValueWithCurvature fv = friction_.evaluateWithCurvature(v);
        t.stickV[k] = v;
        t.stickPhi[k] = fv.phi;
        t.stickSlope[k] = fv.slope;
        // The limits' bounds need F concave over the stick side ...
        monotone = monotone && (k == 0 || t.stickSlope[k] < t.stickSlope[k - 1]) &&
                   (k == 0 || k == n - 1 || fv.curvature < 0.0);
    }
    double v = steepest;
    t.slipPoints = 0;
    for (int k = 0; k < n; ++k, v *= ratio) {
        const FrictionValueWithCurvature fv = friction_.evaluateWithCurvature(k == n - 1 ? shape_.searchEnd : v);
        t.slipV[k] = k == n - 1 ? shape_.searchEnd : v;
        t.slipPhi[k] = fv.phi;
        t.slipSlope[k] = fv.slope;
        // ... and convex over the slip side, as far as phi' < 0 (no fold beyond).
        monotone = monotone && (k == 0 || (t.slipSlope[k] > t.slipSlope[k - 1] && t.slipV[k] > t.slipV[k - 1])) &&
                   (k == 0 || fv.curvature > 0.0);
        t.slipPoints = k + 1;
        if (fv.slope >= 0.0)
            break;
    }
    monotone = monotone && t.slipPoints >= 2 && t.slipSlope[t.slipPoints - 1] >= 0.0;
    t.usable = monotone;
}

namespace {

// A grid interval counts as holding a fold only when F' is clearly of opposite signs at its ends;
// otherwise the fold is located outright.
constexpr double kSlopeMargin = 1e-12;
// The limits' bounds are widened by this, relative: far more than the rounding of F, so the
// exactly located limit always lies between them.
constexpr double kLimitMargin = 1e-11;

// The interval [i, i+1] of a grid over which F' = 1 + a phi' changes sign (falling, or rising),
// searched from `index`. False when there is none, or F' is too close to zero at an end.
bool foldInterval(const double* slope, int n, double a, bool rising, int& index)
{
    const auto fPrime = [&](int k) { return rising ? -(1.0 + a * slope[k]) : 1.0 + a * slope[k]; };
    int i = index < 0 ? 0 : (index > n - 2 ? n - 2 : index);
    while (i > 0 && !(fPrime(i) > kSlopeMargin))
        --i;
    while (i < n - 2 && !(fPrime(i + 1) < -kSlopeMargin))
        ++i;
    index = i;
    return fPrime(i) > kSlopeMargin && fPrime(i + 1) < -kSlopeMargin;
}

} // namespace

void ContactSolver::prepareBounds() const
{
    if (foldsExact_)
        return;  // the located folds set the bounds
    boundsReady_ = true;
    // A new friction law locates its folds outright for the first few coefficients: a rosin ramped
    // every sample then never pays for a table it would use once.
    if (!table_.built && ++tableRequests_ > kTableAfter)
        buildTable();
    // Bounds that hold over a small range of a around this one, so that a force ramped every sample
    // finds them again for many samples (forgetFolds): looser by the range than bounds at a alone,
    // which costs a located fold only for a v* within that much of a limit.
    const double a = a_;
    if (boundsOver(a * (1.0 - kBoundsRange), a * (1.0 + kBoundsRange), rangeBounds_)) {
        rangeLow_ = a * (1.0 - kBoundsRange);
        rangeHigh_ = a * (1.0 + kBoundsRange);
    } else if (boundsOver(a, a, rangeBounds_)) {
        rangeLow_ = rangeHigh_ = a;
    } else {
        rangeLow_ = 1.0;
        rangeHigh_ = -1.0;  // none
        exactFolds();
        return;
    }
    bounds_ = rangeBounds_;
}

// Bounds from the table that hold for every coefficient in [low, high] (low > 0), or false. As a
// grows the stick limit and the slip limit grow (phi > 0 for v > 0), the stick edge falls towards
// the peak and the slip edge rises (phi' = -1/a nears 0 on both sides): so the lower bounds on the
// limits are taken at low, the upper bounds and both edges' grid points at high.
bool ContactSolver::boundsOver(double low, double high, FoldBounds& out) const
{
    const FoldTable& t = table_;
    constexpr int n = FoldTable::kPoints;
    if (!t.built || !t.usable || !(low * -shape_.steepestSlope > 1.0))
        return false;
    if (!foldInterval(t.stickSlope.data(), n, high, false, stickIndex_) ||
        !foldInterval(t.slipSlope.data(), t.slipPoints, high, true, slipIndex_))
        return false;
    int stickLow = stickIndex_, slipLow = slipIndex_;
    if (low != high && (!foldInterval(t.stickSlope.data(), n, low, false, stickLow) ||
                        !foldInterval(t.slipSlope.data(), t.slipPoints, low, true, slipLow)))
        return false;
    const auto widen = [](double x, double sign) { return x + sign * kLimitMargin * std::fabs(x); };
    // Stick side: F concave, its maximum (the stick limit) in [v_i, v_i+1]: above both ends, below
    // both tangents.
    {
        const int i = stickLow;
        const double v0 = t.stickV[i], v1 = t.stickV[i + 1];
        const double f0 = v0 + low * t.stickPhi[i], f1 = v1 + low * t.stickPhi[i + 1];
        out.stickLimitLow = widen(f0 > f1 ? f0 : f1, -1.0);
    }
    {
        const int i = stickIndex_;
        const double v0 = t.stickV[i], v1 = t.stickV[i + 1];
        const double f0 = v0 + high * t.stickPhi[i], f1 = v1 + high * t.stickPhi[i + 1];
        const double d0 = 1.0 + high * t.stickSlope[i], d1 = 1.0 + high * t.stickSlope[i + 1];
        out.stickInner = v0;
        const double t0 = f0 + d0 * (v1 - v0), t1 = f1 + d1 * (v0 - v1);
        out.stickLimitHigh = widen(t0 < t1 ? t0 : t1, 1.0);
    }
    // Slip side: F convex, its minimum (the slip limit) in [v_j, v_j+1]: below both ends, above
    // both tangents.
    {
        const int j = slipIndex_;
        const double v0 = t.slipV[j], v1 = t.slipV[j + 1];
        const double f0 = v0 + high * t.slipPhi[j], f1 = v1 + high * t.slipPhi[j + 1];
        out.slipInner = v1;
        out.slipLimitHigh = widen(f0 < f1 ? f0 : f1, 1.0);
    }
    {
        const int j = slipLow;
        const double v0 = t.slipV[j], v1 = t.slipV[j + 1];
        const double f0 = v0 + low * t.slipPhi[j], f1 = v1 + low * t.slipPhi[j + 1];
        const double d0 = 1.0 + low * t.slipSlope[j], d1 = 1.0 + low * t.slipSlope[j + 1];
        const double t0 = f0 + d0 * (v1 - v0), t1 = f1 + d1 * (v0 - v1);
        out.slipLimitLow = widen(t0 > t1 ? t0 : t1, -1.0);
    }
    return true;
}

void ContactSolver::locateFolds() const
{
    foldsExact_ = boundsReady_ = true;
    if (!multipleRoots_) {
        folds_ = {};
        bounds_ = {};
        return;  // F is monotone: one root for every v*
    }
    if (!stickLocated_)
        locateStickFold();
    if (!slipLocated_)
        locateSlipFold();
    folds_.multipleRoots = true;
    bounds_ = {folds_.stickEdge, folds_.stickLimit, folds_.stickLimit,
               folds_.slipEdge, folds_.slipLimit, folds_.slipLimit};
}

// The folds are the roots of F'(v) = 1 + a phi'(v). phi' falls from 0 at the peak to its minimum
// at the steepest point (the stick edge lies between), then rises towards 0 (the slip edge lies
// beyond). Each is located alone, when a solve needs it: a branch's bracket needs only its own.
void ContactSolver::locateStickFold() const
{
    stickLocated_ = true;
    folds_.stickEdge = locateFold(shape_.peakVelocity, shape_.steepestVelocity, false, folds_.stickLimit);
}

void ContactSolver::locateSlipFold() const
{
    slipLocated_ = true;
    const double a = a_;
    double end = shape_.searchEnd;
    if (!(1.0 + a * shape_.searchEndSlope > 0.0)) {
        // F' is still negative where the shape's scan ended (a friction law that falls very
        // slowly): search further out. Never for the default law, whose phi' > 0 there.
        for (int i = 0; i < 64 && !(1.0 + a * friction_.evaluate(end).slope > 0.0); ++i)
            end *= 2.0;
    }
    folds_.slipEdge = locateFold(shape_.steepestVelocity, end, true, folds_.slipLimit);
}

// One fold: the root of F' on [lo, hi], which F' crosses rising or falling, by bracketed Newton
// from the middle of the falling part or twice the steepest point on the rising one, and the
// limit F there.
double ContactSolver::locateFold(double lo, double hi, bool rising, double& limit) const
{
    const double a = a_;
    FrictionValueWithCurvature last{};
    double at = 0.0;
    const BracketedRoot r = bracketedNewton(
        [&](double v) {
            last = friction_.evaluateWithCurvature(v);
            at = v;
            return NewtonPoint{1.0 + a * last.slope, a * last.curvature};
        },
        lo, hi, rising ? 2.0 * lo : 0.5 * (lo + hi), rising, kFoldEvaluations);
    // F(fold) from F and F' at the last point: F' = 0 at the fold, so this first-order step is
    // exact to second order in a distance already below 2^-30 of v.
    limit = at + a * last.phi + (1.0 + a * last.slope) * (r.root - at);
    return r.root;
}

ContactPhase ContactSolver::phaseOf(double v) const
{
    const double stickEdge = multipleRoots_ ? exactFolds().stickEdge : shape_.peakVelocity;
    if (std::fabs(v) <= stickEdge)
        return ContactPhase::Stick;
    return v > 0.0 ? ContactPhase::SlipPositive : ContactPhase::SlipNegative;
}

bool ContactSolver::solveOnBranch(double vStar, ContactPhase branch, double guess, ContactSolution& out) const
{
    const ContactFolds& f = exactFolds();
    if (!f.multipleRoots) {
        out = solve(vStar, branch, guess);
        return out.phase == branch;
    }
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
