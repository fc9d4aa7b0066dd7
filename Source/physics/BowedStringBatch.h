#pragma once
// Eight independent bowed strings of one geometry and friction law, advanced in lock-step: each
// lane has its own contact force and bow speed. For parameter sweeps (playability maps, force
// scans), where throughput matters and latency does not.
//
// Each lane is BowedString with ContactMode::Implicit, operation for operation: the same stencil,
// the same predictor seed, branch selection, bracket, Halley/Newton/bisection iteration,
// tolerances and cap, so a lane's outputs are bit-identical to BowedString::step on the same
// inputs (Tests/test_batch.cpp). With AVX-512 the lanes are vectorised: the grid is stored
// [point][lane] and the contact iteration runs until every lane has converged, converged lanes
// frozen by masks. Without AVX-512 the batch simply runs eight BowedStrings.
// Both PhaseRule settings are supported. The explicit contact is not (it exists only to show that
// it fails): the constructor rejects it.
//
// Fixed-size storage (about 200 KB, for the largest grid StringScheme allows): allocate it on the
// heap. No allocation after construction.

#include <array>
#include <optional>

#include "physics/BowedString.h"
#include "physics/LaneMath.h"

namespace arco {

inline constexpr int kBatchLanes = 8;

struct BatchSample {
    std::array<double, kBatchLanes> bridgeForce;       // N
    std::array<double, kBatchLanes> relativeVelocity;  // m/s
    std::array<double, kBatchLanes> bowDisplacement;   // m
    std::array<ContactPhase, kBatchLanes> phase;
};

class BowedStringBatch {
public:
    static constexpr int kLanes = kBatchLanes;
    static constexpr int kMaxGridPoints = BowedString::kMaxGridPoints;
    using LaneValues = std::array<double, kLanes>;

    // Throws std::invalid_argument for an explicit contact, or whatever BowedString would reject.
    explicit BowedStringBatch(const BowedStringSetup& setup);
    // The grid pointers point into the object itself.
    BowedStringBatch(const BowedStringBatch&) = delete;
    BowedStringBatch& operator=(const BowedStringBatch&) = delete;

    const StringScheme& scheme() const { return scheme_; }
    const BowedStringSetup& setup() const { return setup_; }

    // Contact force per lane (N, finite and >= 0; throws std::invalid_argument otherwise). Fold
    // points are recomputed here, not per sample. All lanes start at 0 N.
    void setForces(const LaneValues& contactForce);
    // One sample for all lanes, bow speed per lane (m/s).
    void step(const LaneValues& bowSpeed, BatchSample& out);
    // All lanes back to rest, phase "stick" (as BowedString::reset). Forces are kept.
    void reset();

private:
    BowedStringSetup setup_;
    StringScheme scheme_;

#if ARCO_LANE_MATH_AVX512
    using Lanes = lane_math::Lanes;
    using Mask = lane_math::Mask;

    // FrictionCurve::evaluateWithCurvature for eight velocities (same constants, same operations).
    struct LaneFriction {
        explicit LaneFriction(const FrictionCurve& curve);
        struct Values {
            Lanes phi, slope, curvature;
        };
        Values evaluate(Lanes v) const;
        double a1, a2, invV1, invV2, invVEps, muC;
    };

    // What one sample's contact solve needs to know about each lane's v* before iterating.
    struct Bracket {
        Lanes lo, hi, guess;
        Mask stick, slipPositive;  // the phase the root will be reported in (multiple-root lanes)
    };
    Bracket chooseBracket(Lanes vStar, Lanes guess) const;
    Lanes solveInBrackets(Lanes vStar, Bracket bracket, Lanes& slope, Lanes& curvature) const;
    // The contact phase of v per lane by position (ContactSolver::phaseOf).
    void phaseOf(Lanes v, Mask& stick, Mask& slipPositive) const;
    void currentPhase(Mask& stick, Mask& slipPositive) const;

    ContactSolver solver_;  // setup time only: folds per lane in setForces
    LaneFriction friction_;
    double inverseTwoK_;
    double peakVelocity_;   // where phi peaks: phaseOf's stick edge when a lane has one root

    // Per-lane contact constants, set by setForces.
    alignas(64) LaneValues a_{}, aMuC_{}, slopeAtZero_{};
    alignas(64) LaneValues stickEdge_{}, slipEdge_{}, stickLimit_{}, slipLimit_{}, phaseEdge_{};
    Mask multipleRoots_ = 0, zeroCoefficient_ = lane_math::kAllLanes;

    // Per-lane contact state carried from sample to sample (BowedString's lastV_ ... phase_).
    alignas(64) LaneValues lastV_{}, lastVStar_{}, lastSlope_{}, lastCurvature_{};
    Mask stick_ = lane_math::kAllLanes, slipPositive_ = 0;  // neither bit: slip negative

    // Three time levels of the grid, [point][lane].
    using Level = std::array<LaneValues, kMaxGridPoints>;
    alignas(64) std::array<Level, 3> levels_{};
    LaneValues* next_ = levels_[0].data();
    LaneValues* now_ = levels_[1].data();
    LaneValues* before_ = levels_[2].data();
#else
    std::array<std::optional<BowedString>, kLanes> strings_;
    LaneValues force_{};
#endif
};

} // namespace arco
