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
//    on) and an analysis window of 21 ms, chosen as the last 60% of one 35 ms control step so that a
//    cell's verdict rests on the same evidence as the control loop's verdict on a step;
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
