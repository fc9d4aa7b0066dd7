#pragma once
// How well could any controller do on the band and disturbance starts of Table "baselines"? On the
// band start the search begins at the first step, from rest; on the disturbance start it begins from
// the lookup's own state when the override begins. From there every rate-limited command path is
// searched (each step may move
// the frog force by -0.05, 0 or +0.05 N and the bow speed by -0.012, 0 or +0.012 m/s; the override
// forces 0.02 m/s for its three steps as in the episode), keeping one loop state per command pair
// (the path with the fewest non-Helmholtz steps so far). The fewest non-Helmholtz steps any path
// takes in the first `depth` steps bounds the disturbance figure of Table "baselines" from above
// (docs/maps.md, "Why the lookup trails the paper").

#include <vector>

#include "control/Episode.h"
#include "control/PlayabilityMap.h"
#include "experiments/ResultRow.h"

namespace arco {

struct DisturbanceBound {
    char string = 'A';
    EpisodeStart start = EpisodeStart::Disturbance;
    int stepsBeforeOnset = 0, nonHelmholtzBeforeOnset = 0;  // the lookup's own, up to the override (0 on band)
    int lookupStepsAfter = 0, lookupNonHelmholtzAfter = 0;  // the lookup's own, from the override on
    int depth = 0;
    int fewestNonHelmholtz = 0;  // over every searched path, in the first `depth` steps from the onset
    int commandPairs = 0;        // distinct command pairs at the last depth
};

// `start` is Band or Disturbance. The lookup reads `map` up to the override onset (Disturbance);
// then the search runs `depth` steps.
DisturbanceBound searchDisturbanceBound(const PlayabilityMap& map, int stringIndex, EpisodeStart start, int depth = 18,
                                        unsigned threads = 0);

// baselines.bound.<S>.<band|dist>: the largest percentage the episode could score with the lookup's
// own step count if every step beyond the searched ones were Helmholtz.
ResultTable disturbanceBoundRows(const std::vector<DisturbanceBound>& bounds);

} // namespace arco
