// The Guettler diagram: the batched sweep measures with the instrument's own attack criteria, a
// small patch of the plane tells a clean attack from a delayed one, and the figure's palette reads
// in grey scale.

#include <catch2/catch.hpp>

#include "experiments/GuettlerDiagram.h"
#include "experiments/GuettlerTable.h"
#include "instrument/AttackMeasurement.h"
#include "plot/GuettlerFigure.h"
#include "simulation/BatchAttack.h"

using namespace arco;
using namespace arco::cli;

TEST_CASE("batched attacks give the instrument's attack verdicts", "[guettler]")
{
    // Nine attacks (two blocks, the second padded), capped at the instrument's 0.3 m/s so
    // measureAttack runs the same protocol; the lanes are bit-identical to BowedString, so the
    // verdicts must agree exactly.
    const OpenString& a = kOpenStrings[2];
    const std::vector<Attack> attacks{{0.3, 2.0}, {0.8, 12.0}, {1.5, 22.5}, {2.0, 30.0}, {1.5, 1e6},
                                      {1.5, 1.0}, {0.2, 30.0}, {2.5, 4.0},  {1.0, 15.0}};
    std::vector<AttackRamp> ramps;
    for (const Attack& at : attacks)
        ramps.push_back({at.contactForce, at.acceleration, 0.30});
    BowedStringSetup setup;
    setup.geometry.string = a;
    const std::vector<AttackTransient> batched = measureAttacks(setup, ramps, 60.0, {}, 2);
    REQUIRE(batched.size() == attacks.size());
    int established = 0;
    for (std::size_t k = 0; k < attacks.size(); ++k) {
        const AttackOutcome single = measureAttack(a, attacks[k], 0.30, 60.0);
        INFO("attack " << k << ": " << attacks[k].contactForce << " N, " << attacks[k].acceleration << " m/s^2");
        CHECK(batched[k].established == single.established);
        CHECK(batched[k].slipsBefore == single.slipsBefore);
        CHECK(batched[k].periodsToHelmholtz == single.periodsToHelmholtz);
        established += single.established;
    }
    // Not a vacuous agreement: some attacks establish and some do not.
    CHECK(established > 0);
    CHECK(established < static_cast<int>(attacks.size()));
}

TEST_CASE("a 5x5 Guettler patch classifies a clean and a delayed attack", "[guettler]")
{
    // A patch of the A string's plane at beta 1/10 across the diagonal band (a 18-26 m/s^2, F_N
    // 1.1-1.5 N), at the sweep's N_x = 101 and 22 periods. The band holds the clean attacks; on its
    // high-force side (force large for the acceleration) Helmholtz motion is delayed by slips.
    GuettlerSettings settings;
    settings.grid = {18.0, 26.0, 5, 1.1, 1.5, 5};
    settings.threads = 2;
    const GuettlerDiagram d = measureGuettlerDiagram(kOpenStrings[2], 0.1, settings);
    REQUIRE(d.cells.size() == 25);
    int clean = 0, delayed = 0, never = 0;
    for (int i = 0; i < 5; ++i) {
        double cleanForce = -1.0;  // largest clean force at this acceleration
        for (int j = 0; j < 5; ++j) {
            const AttackTransient& c = d.at(i, j);
            if (c.established && c.slipsBefore == 0) {
                ++clean;
                cleanForce = settings.grid.force(j);
            }
        }
        for (int j = 0; j < 5; ++j) {
            const AttackTransient& c = d.at(i, j);
            if (!c.established) {
                ++never;
            } else if (c.slipsBefore > 0) {
                ++delayed;
                INFO("delayed attack at a = " << settings.grid.acceleration(i) << ", F_N = " << settings.grid.force(j));
                CHECK(cleanForce > 0.0);
                CHECK(settings.grid.force(j) > cleanForce);  // below the band: force large for the acceleration
                CHECK(c.periodsToHelmholtz > 1.0);
            }
        }
    }
    const GuettlerSummary s = summarizeGuettler(d);
    WARN("patch: " << clean << " clean, " << delayed << " delayed, " << never << " never established, median a/F_N "
                   << s.medianRatio);
    CHECK(clean >= 1);
    CHECK(delayed >= 1);
    CHECK(never >= 1);
    CHECK(s.clean == clean);
    // The clean attacks lie on the diagonal: their ratios are within the patch's a / F_N of 12-24.
    CHECK(s.medianRatioClean > 12.0);
    CHECK(s.medianRatioClean < 24.0);
}

TEST_CASE("the Guettler palette's luminance falls from the clean attack to the worst", "[guettler]")
{
    for (int c = 0; c + 1 < kGuettlerClasses; ++c) {
        INFO("class " << c << " (" << guettlerClassName(c, 22) << ") against " << guettlerClassName(c + 1, 22));
        // A visible step in grey, not a tie a printer would merge.
        CHECK(relativeLuminance(guettlerClassColour(c)) > 1.3 * relativeLuminance(guettlerClassColour(c + 1)));
    }
    // The classes run in the order of the count.
    CHECK(guettlerClass({true, 0, 1.0}) == 0);
    CHECK(guettlerClass({true, 1, 2.0}) == 1);
    CHECK(guettlerClass({true, 5, 6.0}) == 4);
    CHECK(guettlerClass({true, 40, 16.0}) == kGuettlerClasses - 2);
    CHECK(guettlerClass({false, 3, 22.0}) == kGuettlerClasses - 1);
}

TEST_CASE("the Guettler figure colours every cell by its class and the rows carry the paper's values", "[guettler]")
{
    GuettlerDiagram d;
    d.settings.grid = {2.0, 10.0, 3, 0.5, 1.5, 2};
    d.cells = {{true, 0, 1.0}, {true, 2, 3.0}, {false, 9, 22.0}, {true, 1, 2.0}, {true, 7, 9.0}, {true, 0, 1.0}};
    const std::vector<GuettlerDiagram> diagrams{d};
    const GuettlerFigureLayout layout = guettlerFigureLayout(diagrams, "test");
    const Canvas canvas = renderGuettlerFigure(diagrams, "test");
    const PlotArea& area = layout.panels.at(0);
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 3; ++i) {
            const int x = area.columnOf(d.settings.grid.force(j));
            const int y = area.rowOf(d.settings.grid.acceleration(i)) - 4;  // off the dashed line's path
            CHECK(canvas.pixel(x, y) == guettlerClassColour(guettlerClass(d.at(i, j))));
        }
    }
    CHECK_THROWS_AS(guettlerFigureLayout({}, "test"), std::invalid_argument);

    const ResultTable rows = guettlerRows(diagrams);  // string A at beta 1/10
    REQUIRE(rows.size() == 4);
    CHECK(rows[0].id == "guettler.A.beta10.established");
    CHECK(std::get<double>(rows[0].paper) == 224.0);
    CHECK(std::get<double>(rows[0].measured) == 5.0);
    CHECK(std::get<double>(rows[1].measured) == 2.0);
    CHECK(std::get<double>(rows[3].paper) == 17.0);
}
