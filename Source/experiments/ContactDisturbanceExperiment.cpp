#include "experiments/ContactDisturbanceExperiment.h"

#include <atomic>
#include <memory>
#include <stdexcept>

#include "control/MapLookupController.h"
#include "simulation/Parallel.h"

namespace arco {

namespace {

int stringIndexOf(char name)
{
    for (std::size_t k = 0; k < kOpenStrings.size(); ++k)
        if (kOpenStrings[k].name == name)
            return static_cast<int>(k);
    throw std::invalid_argument(std::string("unknown string '") + name + "' (expected G, D, A or E)");
}

// A job is either one seeded fit followed by its strokes, or a single stroke of the lookup or of
// the shipped fit. Fits come first in the list: they are the long jobs, so both cores stay busy.
struct Job {
    bool fit = false;
    Architecture architecture = Architecture::Mlp;
    std::vector<ContactRun> runs;  // the strokes this job plays, filled in as it runs
};

ContactEpisodeScore play(BowController& controller, int stringIndex, double friction, double onset)
{
    BowedStringSetup setup;
    setup.geometry.string = kOpenStrings[static_cast<std::size_t>(stringIndex)];
    return runContactEpisode(setup, controller, EpisodeStart::Band, {friction, onset});
}

// Plays `run` with `network`'s controller, frozen if the run says so.
void playNetwork(const TrainedNetwork& network, ContactRun& run, double onset)
{
    std::unique_ptr<NeuralController> controller = network.controller();
    if (!run.frozen) {
        run.score = play(*controller, run.stringIndex, run.friction, onset);
        return;
    }
    const double beta = BowedStringSetup{}.geometry.beta;
    FrozenInputsController frozen(*controller, FrozenInputsController::stringStateInputs(), FrozenInputsController::nominalHelmholtz(beta));
    run.score = play(frozen, run.stringIndex, run.friction, onset);
}

} // namespace

std::vector<ContactRun> runContactExperiment(const std::array<TrainingData, 4>& data,
                                             const std::array<PlayabilityMap, 4>& lookupMaps,
                                             const TrainedNetwork& shippedA, const ContactSettings& settings,
                                             const std::function<void(int, int)>& progress)
{
    const int a = stringIndexOf('A');
    std::vector<Job> jobs;
    for (char name : settings.strings) {
        const int s = stringIndexOf(name);
        const bool extended = name == 'G';
        for (Architecture arch : settings.architectures)
            for (int seed = 1; seed <= settings.seeds; ++seed) {
                Job job;
                job.fit = true;
                job.architecture = arch;
                for (bool frozen : {false, true}) {
                    if (frozen && s != a)
                        continue;
                    for (std::size_t f = 0; f < (extended ? kExtendedFrictions.size() : kContactFrictions.size()); ++f) {
                        ContactRun run;
                        run.stringIndex = s;
                        run.controller = std::string(architectureId(arch));
                        run.frozen = frozen;
                        run.seed = static_cast<std::uint64_t>(seed);
                        run.friction = extended ? kExtendedFrictions[f] : kContactFrictions[f];
                        job.runs.push_back(run);
                    }
                }
                jobs.push_back(std::move(job));
            }
    }
    for (int s = 0; s < 4; ++s)
        for (double friction : kExtendedFrictions) {
            Job job;
            ContactRun run;
            run.stringIndex = s;
            run.controller = "lookup";
            run.friction = friction;
            job.runs.push_back(run);
            jobs.push_back(std::move(job));
        }
    for (bool frozen : {false, true})
        for (double friction : kContactFrictions) {
            Job job;
            ContactRun run;
            run.stringIndex = a;
            run.controller = std::string(architectureId(shippedA.architecture));
            run.shipped = true;
            run.frozen = frozen;
            run.seed = shippedA.seed;
            run.friction = friction;
            job.runs.push_back(run);
            jobs.push_back(std::move(job));
        }

    std::atomic<int> done{0};
    const int total = static_cast<int>(jobs.size());
    parallelFor(
        jobs.size(),
        [&](std::size_t k) {
            Job& job = jobs[k];
            ContactRun& first = job.runs.front();
            if (job.fit) {
                const TrainedNetwork network = trainNetwork(data[static_cast<std::size_t>(first.stringIndex)],
                                                            job.architecture, first.stringIndex, first.seed);
                for (ContactRun& run : job.runs)
                    playNetwork(network, run, settings.onsetPosition);
            } else if (first.shipped) {
                playNetwork(shippedA, first, settings.onsetPosition);
            } else {
                MapLookupController lookup(lookupMaps[static_cast<std::size_t>(first.stringIndex)]);
                first.score = play(lookup, first.stringIndex, first.friction, settings.onsetPosition);
            }
        },
        settings.threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, total);
        });

    std::vector<ContactRun> runs;
    for (Job& job : jobs)
        for (ContactRun& run : job.runs)
            runs.push_back(std::move(run));
    return runs;
}

} // namespace arco
