#pragma once
// The paper's controller experiments as reproduction rows: Table "results" (the feedforward
// controller's four episodes on A), Table "board" with "disturbstart" and "completion" (six
// architectures x four strings x N seeds), Table "archcost" (parameters, MACs, time per step) and
// Table "capacity" (approximator family against fit and closed-loop quality on A).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/ResultRow.h"
#include "control/Episode.h"
#include "control/PlayabilityMap.h"
#include "learning/Architecture.h"
#include "learning/Trainer.h"

namespace arco {

inline constexpr std::array<EpisodeStart, 4> kEpisodeStarts{EpisodeStart::Band, EpisodeStart::Cold, EpisodeStart::Hot,
                                                            EpisodeStart::Disturbance};

// One controller trained and run from the four starts.
struct FitEvaluation {
    Architecture architecture = Architecture::Mlp;
    int stringIndex = 0;          // into kOpenStrings
    std::uint64_t seed = 0;
    TrainingResult training;
    std::array<EpisodeSummary, 4> episodes{};  // in kEpisodeStarts order
    double meanHelmholtz() const;              // over the four starts
};

// Runs a trained controller from the four starts on one open string.
std::array<EpisodeSummary, 4> evaluateController(BowController& controller, const OpenString& string);

// Trains `architecture` on `data` with `seed`, then evaluates it.
FitEvaluation fitAndEvaluate(const TrainingData& data, Architecture architecture, int stringIndex, std::uint64_t seed,
                             const TrainingSettings& settings = {});

struct BoardSettings {
    int seeds = 20;
    std::vector<Architecture> architectures{kArchitectures.begin(), kArchitectures.end()};
    TrainingSettings training;  // its seed is replaced by 1..seeds
    unsigned threads = 0;
};

// data[k] are the training data of kOpenStrings[k]. progress(done, total) after every fit.
std::vector<FitEvaluation> runBoard(const std::array<TrainingData, 4>& data, const BoardSettings& settings,
                                    const std::function<void(int, int)>& progress = {});

// board.<arch>.<S>.mean|sd|median, disturb.<arch>.<S>, completion.<arch>.<start>.
ResultTable boardRows(const std::vector<FitEvaluation>& fits, int seeds);

// results.<start>.steps|helmholtz|stick_fraction for the feedforward controller on A.
ResultTable resultsRows(const std::array<EpisodeSummary, 4>& episodes, const std::string& what);

// capacity.<family>.r2_force|r2_speed|<start>: the approximator families of Table "capacity" on A
// (linear map, MLP 32-32, MLP 256^3, exact recall = the lookup that generated the labels).
struct CapacitySettings {
    std::uint64_t seed = 1;
    TrainingSettings training;
    int wideMaxEpochs = 150;   // the 256^3 network costs ~100x a small one per epoch
};
ResultTable capacityRows(const TrainingData& data, const PlayabilityMap& teacherMap, const CapacitySettings& settings = {},
                         const std::function<void(const std::string&)>& progress = {});

// cost.<arch>.parameters|macs|us_per_step.
struct ArchitectureCost {
    Architecture architecture;
    int parameters;
    long macs;
    double microsecondsPerStep;
};
std::vector<ArchitectureCost> measureArchitectureCosts(int steps = 200000);
ResultTable costRows(const std::vector<ArchitectureCost>& costs);

} // namespace arco
