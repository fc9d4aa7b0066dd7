#include "physics/BowedStringBatch.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arco {

namespace {

const BowedStringSetup& requireImplicit(const BowedStringSetup& setup)
{
    if (setup.contact != ContactMode::Implicit)
        throw std::invalid_argument("BowedStringBatch supports the implicit contact only");
    return setup;
}

void requireForces(const BowedStringBatch::LaneValues& force)
{
    for (std::size_t j = 0; j < force.size(); ++j)
        if (!(force[j] >= 0.0) || !std::isfinite(force[j]))
            throw std::invalid_argument("contact force of lane " + std::to_string(j) +
                                        " must be finite and >= 0, got " + std::to_string(force[j]));
}

} // namespace

#if !ARCO_LANE_MATH_AVX512

// Portable: eight scalar strings, which are the reference by definition.

BowedStringBatch::BowedStringBatch(const BowedStringSetup& setup)
    : setup_(requireImplicit(setup)), scheme_(makeStringScheme(setup.geometry))
{
    for (auto& string : strings_)
        string.emplace(setup);
}

void BowedStringBatch::setForces(const LaneValues& contactForce)
{
    requireForces(contactForce);
    force_ = contactForce;
}

void BowedStringBatch::reset()
{
    for (auto& string : strings_)
        string->reset();
}

void BowedStringBatch::step(const LaneValues& bowSpeed, BatchSample& out)
{
    for (std::size_t j = 0; j < kLanes; ++j) {
        const StringSample s = strings_[j]->step(force_[j], bowSpeed[j]);
        out.bridgeForce[j] = s.bridgeForce;
        out.relativeVelocity[j] = s.relativeVelocity;
        out.bowDisplacement[j] = s.bowDisplacement;
        out.phase[j] = s.phase;
    }
}

#else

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

// FrictionCurve's constant, computed the same way.
constexpr double kTwoOverPi = 2.0 / std::numbers::pi;

Lanes at(const BowedStringBatch::LaneValues* level, int point) { return load(level[point].data()); }

// One stencil point, as BowedString writes it: cU u_l + cUn (u_{l-1} + u_{l+1}) + cP w_l +
// cPn (w_{l-1} + w_{l+1}) (u = now, w = before), contracted left to right into three FMAs.
struct Stencil {
    Lanes cU, cUn, cP, cPn;

    Lanes operator()(Lanes uLeft, Lanes u, Lanes uRight, Lanes wLeft, Lanes w, Lanes wRight) const
    {
        return madd(cPn, wLeft + wRight, madd(cP, w, madd(cU, u, cUn * (uLeft + uRight))));
    }
    Lanes at(const BowedStringBatch::LaneValues* now, const BowedStringBatch::LaneValues* before, int l) const
    {
        using ::arco::at;
        return (*this)(at(now, l - 1), at(now, l), at(now, l + 1), at(before, l - 1), at(before, l), at(before, l + 1));
    }
};

} // namespace

// The helpers of step() are forced inline: called, their register-sized arguments would make a
// round trip through the stack on the sample-to-sample critical path.

BowedStringBatch::LaneFriction::LaneFriction(const FrictionCurve& curve)
    : a1(curve.constants().a1 * curve.scale()),
      a2(curve.constants().a2 * curve.scale()),
      invV1(1.0 / curve.constants().v1),
      invV2(1.0 / curve.constants().v2),
      invVEps(1.0 / curve.constants().vEps),
      muC(curve.constants().muC)
{
}

[[gnu::always_inline]] inline BowedStringBatch::LaneFriction::Values
BowedStringBatch::LaneFriction::evaluate(Lanes v) const
{
    // FrictionCurve::evaluateWithCurvature, with GCC's contractions of it made explicit.
    const Lanes speed = abs(v);
    const Lanes twoSign = select(lessThan(v, broadcast(0.0)), broadcast(-2.0), broadcast(2.0));  // 2 * sign
    const Lanes e1 = expNegativeFast(speed * invV1);
    const Lanes e2 = expNegativeFast(speed * invV2);
    const Lanes t1 = a1 * e1, t2 = a2 * e2;
    const Lanes stribeck = t1 + t2 + muC;
    const Lanes t1OverV1 = t1 * invV1, t2OverV2 = t2 * invV2;
    const Lanes stribeckSlope = -(t1OverV1 + t2OverV2);
    const Lanes stribeckCurvature = madd(t1OverV1, invV1, t2OverV2 * invV2);  // contracted
    const Lanes x = v * invVEps;
    const Lanes q = 1.0 / madd(x, x, 1.0);                                     // contracted
    const Lanes shape = kTwoOverPi * atanFast(x);
    const Lanes shapeSlope = (kTwoOverPi * invVEps) * q;
    const Lanes shapeCurvature = (((-2.0 * x) * invVEps) * shapeSlope) * q;
    const Lanes phi = stribeck * shape;
    const Lanes slope = madd(stribeckSlope, abs(shape), stribeck * shapeSlope);  // contracted
    const Lanes curvature = madd(stribeck, shapeCurvature,                     // contracted, twice
                                 madd(stribeckCurvature, shape, (twoSign * stribeckSlope) * shapeSlope));
    return {phi, slope, curvature};
}

