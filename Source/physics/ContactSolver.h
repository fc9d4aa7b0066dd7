#pragma once
// The implicit bow-string contact (paper eq. "implicit"): each sample, find v_rel with
//     v_rel + a * phi(v_rel) = v*
// where v* is the relative velocity the bow point would reach with no bow force and
// a = Gamma k F_N / (2 rho A h). When a*phi' < -1 somewhere the left side folds over and up to three
// roots exist (Friedlander's ambiguity). Following McIntyre, Schumacher & Woodhouse the root kept is
// the one that continues the current phase (stick or slip); the intermediate root is never taken.
//
// Every solve is a Newton iteration confined to a bracket on one monotone branch, with bisection
// whenever a Newton step would leave it, and a hard iteration cap: the result is always a finite
// point of the bracket, whatever the inputs. No allocation, no I/O: safe on the audio thread.

#include <array>
#include <cmath>
#include <cstdint>

#include "physics/FrictionCurve.h"
#include "physics/FrictionShape.h"
#include "physics/FrictionTable.h"

namespace arco {

enum class ContactPhase : std::uint8_t { Stick = 0, SlipPositive = 1, SlipNegative = 2 };

// What "the current phase" means when choosing among roots.
enum class PhaseRule : std::uint8_t {
    Branch,     // the branch the previous root lies on (stick branch = between the two folds)
    Tolerance,  // |previous v_rel| below a velocity threshold counts as sticking
};

// How the root on the chosen branch is found. The branch choice and the bracket are the same in
// both (the exactly located folds, or the fold table's bounds inside them).
enum class ContactSolveMethod : std::uint8_t {
    Exact,  // the paper's: the friction curve itself, iterated to rounding. Every experiment uses it.
    Fast,   // the instrument's: the tabulated curve (FrictionTable) and a looser step tolerance, so
            // that the warm start's first step usually ends the solve (docs/performance.md gives its error)
};

struct ContactSolverSettings {
    int maxIterations = 64;          // hard cap; bisection halves a 20 m/s bracket to 1e-18 in 64 steps
    double stepTolerance = 1e-8;     // m/s. Halley's method converges cubically: after a step s the
                                     // error is ~K s^3 with K ~ 1/v_eps^2 = 2.5e7 m^-2 s^2 on the stick
                                     // branch, so s = 1e-8 leaves ~2.5e-17 m/s, below the rounding of
                                     // v* itself. Newton steps (taken near folds) must be smaller still:
    double newtonStepTolerance = 1e-12;  // m/s; quadratic error ~ |F''/2F'| s^2
    PhaseRule phaseRule = PhaseRule::Branch;
    double stickThreshold = 1e-3;    // m/s, used by PhaseRule::Tolerance
    ContactSolveMethod method = ContactSolveMethod::Exact;
    // ContactSolveMethod::Fast: a Halley step below this ends the solve (its error is ~K s^3, K as
    // above: 2.5e-8 m/s; the warm start's first step is below it in ~80 % of the instrument's
    // solves), and a Newton step below fastNewtonStepTolerance.
    double fastStepTolerance = 1e-5;         // m/s
    double fastNewtonStepTolerance = 1e-10;  // m/s
};

// The folds of F(v) = v + a phi(v) on v > 0 (mirror images on v < 0). Between -stickEdge and
// stickEdge lies the stick branch; beyond slipEdge the slip branch. Only when multipleRoots is true.
struct ContactFolds {
    bool multipleRoots = false;
    double stickEdge = 0.0;   // v_M: local maximum of F
    double slipEdge = 0.0;    // v_m: local minimum of F
    double stickLimit = 0.0;  // F(v_M): largest |v*| a stick root exists for
    double slipLimit = 0.0;   // F(v_m): smallest v* a positive slip root exists for
};

struct ContactSolution {
    double relativeVelocity = 0.0;
    double phi = 0.0;             // friction coefficient at the root, (v* - v_rel) / a
    ContactPhase phase = ContactPhase::Stick;
    double slope = 1.0;           // F'(v) = 1 + a phi' at the last point evaluated (seeds the next guess)
    double curvature = 0.0;       // F''(v) = a phi'' at the same point
    std::uint8_t iterations = 0;
    bool bisected = false;        // the Newton step left the bracket at least once
    bool capped = false;          // the iteration cap was reached
};

class ContactSolver {
public:
    // Locates the friction curve's shape (setup time, ~70 us).
    explicit ContactSolver(const FrictionCurve& friction, const ContactSolverSettings& settings = {});
    // From a shape located before (cheap). Throws std::invalid_argument unless shape.describes(friction).
    ContactSolver(const FrictionCurve& friction, const FrictionShape& shape, const ContactSolverSettings& settings = {});

