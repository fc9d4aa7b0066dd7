#include "control/MapLookupController.h"

#include <cmath>
#include <limits>

#include "physics/BowStroke.h"

namespace arco {

MapLookupController::MapLookupController(const PlayabilityMap& map, LookupMetric metric)
    : metric_(metric),
      forceSpacing_(map.grid.forces > 1 ? (map.grid.forceMax - map.grid.forceMin) / (map.grid.forces - 1) : 1.0),
      speedSpacing_(map.grid.speeds > 1 ? (map.grid.speedMax - map.grid.speedMin) / (map.grid.speeds - 1) : 1.0)
{
    for (int i = 0; i < map.grid.forces; ++i)
        for (int j = 0; j < map.grid.speeds; ++j)
            if (map.at(i, j).regime == Regime::Helmholtz)
                helmholtz_.push_back({map.grid.force(i), map.grid.speed(j)});
}

bool MapLookupController::target(double s, double frogForce, double bowSpeed, const ControlSettings& settings,
                                 const CommandBox& box, double& targetFrogForce, double& targetBowSpeed) const
{
    const double alpha = BowStroke::transmission(settings.alphaTip, s);
    if (!(alpha > 0.0))
        return false;
    const bool steps = metric_ == LookupMetric::ControlSteps;
    const double forceUnit = 1.0 / (steps ? settings.maxFrogForceStep : forceSpacing_);
    const double speedUnit = 1.0 / (steps ? settings.maxBowSpeedStep : speedSpacing_);
    double best = std::numeric_limits<double>::infinity();
    bool found = false;
    for (const Pair& p : helmholtz_) {
        const double frog = p.contactForce / alpha;
        if (frog < box.frogForceMin || frog > box.frogForceMax || p.bowSpeed < box.bowSpeedMin || p.bowSpeed > box.bowSpeedMax)
            continue;
        const double df = (frog - frogForce) * forceUnit;
        const double dv = (p.bowSpeed - bowSpeed) * speedUnit;
        const double d = df * df + dv * dv;
        if (d < best) {
            best = d;
            targetFrogForce = frog;
            targetBowSpeed = p.bowSpeed;
            found = true;
        }
    }
    return found;
}

ControlIncrement MapLookupController::decide(const ControlFeatures&, const ControlContext& c)
{
    double frog = 0.0, speed = 0.0;
    if (!target(c.strokePosition, c.frogForce, c.bowSpeed, *c.settings, c.box, frog, speed))
        return {};
    // The loop clips these to the rate limits.
    return {frog - c.frogForce, speed - c.bowSpeed};
}

FrozenInputsController::FrozenInputsController(BowController& inner, std::array<bool, kFeatureCount> frozen,
                                               ControlFeatures nominal)
    : inner_(inner), frozen_(frozen), nominal_(nominal)
{
}

ControlIncrement FrozenInputsController::decide(const ControlFeatures& features, const ControlContext& context)
{
    ControlFeatures seen = features;
    for (int k = 0; k < kFeatureCount; ++k)
        if (frozen_[k])
            seen[k] = nominal_[k];
    return inner_.decide(seen, context);
}

ControlFeatures FrozenInputsController::nominalHelmholtz(double beta)
{
    ControlFeatures nominal{};
    nominal[kRegimeLabel] = regimeLabel(Regime::Helmholtz);
    nominal[kStick] = 1.0 - beta;
    nominal[kFrequencyError] = 0.0;
    nominal[kAmplitudeError] = 0.0;
    return nominal;
}

std::array<bool, kFeatureCount> FrozenInputsController::stringStateInputs()
{
    std::array<bool, kFeatureCount> f{};
    f[kRegimeLabel] = f[kStick] = f[kFrequencyError] = f[kAmplitudeError] = true;
    return f;
}

} // namespace arco
