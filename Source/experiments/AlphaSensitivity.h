#pragma once
// Paper Table "alpha" (section "Sensitivity to the Transmission Factor"): controllers trained under
// the nominal alpha_tip = 0.5 run on plants whose true alpha_tip is 1.00, 0.75, 0.50, 0.35 or 0.25.
// Only the plant changes: the networks' assumption is in their training labels, which stay those of
// the nominal map lookup. Score: mean % of control steps in Helmholtz over three starts.

#include <array>
#include <functional>
#include <vector>

#include "experiments/ResultRow.h"
#include "experiments/BoardSelection.h"
#include "experiments/RobustnessShared.h"

namespace arco {

inline constexpr std::array<Architecture, 4> kAlphaArchitectures{Architecture::Mlp, Architecture::Gru,
                                                                 Architecture::MinGru, Architecture::Ssm};
inline constexpr std::array<double, 5> kAlphaTips{1.00, 0.75, 0.50, 0.35, 0.25};

struct AlphaSettings {
    // The paper's "three starts": the band, cold and hot starts, the three that do not carry the
    // bow-speed disturbance (docs/robustness.md).
    std::vector<EpisodeStart> starts{EpisodeStart::Band, EpisodeStart::Cold, EpisodeStart::Hot};
    unsigned threads = 0;
};

struct AlphaEpisode {
    int network = 0;   // index into the networks given
    double alphaTip = 0.5;
    EpisodeStart start = EpisodeStart::Band;
    EpisodeSummary summary;
};

// Every network at every alpha_tip of kAlphaTips from every start. progress() after every episode.
std::vector<AlphaEpisode> runAlphaSensitivity(const std::vector<TrainedNetwork>& networks, const AlphaSettings& settings,
                                              const std::function<void()>& progress = {});

// alpha.<S>.<arch>.<tip> and the summary rows alpha.summary.* (which of the paper's readings hold).
ResultTable alphaRows(const std::vector<TrainedNetwork>& networks, const std::vector<AlphaEpisode>& episodes,
                      const AlphaSettings& settings);

} // namespace arco
