#pragma once
// A bowed string: the finite-difference scheme of StringScheme driven at the bow node by the
// friction force, resolved implicitly every sample (or, for demonstration only, lagged one step).
// Fixed-size storage and no allocation after construction: step() is safe on an audio thread.

#include <array>
#include <cstdint>
#include <span>

#include "physics/ContactSolver.h"
#include "physics/GridUpdate.h"
#include "physics/StringScheme.h"
#include "physics/StringTouch.h"

namespace arco {

enum class ContactMode : std::uint8_t {
    Implicit,  // the paper's scheme
    Explicit,  // friction from the previous sample's v_rel: kept only to show it never sticks
};

struct BowedStringSetup {
    StringGeometry geometry;
    FrictionConstants friction;
    double frictionScale = 1.0;
    ContactMode contact = ContactMode::Implicit;
    ContactSolverSettings solver;
};

struct StringSample {
    double bridgeForce;       // N, T du/dx at x = 0: the audio output
    double relativeVelocity;  // m/s, v_rel = u_t(x_B) - v_b
    double bowDisplacement;   // m, u at the bow node
    double frictionForce;     // N, f_bow on the string
    ContactPhase phase;
};

// Counters over the life of the string (or since resetCounters): how hard the solve worked.
struct ContactCounters {
    std::uint64_t solves = 0;
    std::uint64_t iterations = 0;
    std::uint64_t bisections = 0;   // solves in which bisection replaced a Newton step
    std::uint64_t capped = 0;       // solves that hit the iteration cap
};

class BowedString {
public:
    static constexpr int kMaxGridPoints = 1024;

    // Locates the friction law's shape (~70 us; see FrictionShape).
    explicit BowedString(const BowedStringSetup& setup = {});
    // From the shape of setup's friction law, located once for every string that shares the law
    // (locateFrictionShape(FrictionCurve(setup.friction, setup.frictionScale))): no search at all.
    // Throws std::invalid_argument if the shape describes another law.
    BowedString(const BowedStringSetup& setup, const FrictionShape& shape);
    // Copies carry the whole state; the time-level pointers are rebased onto the copy's own arrays.
    // (Pointers rather than level indices, which would make the default copy right: indexing costs
    // about 6% per sample on the hot path.)
    BowedString(const BowedString& other);
    BowedString& operator=(const BowedString& other);

    const StringScheme& scheme() const { return scheme_; }
    const BowedStringSetup& setup() const { return setup_; }
    double sampleRate() const { return scheme_.sampleRate; }

