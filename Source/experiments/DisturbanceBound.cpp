#include "experiments/DisturbanceBound.h"

#include <algorithm>
#include <string>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "control/Episode.h"
#include "control/MapLookupController.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

namespace {

// Until the search starts the lookup decides; from then on each copy of the loop is told its
// increment. Worker threads set their own, so copies expanded in parallel never share one.
thread_local bool tScripted = false;
thread_local ControlIncrement tIncrement;

class SwitchableController final : public BowController {
public:
    explicit SwitchableController(BowController& lookup) : lookup_(lookup) {}
    ControlIncrement decide(const ControlFeatures& f, const ControlContext& c) override
    {
        return tScripted ? tIncrement : lookup_.decide(f, c);
    }

private:
    BowController& lookup_;
};

struct Node {
    ControlLoop loop;
    int nonHelmholtz = 0;
};

} // namespace

DisturbanceBound searchDisturbanceBound(const PlayabilityMap& map, int stringIndex, EpisodeStart start, int depth,
                                        unsigned threads)
{
    DisturbanceBound b;
    b.start = start;
    b.string = kOpenStrings[static_cast<std::size_t>(stringIndex)].name;
    b.depth = depth;
    BowedStringSetup setup;
    setup.geometry.string = kOpenStrings[static_cast<std::size_t>(stringIndex)];
    MapLookupController lookup(map);
    SwitchableController controller(lookup);
    const EpisodeOptions options;
    ControlLoop loop(setup, options.control);
    tScripted = false;
    loop.startStroke(startCommands(start, setup.geometry.string, loop.box()), controller);
    if (start == EpisodeStart::Disturbance) {
        // The same schedule as runEpisode: the override begins at the first step that starts at s >= 0.5.
        while (loop.strokePosition() < options.disturbancePosition && loop.stepsDone() < options.control.maxSteps) {
            b.nonHelmholtzBeforeOnset += loop.runStep().regime != Regime::Helmholtz;
            ++b.stepsBeforeOnset;
        }
        loop.overrideBowSpeed(options.disturbanceSpeed, options.disturbanceSteps);
    }
    {
        ControlLoop own = loop;
        while (!own.strokeComplete() && own.stepsDone() < options.control.maxSteps) {
            b.lookupNonHelmholtzAfter += own.runStep().regime != Regime::Helmholtz;
            ++b.lookupStepsAfter;
        }
    }

    const double df = options.control.maxFrogForceStep, dv = options.control.maxBowSpeedStep;
    std::vector<Node> frontier{{loop, 0}};
    for (int k = 0; k < depth; ++k) {
        std::vector<std::vector<Node>> children(frontier.size());
        parallelFor(
            frontier.size(),
            [&](std::size_t i) {
                tScripted = true;
                for (int a = -1; a <= 1; ++a)
                    for (int c = -1; c <= 1; ++c) {
                        Node child = frontier[i];
                        tIncrement = {a * df, c * dv};
                        child.nonHelmholtz += child.loop.runStep().regime != Regime::Helmholtz;
                        children[i].push_back(std::move(child));
                    }
            },
            threads);
        // One state per command pair (to a micro-newton and a micro-metre per second): the best so far.
        std::map<std::pair<long, long>, Node> next;
        for (std::vector<Node>& v : children)
            for (Node& child : v) {
                const std::pair<long, long> key{std::lround(child.loop.commands().frogForce * 1e6),
                                                std::lround(child.loop.commands().bowSpeed * 1e6)};
                const auto it = next.find(key);
                if (it == next.end())
                    next.emplace(key, std::move(child));
                else if (child.nonHelmholtz < it->second.nonHelmholtz)
                    it->second = std::move(child);
            }
        frontier.clear();
        b.fewestNonHelmholtz = depth + 1;
        for (auto& entry : next) {
            b.fewestNonHelmholtz = std::min(b.fewestNonHelmholtz, entry.second.nonHelmholtz);
            frontier.push_back(std::move(entry.second));
        }
        b.commandPairs = static_cast<int>(frontier.size());
    }
    tScripted = false;
    return b;
}

ResultTable disturbanceBoundRows(const std::vector<DisturbanceBound>& bounds)
{
    // Table "baselines", the lookup's band and dist rows.
    static constexpr double kPaperBand[4] = {98.2, 96.1, 95.0, 98.1};
    static constexpr double kPaperDist[4] = {94.3, 92.4, 77.5, 79.3};
    ResultTable rows;
    for (const DisturbanceBound& b : bounds) {
        std::size_t s = 0;
        while (s + 1 < kOpenStrings.size() && kOpenStrings[s].name != b.string)
            ++s;
        const bool band = b.start == EpisodeStart::Band;
        const int total = b.stepsBeforeOnset + b.lookupStepsAfter;
        const int lost = b.nonHelmholtzBeforeOnset + b.fewestNonHelmholtz;
        const double best = total > 0 ? 100.0 * (total - lost) / total : 0.0;
        const double own = total > 0 ? 100.0 * (total - b.nonHelmholtzBeforeOnset - b.lookupNonHelmholtzAfter) / total : 0.0;
        const std::string before = band ? std::string()
                                        : formatText("the lookup lost %d of its %d steps before the override; ",
                                                     b.nonHelmholtzBeforeOnset, b.stepsBeforeOnset);
        rows.push_back({std::string("baselines.bound.") + b.string + "." + std::string(episodeStartId(b.start)),
                        band ? "largest band-start score any rate-limited command path from the band start could reach"
                             : "largest disturbance-start score any rate-limited path from the lookup's state at the override could reach",
                        "%", band ? kPaperBand[s] : kPaperDist[s], best,
                        before +
                            formatText("every path searched loses at least %d of its first %d steps%s (%d command pairs at the end); ",
                                       b.fewestNonHelmholtz, b.depth, band ? "" : " from the override onset", b.commandPairs) +
                            formatText("scored over the lookup's own %d steps with every later step Helmholtz; the lookup "
                                       "itself scores %.1f (it loses %d after the onset)",
                                       total, own, b.lookupNonHelmholtzAfter)});
    }
    return rows;
}

} // namespace arco
