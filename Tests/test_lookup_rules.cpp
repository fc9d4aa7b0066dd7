// The lookup's two readings of "nearest" (docs/maps.md, "Why the lookup trails the paper"), and the
// rate-limited path search that bounds what any controller could score.

#include <catch2/catch.hpp>

#include "control/MapGeneration.h"
#include "control/MapLookupController.h"
#include "experiments/DisturbanceBound.h"

using namespace arco;

namespace {

// A map of raucous cells with two Helmholtz cells: one a single force row away but many speed
// columns, one a few force rows away in the same speed column.
PlayabilityMap twoCellMap()
{
    PlayabilityMap m;
    m.grid = MapGrid{};
    m.cells.assign(static_cast<std::size_t>(m.grid.cellCount()), MapCell{Regime::Raucous});
    m.at(11, 16).regime = Regime::Helmholtz;  // 1.43 N, 0.22 m/s: one row up, four columns slower
    m.at(13, 20).regime = Regime::Helmholtz;  // 1.68 N, 0.27 m/s: three rows up, same column
    return m;
}

} // namespace

TEST_CASE("the lookup's nearest cell depends on the metric: control steps or grid cells", "[control][lookup]")
{
    const PlayabilityMap m = twoCellMap();
    ControlSettings settings;
    const CommandBox box = commandBoxFor(openString("A"));
    const double force = m.grid.force(10), speed = m.grid.speed(20);
    double f = 0.0, v = 0.0;
    // In control steps a force row (0.123 N) is 2.5 steps and a speed column (0.0125 m/s) about one:
    // the cell three rows up costs 7.4 steps, the one a row up and four columns over 4.9.
    REQUIRE(MapLookupController(m, LookupMetric::ControlSteps).target(0.0, force, speed, settings, box, f, v));
    CHECK(f == Approx(m.grid.force(11)));
    CHECK(v == Approx(m.grid.speed(16)));
    // In grid cells the same two are 3 and sqrt(17) = 4.1 away.
    REQUIRE(MapLookupController(m, LookupMetric::GridCells).target(0.0, force, speed, settings, box, f, v));
    CHECK(f == Approx(m.grid.force(13)));
    CHECK(v == Approx(m.grid.speed(20)));
}

TEST_CASE("the path search visits every rate-limited command pair and is bounded by its depth", "[control][lookup]")
{
    // A tiny search on E from the band start: after two steps at most 5 x 5 command pairs exist.
    MapGenerationSettings settings;
    settings.window = secondsMapWindow();
    settings.grid.forces = 3;
    settings.grid.speeds = 3;
    BowedStringSetup e;
    e.geometry.string = openString("E");
    const PlayabilityMap map = generateMap(e, settings);
    const DisturbanceBound b = searchDisturbanceBound(map, 3, EpisodeStart::Band, 2, 1);
    CHECK(b.commandPairs > 1);
    CHECK(b.commandPairs <= 25);
    CHECK(b.fewestNonHelmholtz >= 0);
    CHECK(b.fewestNonHelmholtz <= 2);
    CHECK(b.stepsBeforeOnset == 0);
    CHECK(b.lookupStepsAfter > 2);
    const ResultTable rows = disturbanceBoundRows({b});
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].id == "baselines.bound.E.band");
    const double best = std::get<double>(rows[0].measured);
    CHECK(best == Approx(100.0 * (b.lookupStepsAfter - b.fewestNonHelmholtz) / b.lookupStepsAfter));
}
