#include "learning/DatasetGeneration.h"

#include "util/SplitMix64.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "simulation/Parallel.h"
#include "control/ControlLoop.h"
#include "physics/BowStroke.h"
#include "control/MapFile.h"
#include "control/MapLookupController.h"

namespace arco {

namespace {

using Rng = SplitMix64;

// One independent stream per trajectory, from (seed, index) only: the thread that runs a
// trajectory cannot change what it draws.
Rng trajectoryRng(std::uint64_t seed, std::size_t index)
{
    Rng mix(seed);
    const std::uint64_t base = mix.next();
    Rng stream(base ^ (0xd1b54a32d192ed03ull * (static_cast<std::uint64_t>(index) + 1)));
    return Rng(stream.next());
}

double transmission(const ControlSettings& c, double s) { return BowStroke::transmission(c.alphaTip, s); }

// The map cell nearest a contact force and bow speed (outside the grid: the edge cell).
const MapCell& nearestCell(const PlayabilityMap& map, double contactForce, double bowSpeed)
{
    auto nearestIndex = [](double x, double lo, double hi, int n) {
        if (n <= 1 || !(hi > lo))
            return 0;
        return static_cast<int>(std::clamp(std::round((x - lo) / (hi - lo) * (n - 1)), 0.0, n - 1.0));
    };
    const MapGrid& g = map.grid;
    return map.at(nearestIndex(contactForce, g.forceMin, g.forceMax, g.forces),
                  nearestIndex(bowSpeed, g.speedMin, g.speedMax, g.speeds));
}

BowCommands uniformInBox(const CommandBox& box, Rng& rng)
{
    BowCommands c;
    c.frogForce = rng.uniform(box.frogForceMin, box.frogForceMax);
    c.bowSpeed = rng.uniform(box.bowSpeedMin, box.bowSpeedMax);
    return c;
}

// A Helmholtz cell of the map, uniformly among those whose frog force at stroke position s
// (F_N / alpha(s)) and speed lie inside the box; uniform in the box when there is none at this s.
BowCommands helmholtzStart(const PlayabilityMap& map, const ControlSettings& control, const CommandBox& box, double s,
                           Rng& rng)
{
    const double alpha = transmission(control, s);
    std::vector<BowCommands> candidates;
    for (int i = 0; i < map.grid.forces; ++i)
        for (int j = 0; j < map.grid.speeds; ++j) {
            if (map.at(i, j).regime != Regime::Helmholtz)
                continue;
            const BowCommands c{map.grid.force(i) / alpha, map.grid.speed(j)};
            if (c.frogForce >= box.frogForceMin && c.frogForce <= box.frogForceMax && c.bowSpeed >= box.bowSpeedMin &&
                c.bowSpeed <= box.bowSpeedMax)
                candidates.push_back(c);
        }
    return candidates.empty() ? uniformInBox(box, rng) : candidates[rng.index(candidates.size())];
}

// A uniform point of the box whose nearest map cell (at the contact force it gives at s) is not
// Helmholtz: rejection sampling, with a bound so a map that is Helmholtz everywhere cannot hang.
BowCommands excursionPoint(const PlayabilityMap& map, const ControlSettings& control, const CommandBox& box, double s,
                           Rng& rng)
{
    const double alpha = transmission(control, s);
    BowCommands c = uniformInBox(box, rng);
    for (int attempt = 0; attempt < 1000; ++attempt) {
        if (nearestCell(map, alpha * c.frogForce, c.bowSpeed).regime != Regime::Helmholtz)
            break;
        c = uniformInBox(box, rng);
    }
    return c;
}

// Wraps the teacher: records (features, teacher increment clipped to the rate limits) for every
// decision, and hands the loop that label plus exploration noise.
class RecordingController final : public BowController {
public:
    RecordingController(BowController& teacher, const ControlSettings& control, double noise, Rng& rng,
                        Trajectory& out)
        : teacher_(teacher), control_(control), noise_(noise), rng_(rng), out_(out)
    {
    }

    // The loop calls this when a stroke (re)starts; the excursion restarts the stroke mid-way, and the
    // record must survive that, so only the teacher is reset.
    void reset() override { teacher_.reset(); }

    ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) override
    {
        // The label is what the loop will make of the teacher's answer: a non-finite one held,
        // the rest rate-limited.
        ControlIncrement label = teacher_.decide(features, context);
        if (!std::isfinite(label.frogForce) || !std::isfinite(label.bowSpeed))
            label = {};
        label = limitRate(label, control_);
        if (row_ < out_.features.rows()) {
            for (int k = 0; k < kFeatureCount; ++k)
                out_.features(row_, k) = features[static_cast<std::size_t>(k)];
            out_.increments(row_, 0) = label.frogForce;
            out_.increments(row_, 1) = label.bowSpeed;
            ++row_;
        }
        return {label.frogForce + noise_ * control_.maxFrogForceStep * rng_.uniform(-1.0, 1.0),
                label.bowSpeed + noise_ * control_.maxBowSpeedStep * rng_.uniform(-1.0, 1.0)};
    }

