#pragma once
// The map lookup, the paper's teacher: step toward the nearest (F_frog, v_b) pair that the map
// classifies Helmholtz at the current stroke position. The map is tabulated in contact force, so at
// stroke position s its cells sit at F_frog = F_N / alpha(s): the contact-force map rescaled.
//
// "Nearest" is measured in control steps: each axis is divided by its rate limit, so the target is
// the Helmholtz pair the rate-limited loop can reach soonest (Euclidean in those units). The paper
// does not say; GridCells (each axis divided by its grid spacing) is the other natural reading and
// is kept for the measurement in docs/maps.md. Training labels always use ControlSteps. Pairs
// outside the string's command box are not candidates. With no candidate the commands are held.

#include <vector>

#include "control/BowController.h"
#include "control/PlayabilityMap.h"

namespace arco {

enum class LookupMetric { ControlSteps, GridCells };

class MapLookupController final : public BowController {
public:
    explicit MapLookupController(const PlayabilityMap& map, LookupMetric metric = LookupMetric::ControlSteps);

    ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) override;

    // The target the lookup would step towards from (frogForce, bowSpeed) at stroke position s;
    // false when no Helmholtz pair lies in the box.
    bool target(double strokePosition, double frogForce, double bowSpeed, const ControlSettings& settings,
                const CommandBox& box, double& targetFrogForce, double& targetBowSpeed) const;

private:
    struct Pair {
        double contactForce;
        double bowSpeed;
    };
    std::vector<Pair> helmholtz_;  // built once; decide() only reads it
    LookupMetric metric_;
    double forceSpacing_, speedSpacing_;  // the map's grid steps, for GridCells
};

// The paper's "inputs frozen" ablation: the wrapped controller sees chosen features pinned at
// nominal values instead of the measured ones.
class FrozenInputsController final : public BowController {
public:
    FrozenInputsController(BowController& inner, std::array<bool, kFeatureCount> frozen, ControlFeatures nominal);
    void reset() override { inner_.reset(); }
    ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) override;

    // The paper's choice: the string-state inputs r, eta, Delta f and Delta A frozen.
    static std::array<bool, kFeatureCount> stringStateInputs();
    // What they are frozen at: ideal Helmholtz motion on target (r = Helmholtz, eta = 1 - beta,
    // Delta f = 0, Delta A = 0); s, F_frog and v_b still pass through.
    static ControlFeatures nominalHelmholtz(double beta);

private:
    BowController& inner_;
    std::array<bool, kFeatureCount> frozen_;
    ControlFeatures nominal_;
};

} // namespace arco
