#pragma once
// Building a playability map: every cell of the grid run from rest to steady state under held
// commands and classified. Offline; uses every core.

#include <cstddef>
#include <functional>

#include "control/PlayabilityMap.h"
#include "physics/BowedString.h"

namespace arco {

// The two conventions the paper uses:
//  - seconds: 80 ms of settling (the paper's "shipped" map, the one the controllers were trained
//    on) and an 80 ms analysis window. The paper gives no window; 80 ms holds 15.7 periods on G,
//    the lowest string, as many as one 35 ms control step holds on A, so every string's verdict
//    rests on at least a control step's worth of periods. docs/maps.md shows how the lookup's scores
//    depend on this choice (a 21 ms window starves G of periods; 50-200 ms agree with each other);
//  - periods: 140 settling periods and a 60-period analysis window, which rescales with pitch and
//    makes the map exactly invariant under a rigid stop.
AnalysisWindow secondsMapWindow();
AnalysisWindow periodsMapWindow();

struct MapGenerationSettings {
    MapGrid grid;
    AnalysisWindow window = periodsMapWindow();
    double tolerance = 1e-3;   // m/s
    unsigned threads = 0;      // 0 = all cores
};

// progress(done, total) is called from worker threads as cells finish.
PlayabilityMap generateMap(const BowedStringSetup& setup, const MapGenerationSettings& settings,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace arco
