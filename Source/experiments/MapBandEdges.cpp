#include "experiments/MapBandEdges.h"

#include "experiments/HelmholtzBand.h"
#include "experiments/SchellengFits.h"

namespace arco {

MapBandEdges mapBandEdges(const PlayabilityMap& map)
{
    MapBandEdges edges;
    std::vector<double> forces;
    for (int i = 0; i < map.grid.forces; ++i)
        forces.push_back(map.grid.force(i));
    double lowerFv = 0.0, upperFv = 0.0, vv = 0.0;
    for (int j = 0; j < map.grid.speeds; ++j) {
        std::vector<Regime> regimes;
        for (int i = 0; i < map.grid.forces; ++i)
            regimes.push_back(map.at(i, j).regime);
        // The same reading as the force scan's: the longest Helmholtz run, both edges inside the
        // axis, and no more verdict changes than the scan's well-resolved cut.
        const BandScan band = bandFromVerdicts(forces, std::move(regimes));
        MapColumnBand column;
        column.speed = map.grid.speed(j);
        column.crossings = band.verdictChanges;
        column.resolved = band.found && band.lowerBounded && band.upperBounded && band.verdictChanges <= kWellResolvedCrossings;
        if (column.resolved) {
            column.lower = band.lower;
            column.upper = band.upper;
            lowerFv += column.lower * column.speed;
            upperFv += column.upper * column.speed;
            vv += column.speed * column.speed;
            ++edges.resolvedColumns;
        }
        edges.columns.push_back(column);
    }
    if (vv > 0.0) {
        edges.lowerSlope = lowerFv / vv;
        edges.upperSlope = upperFv / vv;
    }
    return edges;
}

} // namespace arco
