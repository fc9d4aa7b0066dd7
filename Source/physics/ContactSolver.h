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

#include <cstdint>

#include "physics/FrictionCurve.h"

namespace arco {

enum class ContactPhase : std::uint8_t { Stick = 0, SlipPositive = 1, SlipNegative = 2 };

// What "the current phase" means when choosing among roots.
enum class PhaseRule : std::uint8_t {
    Branch,     // the branch the previous root lies on (stick branch = between the two folds)
    Tolerance,  // |previous v_rel| below a velocity threshold counts as sticking
};

struct ContactSolverSettings {
    int maxIterations = 64;          // hard cap; bisection halves a 20 m/s bracket to 1e-18 in 64 steps
    double stepTolerance = 1e-10;    // m/s; Halley's method converges cubically, so once a step is
                                     // this small the remaining error is far below rounding
    PhaseRule phaseRule = PhaseRule::Branch;
    double stickThreshold = 1e-3;    // m/s, used by PhaseRule::Tolerance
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
    std::uint8_t iterations = 0;
    bool bisected = false;        // the Newton step left the bracket at least once
    bool capped = false;          // the iteration cap was reached
};

class ContactSolver {
public:
    explicit ContactSolver(const FrictionCurve& friction, const ContactSolverSettings& settings = {});

    // a = Gamma k F_N / (2 rho A h), >= 0. Folds are recomputed only when a changes.
    void setCoefficient(double a);
    double coefficient() const { return a_; }
    const ContactFolds& folds() const { return folds_; }
    const FrictionCurve& friction() const { return friction_; }
    const ContactSolverSettings& settings() const { return settings_; }

    // The phase a root belongs to (for PhaseRule::Branch) at the current coefficient.
    ContactPhase phaseOf(double relativeVelocity) const;

    // Solve for v_rel given v* and the phase the contact is in now. `guess` seeds Newton; the
    // previous sample's root extrapolated along its tangent is a good one.
    ContactSolution solve(double vStar, ContactPhase currentPhase, double guess) const;

    // The root on one named branch, or false when that branch has none (used by tests).
    bool solveOnBranch(double vStar, ContactPhase branch, double guess, ContactSolution& out) const;

    // F'(v) = 1 + a phi'(v).
    double slope(double v) const { return 1.0 + a_ * friction_.evaluate(v).slope; }

private:
    void locateShapePoints();
    void locateFolds();
    ContactSolution newtonInBracket(double vStar, double lo, double hi, double guess) const;

    FrictionCurve friction_;
    ContactSolverSettings settings_;
    double a_ = -1.0;
    ContactFolds folds_;
    // Shape of phi on v > 0, independent of a: where phi peaks and where it falls fastest.
    bool hasFallingPart_ = false;
    double peakVelocity_ = 0.0;     // phi' = 0
    double steepestVelocity_ = 0.0; // phi'' = 0 past the peak; phi' is smallest here
    double steepestSlope_ = 0.0;    // phi'(steepestVelocity_) < 0
};

} // namespace arco
