#include "simulation/BatchAttack.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/BowedStringBatch.h"
#include "simulation/BatchBlocks.h"

namespace arco {

namespace {

constexpr std::size_t kLanes = BowedStringBatch::kLanes;

void requireRamp(const AttackRamp& ramp, std::size_t index)
{
    const auto fail = [index](const std::string& what, double value) {
        throw std::invalid_argument("measureAttacks: ramp " + std::to_string(index) + ": " + what + ", got " +
                                    std::to_string(value));
    };
    if (!(ramp.contactForce >= 0.0) || !std::isfinite(ramp.contactForce))
        fail("contact force must be finite and >= 0", ramp.contactForce);
    if (!(ramp.acceleration >= 0.0) || !std::isfinite(ramp.acceleration))
        fail("acceleration must be finite and >= 0", ramp.acceleration);
    if (!(ramp.maxSpeed > 0.0))
        fail("maximum bow speed must be > 0", ramp.maxSpeed);
}

// Renders one block of up to eight ramps from rest, each lane feeding its own counter. Lanes past
// `count` repeat the block's first ramp (padding) and are not counted.
void measureBlock(BowedStringBatch& batch, const AttackRamp* ramps, std::size_t count, long samples,
                  double periods, std::vector<AttackSlipCounter>& counters, AttackTransient* results)
{
    BowedStringBatch::LaneValues force{}, speed{};
    for (std::size_t j = 0; j < kLanes; ++j)
        force[j] = ramps[j < count ? j : 0].contactForce;
    batch.reset();
    batch.setForces(force);
    for (AttackSlipCounter& counter : counters)
        counter.reset();
    const double rate = batch.scheme().sampleRate;
    BatchSample sample;
    for (long n = 0; n < samples; ++n) {
        const double t = n / rate;
        for (std::size_t j = 0; j < kLanes; ++j) {
            const AttackRamp& ramp = ramps[j < count ? j : 0];
            speed[j] = std::fmin(ramp.acceleration * t, ramp.maxSpeed);
        }
        batch.step(speed, sample);
        for (std::size_t j = 0; j < count; ++j)
            counters[j].add(speed[j], sample.relativeVelocity[j]);
    }
    for (std::size_t j = 0; j < count; ++j)
        results[j] = counters[j].result(periods);
}

} // namespace

std::vector<AttackTransient> measureAttacks(const BowedStringSetup& setup, const std::vector<AttackRamp>& ramps,
                                            double periods, const AttackCriteria& criteria, unsigned threads,
                                            const std::function<void(std::size_t)>& onDone)
{
    if (setup.contact != ContactMode::Implicit)
        throw std::invalid_argument("measureAttacks: the batched engine supports the implicit contact only");
    if (!(periods > 0.0) || !std::isfinite(periods))
        throw std::invalid_argument("measureAttacks: periods must be finite and > 0, got " + std::to_string(periods));
    for (std::size_t i = 0; i < ramps.size(); ++i)
        requireRamp(ramps[i], i);
    const StringScheme scheme = makeStringScheme(setup.geometry);
    checkAttackCriteria(criteria, scheme.sampleRate, scheme.f0);
    // The sample count as the instrument's measureAttack computes it.
    const auto samples = static_cast<long>(periods * (1.0 / scheme.f0) * scheme.sampleRate);

    std::vector<AttackTransient> results(ramps.size());
    forEachBatchBlock(
        ramps.size(), threads,
        [&] {
            auto batch = std::make_unique<BowedStringBatch>(setup);
            auto counters = std::make_unique<std::vector<AttackSlipCounter>>(
                kLanes, AttackSlipCounter(scheme.sampleRate, scheme.f0, criteria));
            return [&, batch = std::move(batch), counters = std::move(counters)](std::size_t first, std::size_t count) {
                measureBlock(*batch, ramps.data() + first, count, samples, periods, *counters, results.data() + first);
            };
        },
        onDone);
    return results;
}

} // namespace arco