    Eigen::Index recorded() const { return row_; }

private:
    BowController& teacher_;
    const ControlSettings& control_;
    double noise_;
    Rng& rng_;
    Trajectory& out_;
    Eigen::Index row_ = 0;
};

Trajectory runTrajectory(const BowedStringSetup& string, const PlayabilityMap& map, const DatasetSettings& settings,
                         TrajectoryKind kind, Rng rng)
{
    Trajectory t;
    t.kind = kind;
    t.features.resize(settings.steps, kFeatureCount);
    t.increments.resize(settings.steps, 2);

    ControlLoop loop(string, settings.control);
    MapLookupController teacher(map);
    RecordingController recorder(teacher, settings.control, settings.explorationNoise, rng, t);

    const double s0 = rng.uniform(0.0, 0.6);
    const BowCommands start = kind == TrajectoryKind::Recovery ? uniformInBox(loop.box(), rng)
                                                               : helmholtzStart(map, settings.control, loop.box(), s0, rng);
    loop.startStroke(start, recorder, s0, /*resetString=*/true);
    const int excursionStep = settings.steps / 2;
    for (int k = 0; k < settings.steps; ++k) {
        if (kind == TrajectoryKind::BoundaryCrossing && k == excursionStep) {
            // The excursion: step k runs under a point outside the band instead of the commands the
            // last decision produced. The string keeps its state and the stroke its position; from
            // then on the loop follows the teacher again, so the trajectory shows the way back.
            const double s = loop.strokePosition();
            loop.startStroke(excursionPoint(map, settings.control, loop.box(), s, rng), recorder, s,
                             /*resetString=*/false);
        }
        loop.runStep();
    }
    if (recorder.recorded() != settings.steps)
        throw std::logic_error("dataset generation: the loop did not consult the controller once per step");
    return t;
}

void validate(const PlayabilityMap& map, const DatasetSettings& s)
{
    auto fail = [](const std::string& what) { throw std::invalid_argument("dataset settings: " + what); };
    if (s.trajectories < 0)
        fail("trajectories must be >= 0");
    if (s.steps < 1)
        fail("steps must be >= 1");
    if (!(s.trackingShare >= 0.0 && s.boundaryShare >= 0.0 && s.trackingShare + s.boundaryShare <= 1.0 + 1e-12))
        fail("tracking and boundary shares must be >= 0 and sum to at most 1");
    if (!(s.explorationNoise >= 0.0) || !std::isfinite(s.explorationNoise))
        fail("exploration noise must be finite and >= 0");
    if (static_cast<int>(map.cells.size()) != map.grid.cellCount())
        throw std::invalid_argument("teacher map: cell count does not match its grid");
    if (std::none_of(map.cells.begin(), map.cells.end(), [](const MapCell& c) { return c.regime == Regime::Helmholtz; }))
        throw std::invalid_argument("teacher map has no Helmholtz cell: nothing to teach");
}

} // namespace

std::string mapIdentity(const PlayabilityMap& map)
{
    return std::string(1, map.string) + "+" + std::to_string(map.semitones) + "/" + windowConventionName(map.window) +
           "/" + fnv1a64Tag(formatMap(map));
}

TrainingData generateTrainingData(const BowedStringSetup& string, const PlayabilityMap& teacherMap,
                                  const DatasetSettings& settings,
                                  const std::function<void(std::size_t done, std::size_t total)>& progress)
{
    validate(teacherMap, settings);
    TrainingData data;
    data.string = string.geometry.string.name;
    data.seed = settings.seed;
    data.mapIdentity = mapIdentity(teacherMap);

    // Exact counts rather than a draw per trajectory, so a small set still holds every kind; in
    // blocks (tracking first, then boundary crossings, then recoveries): the trainer shuffles.
    const auto total = static_cast<std::size_t>(settings.trajectories);
    const auto tracking = std::min(total, static_cast<std::size_t>(std::lround(settings.trackingShare * settings.trajectories)));
    const auto boundary =
        std::min(total - tracking, static_cast<std::size_t>(std::lround(settings.boundaryShare * settings.trajectories)));
    auto kindOf = [&](std::size_t i) {
        return i < tracking ? TrajectoryKind::Tracking
                            : (i < tracking + boundary ? TrajectoryKind::BoundaryCrossing : TrajectoryKind::Recovery);
    };

    data.trajectories.resize(total);
    std::atomic<std::size_t> done{0};
    parallelFor(
        total,
        [&](std::size_t i) {
            data.trajectories[i] = runTrajectory(string, teacherMap, settings, kindOf(i), trajectoryRng(settings.seed, i));
        },
        settings.threads,
        [&] {
            const std::size_t d = ++done;
            if (progress)
                progress(d, total);
        });
    return data;
}

} // namespace arco
