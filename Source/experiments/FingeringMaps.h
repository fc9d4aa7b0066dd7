#pragma once
// The plant half of the paper's section "Fingered Notes": under a rigid stop at constant beta a
// stopped position is its open string with the time axis relabelled, so
//  - its relative-velocity history equals the open string's sample for sample (checked at the 16
//    operating points of Invariance.h, for all 36 stopped positions);
//  - its 140-period map equals the open string's in every cell;
//  - a map whose window is fixed in seconds is not invariant: the cells the shipped (seconds) map
//    mislabels shrink as the A string is stopped (A4, C5, E5; section "Where the Tabulation Is
//    Wrong").

#include <functional>
#include <string>
#include <vector>

#include "control/PlayabilityMap.h"
#include "experiments/FingeredPositions.h"
#include "experiments/ResultRow.h"

namespace arco {

struct FingeringMapSettings {
    // Samples per operating point of the invariance check, in periods of the sounding note (the
    // same sample count at every position). 175 periods is the validation row's 0.25 s at F5.
    double invariancePeriods = 175.0;
    MapGrid grid;                          // the paper's 33 x 33
    // Stops on A at which the seconds map is built and its mislabeled cells counted: A4, C5, E5.
    std::vector<int> secondsStopsOnA{0, 3, 7};
    unsigned threads = 0;                  // 0 = all cores
};

struct SecondsMapCheck {
    FingeredPosition position;
    PlayabilityMap seconds;
    int mislabeled = 0;          // not Helmholtz in the seconds map, Helmholtz in the periods map
    bool nestedInOpen = true;    // every such cell is also one at the open string
    int differingFromOpen = 0;   // cells whose regime differs from the open string's seconds map
};

struct FingeringMapResult {
    std::vector<FingeredPosition> positions;
    std::vector<double> invariance;           // per position: largest |dv_rel| against the open string (0 when open)
    std::vector<PlayabilityMap> periodsMaps;  // per position
    std::vector<int> differingCells;          // per position: regime differs from the open string's periods map
    std::vector<double> stickFractionDifference;  // per position: largest |d stick fraction| over the cells
    std::vector<SecondsMapCheck> seconds;
    double invarianceWallSeconds = 0.0;
    double periodsMapsWallSeconds = 0.0;      // the forty 140-period maps
    double secondsMapsWallSeconds = 0.0;
    unsigned threads = 0;
};

// progress(done, total, stage) after each position's invariance check and each map.
FingeringMapResult runFingeringMaps(const FingeringMapSettings& settings = {},
                                    const std::function<void(int, int, const std::string&)>& progress = {});

// fingering.invariance.max_abs_diff, fingering.maps.differing_cells, fingering.maps.helmholtz.<S>,
// fingering.mislabeled.<note>, fingering.seconds.differing_percent.<note>, fingering.maps.wall_seconds.
ResultTable fingeringMapRows(const FingeringMapResult& result);

} // namespace arco
