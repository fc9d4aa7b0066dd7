#include "physics/BowedStringBatch.h"

#include <bit>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arco {

using namespace lane_math;

namespace {

// ContactSolver::phaseOf reports "stick" for |v| <= peakVelocity when a lane has one root, and the
// solver keeps that velocity private. phaseOf(v) is monotone in v >= 0, and the bit patterns of
// non-negative doubles are ordered like the doubles, so bisecting on the bits finds the exact
// largest double still reported as stick: comparing with it reproduces phaseOf bit for bit.
double oneRootStickEdge(const ContactSolver& solver)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (solver.phaseOf(inf) == ContactPhase::Stick)
        return inf;
    std::uint64_t stick = 0;  // phaseOf(0) is always stick: |0| <= any edge >= 0
    std::uint64_t slip = std::bit_cast<std::uint64_t>(inf);
    while (slip - stick > 1) {
        const std::uint64_t mid = stick + (slip - stick) / 2;
        if (solver.phaseOf(std::bit_cast<double>(mid)) == ContactPhase::Stick)
            stick = mid;
        else
            slip = mid;
    }
    return std::bit_cast<double>(stick);
}

// The same arithmetic as FrictionCurve's constructor, so the constants are the same doubles.
constexpr double kTwoOverPi = 2.0 / std::numbers::pi;

Lanes at(const BowedStringBatch::LaneValues* level, int point) { return load(level[point].data()); }

} // namespace

BowedStringBatch::LaneFriction::LaneFriction(const FrictionCurve& curve)
    : a1(curve.constants().a1 * curve.scale()),
      a2(curve.constants().a2 * curve.scale()),
      invV1(1.0 / curve.constants().v1),
      invV2(1.0 / curve.constants().v2),
      invVEps(1.0 / curve.constants().vEps),
      muC(curve.constants().muC)
{
}

BowedStringBatch::LaneFriction::Values BowedStringBatch::LaneFriction::evaluate(Lanes v) const
{
    // Transcribed from FrictionCurve::evaluateWithCurvature; C++ evaluates a * b * c as (a * b) * c,
    // and the parentheses below spell out exactly that order.
    const Lanes speed = abs(v);
    const Lanes sign = select(lessThan(v, broadcast(0.0)), broadcast(-1.0), broadcast(1.0));
    const Lanes e1 = expNegativeFast(speed * invV1);
    const Lanes e2 = expNegativeFast(speed * invV2);
    const Lanes t1 = a1 * e1, t2 = a2 * e2;
    const Lanes stribeck = t1 + t2 + muC;
    const Lanes stribeckSlope = -(t1 * invV1 + t2 * invV2);
    const Lanes stribeckCurvature = (t1 * invV1) * invV1 + (t2 * invV2) * invV2;
    const Lanes x = v * invVEps;
    const Lanes q = 1.0 / (1.0 + x * x);
    const Lanes shape = kTwoOverPi * atanFast(x);
    const Lanes shapeSlope = (kTwoOverPi * invVEps) * q;
    const Lanes shapeCurvature = (((-2.0 * x) * invVEps) * shapeSlope) * q;
    return {stribeck * shape, stribeckSlope * abs(shape) + stribeck * shapeSlope,
            stribeckCurvature * shape + ((2.0 * sign) * stribeckSlope) * shapeSlope + stribeck * shapeCurvature};
}

BowedStringBatch::BowedStringBatch(const BowedStringSetup& setup)
    : setup_(setup),
      scheme_(makeStringScheme(setup.geometry)),
      solver_(FrictionCurve(setup.friction, setup.frictionScale), setup.solver),
      friction_(solver_.friction()),
      inverseTwoK_(0.5 / scheme_.k),
      peakVelocity_(oneRootStickEdge(solver_))
{
    if (setup.contact != ContactMode::Implicit)
        throw std::invalid_argument("BowedStringBatch supports the implicit contact only");
    if (scheme_.intervals + 1 > kMaxGridPoints)
        throw std::invalid_argument("at most " + std::to_string(kMaxGridPoints) + " grid points");
    setForces({});
    reset();
}