    // a = Gamma k F_N / (2 rho A h), >= 0. Cheap enough to call every sample: the folds are not
    // located here. A table of phi and phi' over the falling part (FoldTable, built once per
    // friction scale) brackets each fold between two grid points, and the bounds that follow from
    // F's concavity (stick side) and convexity (slip side) settle the branch choice and the solve's
    // bracket for almost every v*. Only when v* falls between the bounds, or a Newton step between
    // a grid point and the fold, is the fold itself located, by the cold bracketed Newton search,
    // from a alone. So every result is the one the exactly located folds would give, bit for bit,
    // and depends on a alone, never on the path a took or on which samples needed the folds.
    void setCoefficient(double a);
    // The "rosin" parameter: a new friction scale, the shape updated from the old one (bounded
    // Newton, no allocation; see updateFrictionShape); the folds and their table follow on demand. Throws std::invalid_argument, with
    // nothing changed, for a scale FrictionCurve rejects.
    void setFrictionScale(double scale);
    // As constructed (a = 0, no fold history); the friction curve and its shape are kept.
    void reset();
    double coefficient() const { return a_; }
    // The folds at the current coefficient, located now if no solve has needed them yet.
    const ContactFolds& folds() const { return exactFolds(); }
    const FrictionCurve& friction() const { return friction_; }
    const FrictionShape& shape() const { return shape_; }
    const ContactSolverSettings& settings() const { return settings_; }

    // The phase a root belongs to (for PhaseRule::Branch) at the current coefficient.
    ContactPhase phaseOf(double relativeVelocity) const;

    // Solve for v_rel given v* and the phase the contact is in now. `guess` seeds the iteration; the
    // previous sample's root carried along its local curvature is a good one. Inline: this is the
    // per-sample hot path. ContactSolveMethod::Fast evaluates the tabulated curve instead of the
    // exact one and stops at the fast tolerances; the branch and the bracket are the same.
    ContactSolution solve(double vStar, ContactPhase currentPhase, double guess) const
    {
        if (frictionTable_)
            return solveWith(TabulatedFriction{*frictionTable_, friction_},
                             {settings_.fastStepTolerance, settings_.fastNewtonStepTolerance}, vStar, currentPhase, guess);
        return solveWith(ExactFriction{friction_}, {settings_.stepTolerance, settings_.newtonStepTolerance}, vStar,
                         currentPhase, guess);
    }

    // Which branch continues `current` for this v* (McIntyre-Schumacher-Woodhouse): the current
    // branch while it has a root, else the branch that has one. Requires folds().multipleRoots.
    ContactPhase selectBranch(double vStar, ContactPhase current) const
    {
        exactFolds();
        return selectBranchWithin(bounds_, vStar, current);
    }

    // Halley's method (cubic convergence; phi'' costs no extra transcendental call) confined to
    // [lo, hi] on one monotone branch. Invariant: g(lo) <= 0 <= g(hi), g(v) = v + a phi(v) - v*.
    // A step that would leave the bracket falls back to Newton, then to bisection. Always returns
    // a finite point of the bracket. With the exact friction curve and tolerances, whatever the method.
    ContactSolution solveInBracket(double vStar, double lo, double hi, double guess) const
    {
        return iterateInBracket(ExactFriction{friction_}, {settings_.stepTolerance, settings_.newtonStepTolerance},
                                vStar, Bracket{lo, hi, false, false}, guess, [](Bracket&) {});
    }

    // The root on one named branch, or false when that branch has none (used by tests).
    bool solveOnBranch(double vStar, ContactPhase branch, double guess, ContactSolution& out) const;

