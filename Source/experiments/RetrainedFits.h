#pragma once
// What the feature ablation and the capacity ladder share: many controllers retrained from scratch
// (one per architecture, size, feature subset, string and seed), each then played from a list of
// starts, the fits spread over the cores. Plus the few statistics their tables use.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiments/ResultRow.h"
#include "control/ControlLoop.h"
#include "control/EpisodeRecord.h"
#include "learning/ModelSizing.h"
#include "learning/Trainer.h"

namespace arco {

// Where a stroke begins: the string at rest at s = 0 under these commands; `disturbance` adds the
// mid-stroke override of EpisodeStart::Disturbance.
struct StrokeStart {
    std::string id;  // band, cold, hot, dist, rand1, rand2, ...
    BowCommands commands;
    bool disturbance = false;
};

// The paper's four named starts (kEpisodeStarts order) on one string.
std::vector<StrokeStart> namedStarts(const OpenString& string);
// `count` starts drawn uniformly from the string's command box, from a fixed stream of `seed`. The
// draws are points of the unit square mapped into each string's box, so every string gets the same
// relative positions (and every condition of a comparison the same starts: the pairing).
std::vector<StrokeStart> randomStarts(const OpenString& string, int count, std::uint64_t seed);

struct RetrainJob {
    ModelShape shape;           // shape.inputs must equal columns.size()
    std::vector<int> columns;   // the columns of z the model reads (all seven for the full vector)
    int stringIndex = 0;        // into kOpenStrings
    std::uint64_t seed = 1;     // training seed
    int condition = 0;          // the caller's label (ablated group, budget rung)
};

struct RetrainResult {
    RetrainJob job;
    long parameters = 0;
    int epochs = 0, bestEpoch = 0;
    double trainingLoss = 0.0, validationLoss = 0.0, seconds = 0.0;
    std::vector<EpisodeSummary> episodes;  // in the order of the string's starts
    double meanHelmholtz() const;          // over the starts
};

struct RetrainRun {
    std::array<std::vector<StrokeStart>, 4> starts;  // per string
    std::vector<RetrainResult> fits;                 // in job order
    double seconds = 0.0;                            // wall time of the fits and episodes
};

// Trains every job on data[job.stringIndex] (columns selected) and plays it from
// starts[job.stringIndex]. Jobs run `threads` at a time (0 = all cores), the largest models first
// so the last fits do not leave a core idle; results come back in job order, and do not depend on
// the thread count. progress(done, total) after each job, from a worker thread.
RetrainRun runRetrainJobs(const std::array<TrainingData, 4>& data, std::array<std::vector<StrokeStart>, 4> starts,
                          const std::vector<RetrainJob>& jobs, const TrainingSettings& training, unsigned threads,
                          const std::function<void(int done, int total)>& progress = {});

// <id>: the run's wall time, with the fit and episode counts and the mean time of one fit.
ResultRow wallTimeRow(const RetrainRun& run, const std::string& id);

// "1,2,3", for the notes.
std::string joinSeeds(const std::vector<std::uint64_t>& seeds);

double meanOf(const std::vector<double>& x);               // NaN when empty
double sampleStandardDeviation(const std::vector<double>& x);  // n - 1; NaN below 2 values
// Two-sided p of the mean of paired differences under random sign flips: exact (every sign pattern)
// up to 16 values, otherwise 20 000 flips from a fixed stream, so the p is deterministic too.
double signFlipPValue(const std::vector<double>& differences);

} // namespace arco