void BowedStringBatch::setForces(const LaneValues& contactForce)
{
    // All checked before any lane changes, so a rejected call leaves the batch as it was.
    for (int j = 0; j < kLanes; ++j)
        if (!(contactForce[j] >= 0.0) || !std::isfinite(contactForce[j]))
            throw std::invalid_argument("contact force of lane " + std::to_string(j) +
                                        " must be finite and >= 0, got " + std::to_string(contactForce[j]));
    multipleRoots_ = 0;
    zeroCoefficient_ = 0;
    for (int j = 0; j < kLanes; ++j) {
        // BowedString::step sets exactly this coefficient every sample; the solver sanitises it the
        // same way (an overflow to infinity becomes 0).
        solver_.setCoefficient(scheme_.aPerNewton * contactForce[j]);
        const ContactFolds& f = solver_.folds();
        a_[j] = solver_.coefficient();
        aMuC_[j] = a_[j] * solver_.friction().constants().muC;
        slopeAtZero_[j] = solver_.slope(0.0);
        stickEdge_[j] = f.stickEdge;
        slipEdge_[j] = f.slipEdge;
        stickLimit_[j] = f.stickLimit;
        slipLimit_[j] = f.slipLimit;
        phaseEdge_[j] = f.multipleRoots ? f.stickEdge : peakVelocity_;
        if (f.multipleRoots)
            multipleRoots_ = static_cast<Mask>(multipleRoots_ | (1u << j));
        if (a_[j] == 0.0)
            zeroCoefficient_ = static_cast<Mask>(zeroCoefficient_ | (1u << j));
    }
}

void BowedStringBatch::reset()
{
    for (Level& level : levels_)
        for (LaneValues& point : level)
            point.fill(0.0);
    stick_ = kAllLanes;
    slipPositive_ = 0;
    lastV_.fill(0.0);
    lastVStar_.fill(0.0);
    lastSlope_.fill(1.0);
    lastCurvature_.fill(0.0);
}

void BowedStringBatch::phaseOf(Lanes v, Mask& stick, Mask& slipPositive) const
{
    stick = lessEqual(abs(v), load(phaseEdge_.data()));
    slipPositive = invert(stick) & greaterThan(v, broadcast(0.0));
}

void BowedStringBatch::currentPhase(Mask& stick, Mask& slipPositive) const
{
    if (setup_.solver.phaseRule == PhaseRule::Branch) {
        stick = stick_;
        slipPositive = slipPositive_;
        return;
    }
    const Lanes lastV = load(lastV_.data());
    stick = lessThan(abs(lastV), broadcast(setup_.solver.stickThreshold));
    slipPositive = invert(stick) & greaterThan(lastV, broadcast(0.0));
}