    // F'(v) = 1 + a phi'(v).
    double slope(double v) const { return 1.0 + a_ * friction_.evaluate(v).slope; }

private:
    struct ExactFriction {
        const FrictionCurve& curve;
        FrictionValueWithCurvature operator()(double v) const { return curve.evaluateWithCurvature(v); }
    };
    struct TabulatedFriction {
        const FrictionTable& table;
        const FrictionCurve& curve;
        FrictionValueWithCurvature operator()(double v) const { return table.evaluate(v, curve); }
    };
    struct Tolerances {
        double step;        // a Halley step below this ends the iteration
        double newtonStep;  // a Newton step or a bisected bracket below this
    };

    template <class Friction>
    ContactSolution solveWith(const Friction& friction, Tolerances tolerances, double vStar, ContactPhase currentPhase,
                              double guess) const
    {
        if (!std::isfinite(vStar))
            vStar = 0.0;  // cannot happen from a finite string state; keeps the output finite regardless
        if (a_ == 0.0) {
            ContactSolution s;
            s.relativeVelocity = vStar;
            s.phase = phaseOf(vStar);
            return s;
        }
        if (!multipleRoots_) {
            // F(0) = 0 and F(v) >= v for v >= 0, so the root lies between 0 and v*.
            ContactSolution s = iterateInBracket(friction, tolerances, vStar,
                                                 Bracket{vStar < 0.0 ? vStar : 0.0, vStar > 0.0 ? vStar : 0.0, false, false},
                                                 guess, [](Bracket&) {});
            s.phase = phaseOf(s.relativeVelocity);
            return s;
        }
        const FoldBounds& b = bounds();
        const ContactPhase phase = selectBranchWithin(b, vStar, currentPhase);
        if (phase != currentPhase) {
            // The branch the guess was on has no root any more: seed from the new branch instead.
            guess = phase == ContactPhase::Stick ? vStar / slope(0.0)
                                                 : vStar - a_ * friction_.constants().muC * (vStar > 0.0 ? 1.0 : -1.0);
        }
        // The bracket's ends that are folds start at the grid point on the branch's side of the
        // fold (inside the exact bracket) and become the fold itself only if the iteration asks.
        const bool pending = !foldsExact_;
        Bracket bracket;
        if (phase == ContactPhase::Stick) {
            bracket = {-b.stickInner, b.stickInner, pending, pending};
        } else if (phase == ContactPhase::SlipPositive) {
            const bool hiIsV = vStar > b.slipInner;
            bracket = {b.slipInner, hiIsV ? vStar : b.slipInner, pending, pending && !hiIsV};
        } else {
            const bool loIsV = vStar < -b.slipInner;
            bracket = {loIsV ? vStar : -b.slipInner, -b.slipInner, pending && !loIsV, pending};
        }
        ContactSolution s = iterateInBracket(friction, tolerances, vStar, bracket, guess, [this, phase, vStar](Bracket& r) {
            const ContactFolds& f = foldOf(phase);
            double lo, hi;
            exactBracket(f, phase, vStar, lo, hi);
            r.lo = r.loIsFold ? lo : r.lo;
            r.hi = r.hiIsFold ? hi : r.hi;
            r.loIsFold = r.hiIsFold = false;
        });
        s.phase = phase;
        return s;
    }

    // A bracket whose ends may still stand in for a fold: then the end is a grid point on the
    // branch's side of it, and resolve() replaces it with the fold itself.
    struct Bracket {
        double lo, hi;
        bool loIsFold, hiIsFold;
    };

    // Where the folds lie, as far as the table tells without locating them: each edge's grid point
    // on its branch's side, and bounds on each limit (widened by far more than rounding). Once the
    // folds are located, the exact values with both bounds equal.
    struct FoldBounds {
        double stickInner = 0.0;       // <= stickEdge
        double stickLimitLow = 0.0;    // <= stickLimit
        double stickLimitHigh = 0.0;   // >= stickLimit
        double slipInner = 0.0;        // >= slipEdge
        double slipLimitLow = 0.0;     // <= slipLimit
        double slipLimitHigh = 0.0;    // >= slipLimit
    };

    // phi and phi' on a grid over each fold's range: from the peak to the steepest point (where the
    // stick fold lies, F concave) and geometrically from there towards the shape's search end, up
    // to the first point where phi' >= 0 (the slip fold lies below it, F convex there). Built once
    // per friction law, on the first solves that can use it.
    struct FoldTable {
        static constexpr int kPoints = 65;  // 2^6 intervals
        bool built = false;
        bool usable = false;  // phi' strictly monotone and phi'' of one sign on each side
        int slipPoints = 0;
        std::array<double, kPoints> stickV{}, stickPhi{}, stickSlope{};
        std::array<double, kPoints> slipV{}, slipPhi{}, slipSlope{};
    };

