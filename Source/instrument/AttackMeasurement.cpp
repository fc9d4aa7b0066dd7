#include "instrument/AttackMeasurement.h"

#include <cmath>

#include "physics/BowedString.h"

namespace arco {

AttackOutcome measureAttack(const OpenString& string, const Attack& attack, double bowSpeed, double periodLimit,
                            double stickThresholdRatio)
{
    BowedStringSetup setup;
    setup.geometry.string = string;
    BowedString bowed(setup);
    const double rate = bowed.sampleRate();
    const auto samples = static_cast<long>(periodLimit * (1.0 / string.f0) * rate);

    AttackCriteria criteria;
    criteria.stickThresholdRatio = stickThresholdRatio;
    AttackSlipCounter counter(rate, string.f0, criteria);
    for (long n = 0; n < samples; ++n) {
        const double speed = std::fmin(attack.acceleration * (n / rate), bowSpeed);
        counter.add(speed, bowed.step(attack.contactForce, speed).relativeVelocity);
    }

    const AttackTransient transient = counter.result(periodLimit);
    AttackOutcome out;
    out.attack = attack;
    out.established = transient.established;
    out.slipsBefore = transient.slipsBefore;
    out.periodsToHelmholtz = transient.periodsToHelmholtz;
    return out;
}

} // namespace arco