BowedStringBatch::Bracket BowedStringBatch::chooseBracket(Lanes vStar, Lanes guess, Mask multiple) const
{
    const Lanes zero = broadcast(0.0);
    // One root: F(0) = 0 and F(v) >= v for v >= 0, so it lies between 0 and v*. (Lanes with a = 0
    // take this too; they do not iterate.)
    Bracket r{select(lessThan(vStar, zero), vStar, zero), select(greaterThan(vStar, zero), vStar, zero), guess, 0, 0};
    if (multiple == 0)
        return r;

    // ContactSolver::selectBranch as masks: stick, slip+ and slip- are one-hot per lane.
    Mask nowStick, nowPositive;
    currentPhase(nowStick, nowPositive);
    const Mask nowNegative = invert(nowStick | nowPositive);
    const Lanes slipLimit = load(slipLimit_.data());
    const Mask stickRoot = lessEqual(abs(vStar), load(stickLimit_.data()));
    const Mask positive = greaterThan(vStar, zero);
    const Mask keepPositive = greaterEqual(vStar, slipLimit);
    const Mask keepNegative = lessEqual(vStar, -slipLimit);
    const Mask stick = (nowStick & stickRoot) | (nowPositive & invert(keepPositive) & stickRoot) |
                       (nowNegative & invert(keepNegative) & stickRoot);
    const Mask slipPositive = (nowStick & invert(stickRoot) & positive) | (nowPositive & keepPositive) |
                              (nowNegative & invert(keepNegative) & invert(stickRoot));

    // The branch the guess was on has no root any more: seed from the new branch instead.
    const Mask changed = (stick ^ nowStick) | (slipPositive ^ nowPositive);
    const Lanes reseed = select(stick, vStar / load(slopeAtZero_.data()),
                                vStar - load(aMuC_.data()) * select(positive, broadcast(1.0), broadcast(-1.0)));
    r.guess = select(multiple & changed, reseed, guess);

    const Lanes stickEdge = load(stickEdge_.data()), slipEdge = load(slipEdge_.data());
    const Lanes lo = select(stick, -stickEdge,
                            select(slipPositive, slipEdge, select(lessThan(vStar, -slipEdge), vStar, -slipEdge)));
    const Lanes hi = select(stick, stickEdge,
                            select(slipPositive, select(greaterThan(vStar, slipEdge), vStar, slipEdge), -slipEdge));
    r.lo = select(multiple, lo, r.lo);
    r.hi = select(multiple, hi, r.hi);
    r.stick = stick & multiple;
    r.slipPositive = slipPositive & multiple;
    return r;
}