    // One sample under contact force F_N (N, >= 0) and bow speed v_b (m/s).
    StringSample step(double contactForce, double bowSpeed)
    {
        double* __restrict next = next_;
        const double* __restrict now = now_;
        const double* __restrict before = before_;
        const int n = scheme_.intervals;
        const int b = scheme_.bowNode;
        const double cU = scheme_.cU, cUn = scheme_.cUn, cP = scheme_.cP, cPn = scheme_.cPn;

        // The bow node first, from scalar loads: the sample-to-sample critical path runs through
        // the contact solve, and keeping it apart from the vector update of the whole grid lets
        // the two overlap (and avoids a store-forwarding stall on the wide loads).
        const double free = cU * now[b] + cUn * (now[b - 1] + now[b + 1]) + cP * before[b] +
                            cPn * (before[b - 1] + before[b + 1]);
        const double vStar = (free - before[b]) * inverseTwoK_ - bowSpeed;
        StringSample out;
        double bowValue;
        if (setup_.contact == ContactMode::Implicit) {
            solver_.setCoefficient(scheme_.aPerNewton * contactForce);
            // Seed: one Halley step from the previous root towards the new v*, free because F' and
            // F'' there are known from the last solve (F(v_prev) = v*_prev). With the bow lifted
            // (a = 0) the solve returns v* and never reads the guess: its three divisions are skipped.
            // The fast solve (ContactSolveMethod::Fast) takes the same step without its divisions:
            // 1/F' was formed after the last solve, off the critical path, and 1/(1 + bend) is
            // 1 - bend to first order (a guess needs no more).
            const bool fast = setup_.solver.method == ContactSolveMethod::Fast;
            double guess = lastV_;
            if (solver_.coefficient() != 0.0) {
                if (fast) {
                    const double dv = (vStar - lastVStar_) * lastInverseSlope_;
                    const double bend = dv * lastBendPerStep_;
                    guess = lastV_ + (std::fabs(bend) < 0.5 ? dv * (1.0 - bend) : dv);
                } else {
                    guess = halleySeed(lastV_, lastVStar_, lastSlope_, lastCurvature_, vStar);
                }
            }
            const ContactSolution sol = solver_.solve(vStar, phaseForSelection(), guess);
            counters_.solves++;
            counters_.iterations += sol.iterations;
            counters_.bisections += sol.bisected;
            counters_.capped += sol.capped;
            // f = -F_N phi(v_rel), and a phi = v* - v_rel at the root, so f = (v_rel - v*) / aPerNewton.
            if (fast)
                out.frictionForce = (sol.relativeVelocity - vStar) * inverseAPerNewton_;
            else
                out.frictionForce = (sol.relativeVelocity - vStar) / scheme_.aPerNewton;
            out.relativeVelocity = sol.relativeVelocity;
            out.phase = sol.phase;
            lastSlope_ = sol.slope > 0.0 ? sol.slope : 1.0;
            lastCurvature_ = sol.slope > 0.0 ? sol.curvature : 0.0;
            if (fast) {
                lastInverseSlope_ = 1.0 / lastSlope_;
                lastBendPerStep_ = 0.5 * lastCurvature_ * lastInverseSlope_;
            }
            lastVStar_ = vStar;
            lastV_ = sol.relativeVelocity;
            phase_ = sol.phase;
            bowValue = free + scheme_.forceGain * out.frictionForce;
        } else {
            out.frictionForce = -contactForce * solver_.friction().phi(laggedV_);
            bowValue = free + scheme_.forceGain * out.frictionForce;
            out.relativeVelocity = (bowValue - before[b]) * inverseTwoK_ - bowSpeed;
            laggedV_ = out.relativeVelocity;
            out.phase = std::fabs(out.relativeVelocity) < solver_.settings().stickThreshold
                            ? ContactPhase::Stick
                            : (out.relativeVelocity > 0 ? ContactPhase::SlipPositive : ContactPhase::SlipNegative);
        }

        gridUpdate_(next, now, before, n, {cU, cUn, cP, cPn});  // the widest vectors the CPU has
        next[b] = bowValue;
        out.bowDisplacement = next[b];
        out.bridgeForce = scheme_.tension * next[1] / scheme_.h;
        // Rotate time levels: before <- now <- next.
        double* recycled = before_;
        before_ = now_;
        now_ = next_;
        next_ = recycled;
        return out;
    }

    // A light finger on the string (StringTouch.h), resolved implicitly on the sample step() has just
    // made; step() itself is untouched. The point must not be the bow node or next to the bridge.
    void applyTouch(const StringTouch& t)
    {
        // After step(): now_ holds u^{n+1} (free of the touch), next_ still holds u^{n-1}.
        double* u = now_;
        const double* old = next_;
        const int j = t.node;
        const double free = t.below * u[j] + t.above * u[j + 1];
        const double before = t.below * old[j] + t.above * old[j + 1];
        const double w2 = t.below * t.below + t.above * t.above;
        const double s = (free + t.c * w2 * before) / (1.0 + t.c * w2);
        const double pull = t.c * (s - before);
        u[j] -= pull * t.below;
        u[j + 1] -= pull * t.above;
    }

