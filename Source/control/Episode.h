#pragma once
// One bow stroke under a controller, from one of the paper's four named starts, scored as the paper
// scores it: steps, percent of steps in Helmholtz motion, mean stick fraction, whether the bow
// reached the tip. Offline: it allocates the record.

#include <string_view>

#include "control/ControlLoop.h"

namespace arco {

enum class EpisodeStart {
    Band,         // inside the playable band: 1.60 N, 0.30 m/s on A; on G, D and E the same point
                  // scaled by impedance (1.60 N x Z / Z_A), which is exactly the same place in that
                  // string's band (docs/scaling.md)
    Cold,         // the string's force floor (0.40 N on G, 0.05 N elsewhere) and 0.02 m/s
    Hot,          // 4.00 N, 0.42 m/s: the high-force corner
    Disturbance,  // the band start, bow speed overridden to 0.02 m/s for three steps at mid-stroke
};

std::string_view episodeStartId(EpisodeStart start);  // band, cold, hot, dist
bool episodeStartFromId(std::string_view id, EpisodeStart& start);

BowCommands startCommands(EpisodeStart start, const OpenString& string, const CommandBox& box);

struct EpisodeOptions {
    ControlSettings control;
    int disturbanceSteps = 3;
    double disturbanceSpeed = 0.02;     // m/s
    double disturbancePosition = 0.5;   // the override starts at the first step that begins at s >= this
};

EpisodeRecord runEpisode(const BowedStringSetup& setup, BowController& controller, EpisodeStart start,
                         const EpisodeOptions& options = {});
// The same stroke from any start commands (the feature ablation's random starts); `disturbance`
// applies the override of EpisodeStart::Disturbance. runEpisode is this with startCommands(start).
EpisodeRecord runEpisodeFrom(const BowedStringSetup& setup, BowController& controller, const BowCommands& start,
                             bool disturbance, const EpisodeOptions& options = {});

EpisodeSummary summarise(const std::vector<ControlStepRecord>& steps, bool completed, double finalPosition);

} // namespace arco