void BowedStringBatch::step(const LaneValues& bowSpeed, BatchSample& out)
{
    LaneValues* __restrict next = next_;
    const LaneValues* __restrict now = now_;
    const LaneValues* __restrict before = before_;
    const int n = scheme_.intervals;
    const int b = scheme_.bowNode;
    const Lanes cU = broadcast(scheme_.cU), cUn = broadcast(scheme_.cUn);
    const Lanes cP = broadcast(scheme_.cP), cPn = broadcast(scheme_.cPn);
    const Lanes zero = broadcast(0.0);

    // The bow node, as BowedString::step.
    const Lanes free = cU * at(now, b) + cUn * (at(now, b - 1) + at(now, b + 1)) + cP * at(before, b) +
                       cPn * (at(before, b - 1) + at(before, b + 1));
    const Lanes vStar = (free - at(before, b)) * inverseTwoK_ - load(bowSpeed.data());

    // Predictor seed: one Halley step from the previous root with the previous slope and curvature.
    const Lanes lastSlope = load(lastSlope_.data());
    const Lanes dv = (vStar - load(lastVStar_.data())) / lastSlope;
    const Lanes bend = dv * load(lastCurvature_.data()) / (2.0 * lastSlope);
    const Lanes predicted =
        load(lastV_.data()) + select(lessThan(abs(bend), broadcast(0.5)), dv / (1.0 + bend), dv);

    // ContactSolver::solve. v* is sanitised for the solve only, as there.
    const Lanes solveVStar = select(isFinite(vStar), vStar, zero);
    const Mask multiple = multipleRoots_;
    const Bracket bracket = chooseBracket(solveVStar, predicted, multiple);

    // ContactSolver::solveInBracket on every lane with a != 0 at once. All lanes start together, so
    // one counter is every lane's iteration count; a lane stops where the scalar loop would break.
    const ContactSolverSettings& settings = solver_.settings();
    const Lanes a = load(a_.data());
    const Lanes stepTolerance = broadcast(settings.stepTolerance);
    const Lanes newtonTolerance = broadcast(settings.newtonStepTolerance);
    Lanes lo = bracket.lo, hi = bracket.hi;
    const Lanes clamped = select(lessThan(bracket.guess, lo), lo, select(greaterThan(bracket.guess, hi), hi, bracket.guess));
    Lanes v = select(isFinite(bracket.guess), clamped, 0.5 * (lo + hi));
    Lanes slope = broadcast(1.0), curvature = zero;  // ContactSolution's defaults, kept by a = 0 lanes
    Mask active = invert(zeroCoefficient_);
    for (int iteration = 1; active != 0; ++iteration) {
        const LaneFriction::Values fv = friction_.evaluate(v);
        const Lanes g = v + a * fv.phi - solveVStar;
        const Lanes gSlope = 1.0 + a * fv.slope;
        const Lanes gCurvature = a * fv.curvature;
        slope = select(active, gSlope, slope);
        curvature = select(active, gCurvature, curvature);
        const Mask moving = active & invert(equalTo(g, zero));  // g == 0: v is the root as it stands
        const Mask below = lessThan(g, zero);
        lo = select(below, v, lo);
        hi = select(below, hi, v);
        const Lanes slope2 = gSlope * gSlope;
        const Lanes bendTerm = g * gCurvature;
        const Mask halley = lessThan(abs(bendTerm), slope2);
        const Lanes numerator = select(halley, 2.0 * g * gSlope, g);
        const Lanes denominator = select(halley, 2.0 * slope2 - bendTerm, gSlope);
        Lanes candidate = v - numerator / denominator;
        const Mask bisection = invert(greaterThan(gSlope, zero)) |
                               invert(greaterThan(candidate, lo) & lessThan(candidate, hi));
        candidate = select(bisection, 0.5 * (lo + hi), candidate);
        const Lanes stepSize = abs(candidate - v);
        const Mask converged = (bisection & lessEqual(hi - lo, newtonTolerance)) |
                               (invert(bisection) & lessEqual(stepSize, select(halley, stepTolerance, newtonTolerance)));
        v = select(moving, candidate, v);
        active = moving & invert(converged);
        if (iteration >= settings.maxIterations)
            active = 0;  // capped
    }

    const Mask zeroA = zeroCoefficient_;
    const Lanes relativeVelocity = select(zeroA, solveVStar, v);
    Mask byPositionStick, byPositionPositive;
    phaseOf(relativeVelocity, byPositionStick, byPositionPositive);
    stick_ = (multiple & bracket.stick) | (invert(multiple) & byPositionStick);
    slipPositive_ = (multiple & bracket.slipPositive) | (invert(multiple) & byPositionPositive);

    // f = (v_rel - v*) / aPerNewton, with the unsanitised v* as in BowedString::step.
    const Lanes frictionForce = (relativeVelocity - vStar) / scheme_.aPerNewton;
    const Mask slopePositive = greaterThan(slope, zero);
    store(lastSlope_.data(), select(slopePositive, slope, broadcast(1.0)));
    store(lastCurvature_.data(), select(slopePositive, curvature, zero));
    store(lastVStar_.data(), vStar);
    store(lastV_.data(), relativeVelocity);
    const Lanes bowValue = free + scheme_.forceGain * frictionForce;

    for (int l = 1; l < n; ++l)
        store(next[l].data(), cU * at(now, l) + cUn * (at(now, l - 1) + at(now, l + 1)) + cP * at(before, l) +
                                  cPn * (at(before, l - 1) + at(before, l + 1)));
    store(next[b].data(), bowValue);
    store(out.relativeVelocity.data(), relativeVelocity);
    store(out.bowDisplacement.data(), bowValue);
    store(out.bridgeForce.data(), scheme_.tension * at(next, 1) / scheme_.h);
    for (int j = 0; j < kLanes; ++j)
        out.phase[j] = hasLane(stick_, j)          ? ContactPhase::Stick
                       : hasLane(slipPositive_, j) ? ContactPhase::SlipPositive
                                                   : ContactPhase::SlipNegative;

    // Rotate time levels: before <- now <- next.
    LaneValues* recycled = before_;
    before_ = now_;
    now_ = next_;
    next_ = recycled;
}

} // namespace arco