BowedStringBatch::BowedStringBatch(const BowedStringSetup& setup)
    : setup_(requireImplicit(setup)),
      scheme_(makeStringScheme(setup.geometry)),
      solver_(FrictionCurve(setup.friction, setup.frictionScale), setup.solver),
      friction_(solver_.friction()),
      inverseTwoK_(0.5 / scheme_.k),
      peakVelocity_(oneRootStickEdge(solver_))
{
    if (scheme_.intervals + 1 > kMaxGridPoints)
        throw std::invalid_argument("at most " + std::to_string(kMaxGridPoints) + " grid points");
    setForces({});
    reset();
}

void BowedStringBatch::setForces(const LaneValues& contactForce)
{
    requireForces(contactForce);  // before any lane changes: a rejected call leaves the batch as it was
    multipleRoots_ = 0;
    zeroCoefficient_ = 0;
    for (std::size_t j = 0; j < kLanes; ++j) {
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

[[gnu::always_inline]] inline void BowedStringBatch::phaseOf(Lanes v, Mask& stick, Mask& slipPositive) const
{
    stick = lessEqual(abs(v), load(phaseEdge_.data()));
    slipPositive = invert(stick) & greaterThan(v, broadcast(0.0));
}

[[gnu::always_inline]] inline void BowedStringBatch::currentPhase(Mask& stick, Mask& slipPositive) const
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

[[gnu::always_inline]] inline BowedStringBatch::Bracket BowedStringBatch::chooseBracket(Lanes vStar, Lanes guess) const
{
    const Lanes zero = broadcast(0.0);
    const Mask multiple = multipleRoots_;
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

    // The branch the guess was on has no root any more: seed from the new branch instead,
    // v* / F'(0) or v* - a mu_c sign(v*). GCC contracts the latter only on the path from stick to
    // slip+ (where, after tail duplication, the product has no other use); elsewhere a mu_c is
    // rounded first.
    const Mask changed = (stick ^ nowStick) | (slipPositive ^ nowPositive);
    const Lanes muC = broadcast(solver_.friction().constants().muC);
    const Lanes slipSeed = select(nowStick & slipPositive, madd(-load(a_.data()), muC, vStar),
                                  vStar - load(aMuC_.data()) * select(positive, broadcast(1.0), broadcast(-1.0)));
    const Lanes reseed = select(stick, vStar / load(slopeAtZero_.data()), slipSeed);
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

[[gnu::always_inline]] inline Lanes BowedStringBatch::solveInBrackets(Lanes vStar, Bracket bracket, Lanes& slope,
                                                                     Lanes& curvature) const
{
    // ContactSolver::solveInBracket on every lane with a != 0 at once. All lanes start together, so
    // one counter is every lane's iteration count; a lane stops where the scalar loop would break
    // and is frozen from then on.
    const ContactSolverSettings& settings = solver_.settings();
    const Lanes zero = broadcast(0.0);
    const Lanes a = load(a_.data());
    const Lanes stepTolerance = broadcast(settings.stepTolerance);
    const Lanes newtonTolerance = broadcast(settings.newtonStepTolerance);
    Lanes lo = bracket.lo, hi = bracket.hi;
    const Lanes guess = bracket.guess;
    const Lanes clamped = select(lessThan(guess, lo), lo, select(greaterThan(guess, hi), hi, guess));
    Lanes v = select(isFinite(guess), clamped, 0.5 * (lo + hi));
    slope = broadcast(1.0);  // ContactSolution's defaults, kept by a = 0 lanes
    curvature = zero;
    Mask active = invert(zeroCoefficient_);
    for (int iteration = 1; active != 0; ++iteration) {
        const LaneFriction::Values fv = friction_.evaluate(v);
        const Lanes g = madd(a, fv.phi, v) - vStar;  // contracted
        const Lanes gSlope = madd(a, fv.slope, 1.0);  // contracted
        const Lanes gCurvature = a * fv.curvature;
        slope = select(active, gSlope, slope);
        curvature = select(active, gCurvature, curvature);
        const Mask moving = active & invert(equalTo(g, zero));  // g == 0: v is the root as it stands
        const Mask below = lessThan(g, zero);
        lo = select(below, v, lo);
        hi = select(below, hi, v);
        const Lanes slope2 = gSlope * gSlope;
        const Lanes bend = g * gCurvature;
        const Mask halley = lessThan(abs(bend), slope2);
        const Lanes numerator = select(halley, (2.0 * g) * gSlope, g);
        const Lanes denominator = select(halley, madd(slope2, 2.0, -bend), gSlope);  // contracted
        Lanes next = v - numerator / denominator;
        const Mask bisection =
            invert(greaterThan(gSlope, zero)) | invert(greaterThan(next, lo) & lessThan(next, hi));
        next = select(bisection, 0.5 * (lo + hi), next);
        const Lanes step = abs(next - v);
        const Mask converged = (bisection & lessEqual(hi - lo, newtonTolerance)) |
                               (invert(bisection) & lessEqual(step, select(halley, stepTolerance, newtonTolerance)));
        v = select(moving, next, v);
        active = moving & invert(converged);
        if (iteration >= settings.maxIterations)
            active = 0;  // capped
    }
    return v;
}

void BowedStringBatch::step(const LaneValues& bowSpeed, BatchSample& out)
{
    LaneValues* __restrict next = next_;
    const LaneValues* __restrict now = now_;
    const LaneValues* __restrict before = before_;
    const int n = scheme_.intervals;
    const int b = scheme_.bowNode;
    const Stencil stencil{broadcast(scheme_.cU), broadcast(scheme_.cUn), broadcast(scheme_.cP), broadcast(scheme_.cPn)};
    const Lanes zero = broadcast(0.0);

    // The bow node and the predictor, as BowedString::step.
    const Lanes free = stencil.at(now, before, b);
    const Lanes vStar = madd(free - at(before, b), broadcast(inverseTwoK_), -load(bowSpeed.data()));  // contracted
    // Seed: one Halley step from the previous root with the previous slope and curvature.
    const Lanes lastSlope = load(lastSlope_.data());
    const Lanes dv = (vStar - load(lastVStar_.data())) / lastSlope;
    const Lanes bend = dv * load(lastCurvature_.data()) / (2.0 * lastSlope);
    const Lanes predicted = load(lastV_.data()) + select(lessThan(abs(bend), broadcast(0.5)), dv / (1.0 + bend), dv);

    // The rest of the grid does not depend on the contact. Issued here, its throughput-bound work
    // overlaps the latency-bound chains of the predictor and the solve instead of waiting for the
    // solve loop's unpredictable exit. Neighbours roll through registers: two loads a point.
    // (next[b] is overwritten below.)
    {
        Lanes uLeft = at(now, 0), u = at(now, 1), wLeft = at(before, 0), w = at(before, 1);
        for (int l = 1; l < n; ++l) {
            const Lanes uRight = at(now, l + 1), wRight = at(before, l + 1);
            store(next[l].data(), stencil(uLeft, u, uRight, wLeft, w, wRight));
            uLeft = u;
            u = uRight;
            wLeft = w;
            w = wRight;
        }
    }

    // ContactSolver::solve. v* is sanitised for the solve only, as there.
    const Lanes solveVStar = select(isFinite(vStar), vStar, zero);
    const Bracket bracket = chooseBracket(solveVStar, predicted);
    Lanes slope, curvature;
    const Lanes root = solveInBrackets(solveVStar, bracket, slope, curvature);
    const Lanes relativeVelocity = select(zeroCoefficient_, solveVStar, root);
    const Mask multiple = multipleRoots_;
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
    const Lanes bowValue = madd(frictionForce, broadcast(scheme_.forceGain), free);  // contracted

    store(next[b].data(), bowValue);
    store(out.relativeVelocity.data(), relativeVelocity);
    store(out.bowDisplacement.data(), bowValue);
    store(out.bridgeForce.data(), scheme_.tension * at(next, 1) / scheme_.h);
    // Stick = 0, SlipPositive = 1, SlipNegative = 2 is 2 - 2 stick - slipPositive: arithmetic, not
    // branches, which would mispredict on every phase change.
    static_assert(static_cast<int>(ContactPhase::Stick) == 0 && static_cast<int>(ContactPhase::SlipPositive) == 1 &&
                  static_cast<int>(ContactPhase::SlipNegative) == 2);
    for (std::size_t j = 0; j < kLanes; ++j)
        out.phase[j] = static_cast<ContactPhase>(2 - 2 * ((stick_ >> j) & 1) - ((slipPositive_ >> j) & 1));

    // Rotate time levels: before <- now <- next.
    LaneValues* recycled = before_;
    before_ = now_;
    now_ = next_;
    next_ = recycled;
}

#endif

} // namespace arco
