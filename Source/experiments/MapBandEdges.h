#pragma once
// The Helmholtz band edges a playability map shows, and the lines through the origin fitted to
// them (Schelleng's limits are linear in bow speed): what the paper's four-string figure draws.

#include <vector>

#include "control/PlayabilityMap.h"

namespace arco {

struct MapColumnBand {
    double speed = 0.0;     // m/s
    // The longest run of Helmholtz cells has failing cells on both sides and the column changes
    // verdict at most kWellResolvedCrossings times (the force scan's cut).
    bool resolved = false;
    double lower = 0.0, upper = 0.0;  // N, edges of that run, as bandFromVerdicts places them
    int crossings = 0;      // verdict changes along the column
};

struct MapBandEdges {
    std::vector<MapColumnBand> columns;  // one per bow speed of the map
    // F = slope * v_b, least squares through the origin over the resolved columns (N per m/s);
    // 0 when no column is resolved.
    double lowerSlope = 0.0, upperSlope = 0.0;
    int resolvedColumns = 0;
};

MapBandEdges mapBandEdges(const PlayabilityMap& map);

} // namespace arco