    // Which branch continues `current` for this v*, deciding from the bounds where they suffice.
    ContactPhase selectBranchWithin(const FoldBounds& b, double vStar, ContactPhase current) const
    {
        const auto stickRoot = [&] {
            const double x = std::fabs(vStar);
            if (x <= b.stickLimitLow)
                return true;
            if (x > b.stickLimitHigh)
                return false;
            return x <= foldOf(ContactPhase::Stick).stickLimit;
        };
        const auto slipRoot = [&](double x) {  // x = v* on the positive slip branch, -v* on the negative
            if (x >= b.slipLimitHigh)
                return true;
            if (x < b.slipLimitLow)
                return false;
            return x >= foldOf(ContactPhase::SlipPositive).slipLimit;
        };
        switch (current) {
        case ContactPhase::Stick:
            return stickRoot() ? ContactPhase::Stick : (vStar > 0.0 ? ContactPhase::SlipPositive : ContactPhase::SlipNegative);
        case ContactPhase::SlipPositive:
            return slipRoot(vStar) ? ContactPhase::SlipPositive
                                   : (stickRoot() ? ContactPhase::Stick : ContactPhase::SlipNegative);
        default:
            return slipRoot(-vStar) ? ContactPhase::SlipNegative
                                    : (stickRoot() ? ContactPhase::Stick : ContactPhase::SlipPositive);
        }
    }

    // The bracket of a branch's root with the folds located.
    static void exactBracket(const ContactFolds& f, ContactPhase phase, double vStar, double& lo, double& hi)
    {
        if (phase == ContactPhase::Stick) {
            lo = -f.stickEdge;
            hi = f.stickEdge;
        } else if (phase == ContactPhase::SlipPositive) {
            lo = f.slipEdge;
            hi = vStar > f.slipEdge ? vStar : f.slipEdge;
        } else {
            lo = vStar < -f.slipEdge ? vStar : -f.slipEdge;
            hi = -f.slipEdge;
        }
    }

    // Halley's method (cubic convergence; phi'' costs no extra transcendental call) confined to
    // [lo, hi] on one monotone branch. Invariant: g(lo) <= 0 <= g(hi), g(v) = v + a phi(v) - v*.
    // A step that would leave the bracket falls back to Newton, then to bisection. Always returns
    // a finite point of the bracket. An end that stands in for a fold is inside the exact bracket,
    // so a point inside it is inside the exact one; only a guess or a step outside it, or a
    // bisection, needs the fold, and then resolve(bracket) puts it in: every iterate is the one the
    // exact bracket gives.
    template <class Friction, class Resolve>
    ContactSolution iterateInBracket(const Friction& friction, Tolerances tolerances, double vStar, Bracket b,
                                     double guess, Resolve&& resolve) const
    {
        ContactSolution s;
        if (!(std::isfinite(guess) && guess >= b.lo && guess <= b.hi) && (b.loIsFold || b.hiIsFold))
            resolve(b);
        double lo = b.lo, hi = b.hi;
        // (Ternaries, not std::fmin/fmax: without fast-math those are library calls.)
        // (Midpoints halve first: lo + hi overflows for |v*| near the largest double.)
        double v = std::isfinite(guess) ? (guess < lo ? lo : (guess > hi ? hi : guess)) : 0.5 * lo + 0.5 * hi;
        bool loIsFold = b.loIsFold, hiIsFold = b.hiIsFold;
        int iteration = 0;
        for (;;) {
            ++iteration;
            const FrictionValueWithCurvature fv = friction(v);
            const double g = v + a_ * fv.phi - vStar;
            const double gSlope = 1.0 + a_ * fv.slope;
            const double gCurvature = a_ * fv.curvature;
            s.slope = gSlope;
            s.curvature = gCurvature;
            if (g == 0.0)
                break;
            // Which side of the root v lies on is a coin flip from sample to sample: select, don't branch.
            const bool below = g < 0.0;
            lo = below ? v : lo;
            hi = below ? hi : v;
            loIsFold = below ? false : loIsFold;
            hiIsFold = below ? hiIsFold : false;
            // Halley: v - 2 g g' / (2 g'^2 - g g''), one division. Take it only while the curvature
            // term is modest (|g g''| < g'^2): near a fold g' -> 0 and the Halley step shrinks towards
            // zero, which would read as convergence; there the Newton step overshoots the bracket
            // and bisection takes over.
            const double slope2 = gSlope * gSlope;
            const double bend = g * gCurvature;
            const bool halley = std::fabs(bend) < slope2;
            const double numerator = halley ? 2.0 * g * gSlope : g;
            const double denominator = halley ? 2.0 * slope2 - bend : gSlope;
            double next = v - numerator / denominator;
            bool bisection = false;
            if (!(gSlope > 0.0) || !(next > lo && next < hi)) [[unlikely]] {
                if (loIsFold || hiIsFold) {
                    Bracket r{lo, hi, loIsFold, hiIsFold};
                    resolve(r);
                    lo = r.lo;
                    hi = r.hi;
                    loIsFold = hiIsFold = false;
                }
                if (!(gSlope > 0.0) || !(next > lo && next < hi)) {
                    next = 0.5 * lo + 0.5 * hi;
                    s.bisected = bisection = true;
                }
            }
            const double step = std::fabs(next - v);
            const bool converged = bisection ? hi - lo <= tolerances.newtonStep
                                             : step <= (halley ? tolerances.step : tolerances.newtonStep);
            v = next;
            if (converged)
                break;
            if (iteration >= settings_.maxIterations) {
                s.capped = true;
                break;
            }
        }
        s.relativeVelocity = v;
        s.phi = (vStar - v) / a_;
        s.iterations = static_cast<std::uint8_t>(iteration);
        return s;
    }