    // The hair ribbon's far edge: a second contact one grid node from the bow, resolved after step()
    // as a touch is (a tilted bow's ribbon presses mostly with its bridge-side edge; Pitteroff &
    // Woodhouse, "Mechanics of the contact area between a violin bow and a string", Acustica 84,
    // 1998). The scheme is explicit, so that node's implicit solve is its own: the bow node's
    // equation with its own phase and root. Skipped under a lifted bow.
    struct RibbonEdge {
        ContactSolver solver;
        ContactPhase phase = ContactPhase::Stick;
        // The last root with the slope and curvature of F there: the next solve starts one Halley
        // step from it towards the new v*, as the bow node's does.
        double lastV = 0.0, lastVStar = 0.0, lastSlope = 1.0, lastCurvature = 0.0;
        explicit RibbonEdge(const ContactSolver& bow) : solver(bow.friction(), bow.shape(), bow.settings()) {}
        void reset()
        {
            solver.reset();
            phase = ContactPhase::Stick;
            lastV = lastVStar = lastCurvature = 0.0;
            lastSlope = 1.0;
        }
    };
    void applyRibbonEdge(RibbonEdge& edge, double contactForce, double bowSpeed)
    {
        if (contactForce <= 0.0)
            return;
        // After step(): now_ holds u^{n+1} (free of the edge's force), next_ still holds u^{n-1}.
        double* u = now_;
        const double* old = next_;
        const int j = scheme_.bowNode + 1;
        const double free = u[j];
        const double vStar = (free - old[j]) * inverseTwoK_ - bowSpeed;
        edge.solver.setCoefficient(scheme_.aPerNewton * contactForce);
        const ContactSolution sol =
            edge.solver.solve(vStar, edge.phase, halleySeed(edge.lastV, edge.lastVStar, edge.lastSlope, edge.lastCurvature, vStar));
        u[j] = free + scheme_.forceGain * (sol.relativeVelocity - vStar) / scheme_.aPerNewton;
        edge.phase = sol.phase;
        edge.lastV = sol.relativeVelocity;
        edge.lastVStar = vStar;
        edge.lastSlope = sol.slope > 0.0 ? sol.slope : 1.0;
        edge.lastCurvature = sol.slope > 0.0 ? sol.curvature : 0.0;
    }

    // Back to rest, contact phase "stick" (a bow placed on a string at rest grips it), and the
    // contact's fold history forgotten: a reset string is bit for bit a new one (of the same
    // friction scale).
    void reset();
    // Start from rest at displacement u (size gridPoints, ends ignored): a pluck or a mode shape.
    void setDisplacement(std::span<const double> u);
    // Current displacement u^n over all grid points.
    std::span<const double> displacement() const { return {now_, static_cast<std::size_t>(scheme_.intervals + 1)}; }

    // The "rosin" parameter: cheap and allocation-free (ContactSolver::setFrictionScale), for
    // ramping from the audio thread. Throws std::invalid_argument for a negative or non-finite scale.
    void setFrictionScale(double scale);
    // Moves the bow to the grid node nearest beta L, keeping the string's motion; the contact starts
    // over in the stick phase, as a bow set down on a moving string. Returns false, changing
    // nothing, when beta puts the bow outside (0, 0.5) or on a fixed end. No allocation.
    bool moveBow(double beta);
    ContactPhase phase() const { return phase_; }
    const ContactCounters& counters() const { return counters_; }
    void resetCounters() { counters_ = {}; }
    const ContactSolver& solver() const { return solver_; }

private:
    // One Halley step from the last root v (where F(v) = v*_last, F' = slope, F'' = curvature)
    // towards the new v*: a Newton step when the step bends too far.
    static double halleySeed(double v, double lastVStar, double slope, double curvature, double vStar)
    {
        const double dv = (vStar - lastVStar) / slope;
        const double bend = dv * curvature / (2.0 * slope);
        return v + (std::fabs(bend) < 0.5 ? dv / (1.0 + bend) : dv);
    }

    ContactPhase phaseForSelection() const
    {
        if (setup_.solver.phaseRule == PhaseRule::Branch)
            return phase_;
        if (std::fabs(lastV_) < setup_.solver.stickThreshold)
            return ContactPhase::Stick;
        return lastV_ > 0.0 ? ContactPhase::SlipPositive : ContactPhase::SlipNegative;
    }

    BowedStringSetup setup_;
    StringScheme scheme_;
    ContactSolver solver_;
    double inverseTwoK_;
    double inverseAPerNewton_;  // the fast solve multiplies where the exact one divides
    GridUpdateKernel gridUpdate_ = gridUpdateKernel();  // the same for every string of the process
    std::array<double, kMaxGridPoints> a_{}, b_{}, c_{};
    double* next_ = a_.data();
    double* now_ = b_.data();
    double* before_ = c_.data();
    ContactPhase phase_ = ContactPhase::Stick;
    double lastV_ = 0.0, lastVStar_ = 0.0, lastSlope_ = 1.0, lastCurvature_ = 0.0, laggedV_ = 0.0;
    double lastInverseSlope_ = 1.0, lastBendPerStep_ = 0.0;  // 1/F' and F''/(2F'), for the fast solve's guess
    ContactCounters counters_;
};

} // namespace arco
