#include "simulation/BatchSteadyState.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "simulation/BatchBlocks.h"
#include "physics/BowedStringBatch.h"

namespace arco {

namespace {

constexpr std::size_t kLanes = BowedStringBatch::kLanes;

// One worker's window samples, a row per lane.
struct WindowBuffers {
    WindowBuffers(std::size_t lanes, const std::vector<double>& row) : relativeVelocity(lanes, row), bowDisplacement(lanes, row) {}
    std::vector<std::vector<double>> relativeVelocity;
    std::vector<std::vector<double>> bowDisplacement;
};

void requireSweepBowing(const HeldBowing& bowing, std::size_t index)
{
    const std::string which = "measureSteadyStates: bowing " + std::to_string(index);
    if (bowing.atFrog)
        throw std::invalid_argument(which + " has atFrog = true; only a held contact force is supported");
    if (bowing.onset.kind != BowOnset::Kind::Step)
        throw std::invalid_argument(which + " has a Ramp onset; only a Step onset is supported");
    if (!(bowing.force >= 0.0) || !std::isfinite(bowing.force))
        throw std::invalid_argument(which + ": bow force must be finite and >= 0, got " + std::to_string(bowing.force));
    if (!std::isfinite(bowing.speed))
        throw std::invalid_argument(which + ": bow speed must be finite, got " + std::to_string(bowing.speed));
}

// Renders one block of up to eight bowings from rest and analyses each lane's window, as
// measureSteadyState does for one. Lanes past `count` repeat the block's first bowing (padding)
// and their results are dropped.
void measureBlock(BowedStringBatch& batch, const HeldBowing* bowings, std::size_t count, const SteadyState& shape,
                  const StickTolerance& tolerance, const RegimeThresholds& thresholds,
                  std::vector<std::vector<double>>& relativeVelocity, std::vector<std::vector<double>>& bowDisplacement,
                  SteadyState* results)
{
    BowedStringBatch::LaneValues force{}, speed{};
    for (std::size_t j = 0; j < kLanes; ++j) {
        const HeldBowing& bowing = bowings[j < count ? j : 0];
        force[j] = bowing.force;
        speed[j] = bowing.speed;
    }
    batch.reset();
    batch.setForces(force);
    BatchSample sample;
    for (std::size_t i = 0; i < shape.settleSamples; ++i)
        batch.step(speed, sample);
    for (std::size_t i = 0; i < shape.windowSamples; ++i) {
        batch.step(speed, sample);
        for (std::size_t j = 0; j < count; ++j) {
            relativeVelocity[j][i] = sample.relativeVelocity[j];
            bowDisplacement[j][i] = sample.bowDisplacement[j];
        }
    }
    const StringScheme& scheme = batch.scheme();
    for (std::size_t j = 0; j < count; ++j) {
        SteadyState& result = results[j];
        result = shape;
        result.tolerance = tolerance.at(bowings[j].speed);
        StickSlipInput input;
        input.relativeVelocity = relativeVelocity[j];
        input.bowDisplacement = bowDisplacement[j];
        input.sampleRate = scheme.sampleRate;
        input.nominalF0 = scheme.f0;
        input.tolerance = result.tolerance;
        result.metrics = analyseStickSlip(input, thresholds);
    }
}

} // namespace

std::vector<SteadyState> measureSteadyStates(const BowedStringSetup& setup, const std::vector<HeldBowing>& bowings,
                                             const AnalysisWindow& window, const StickTolerance& tolerance,
                                             const RegimeThresholds& thresholds, unsigned threads,
                                             const std::function<void(std::size_t)>& onDone)
{
    if (setup.contact != ContactMode::Implicit)
        throw std::invalid_argument("measureSteadyStates: the batched engine supports the implicit contact only");
    for (std::size_t i = 0; i < bowings.size(); ++i)
        requireSweepBowing(bowings[i], i);
    // Window lengths as measureSteadyState computes them (and with its checks).
    const StringScheme scheme = makeStringScheme(setup.geometry);
    SteadyState shape;
    shape.settleSamples = window.settleSamples(scheme.sampleRate, scheme.f0);
    shape.windowSamples = window.lengthSamples(scheme.sampleRate, scheme.f0);
    if (shape.windowSamples < 2)
        throw std::invalid_argument("analysis window shorter than two samples");

    std::vector<SteadyState> results(bowings.size());
    forEachBatchBlock(
        bowings.size(), threads,
        [&] {
            auto batch = std::make_unique<BowedStringBatch>(setup);
            auto buffers = std::make_unique<WindowBuffers>(kLanes, std::vector<double>(shape.windowSamples));
            return [&, batch = std::move(batch), buffers = std::move(buffers)](std::size_t first, std::size_t count) {
                measureBlock(*batch, bowings.data() + first, count, shape, tolerance, thresholds, buffers->relativeVelocity,
                             buffers->bowDisplacement, results.data() + first);
            };
        },
        onDone);
    return results;
}

} // namespace arco