    // The bounds at the current coefficient (from the table, or the located folds).
    const FoldBounds& bounds() const
    {
        if (!boundsReady_)
            prepareBounds();
        return bounds_;
    }
    void prepareBounds() const;
    bool boundsOver(double low, double high, FoldBounds& out) const;
    // Locates the folds at the current coefficient from a alone (cold bracketed Newton), once.
    const ContactFolds& exactFolds() const
    {
        if (!foldsExact_)
            locateFolds();
        return folds_;
    }
    void locateFolds() const;
    // The fold on a branch's side at the current coefficient (multipleRoots_ only): its edge and
    // limit in folds_, the other fold's fields left as they are. (Both slip branches share one.)
    const ContactFolds& foldOf(ContactPhase branch) const
    {
        if (branch == ContactPhase::Stick ? !stickLocated_ : !slipLocated_)
            branch == ContactPhase::Stick ? locateStickFold() : locateSlipFold();
        return folds_;
    }
    void locateStickFold() const;
    void locateSlipFold() const;
    double locateFold(double lo, double hi, bool rising, double& limit) const;
    void buildTable() const;
    void forgetFolds();

    FrictionCurve friction_;
    ContactSolverSettings settings_;
    FrictionShape shape_;
    std::shared_ptr<const FrictionTable> frictionTable_;  // ContactSolveMethod::Fast only
    double a_ = -1.0;
    bool multipleRoots_ = false;
    // Located on demand (const solves may need them): caches of values that depend on the friction
    // law and a alone. So a solver is not to be shared between threads, const or not.
    mutable bool foldsExact_ = false, boundsReady_ = false;
    mutable bool stickLocated_ = false, slipLocated_ = false;  // each fold, located alone (foldsExact_: both)
    mutable ContactFolds folds_;
    mutable FoldBounds bounds_;
    // Bounds from the table that hold for every a in [rangeLow_, rangeHigh_] (empty when low > high).
    mutable FoldBounds rangeBounds_;
    mutable double rangeLow_ = 1.0, rangeHigh_ = -1.0;
    static constexpr double kBoundsRange = 1e-3;  // relative half-width of that range
    mutable FoldTable table_;
    mutable int stickIndex_ = 0, slipIndex_ = 0;  // where the last bounds were found: the next search starts there
    mutable int tableRequests_ = 0;               // coefficients that asked for bounds under this friction law
    static constexpr int kTableAfter = 2;
};

} // namespace arco
