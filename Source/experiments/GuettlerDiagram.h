#pragma once
// The Guettler diagram of the paper's section "Attack Transients and the Guettler Diagram": attacks
// from rest, v_b(t) = a t at constant contact force, over the acceleration-force plane, each cell
// holding the number of slips before regular triggering at the nominal period. The measurement is
// the instrument's own (diagnostics/AttackTransient.h), run eight lanes at a time on the batched
// engine (simulation/BatchAttack.h). Protocol choices: docs/guettler.md.

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "diagnostics/AttackTransient.h"
#include "physics/StringTable.h"

namespace arco {

// The plane, both axes uniform with their ends included. The paper: 33 x 25 over [2, 34] m/s^2
// and [0.2, 2.6] N, the same on every string.
struct GuettlerGrid {
    double accelerationMin = 2.0;   // m/s^2
    double accelerationMax = 34.0;
    int accelerations = 33;
    double forceMin = 0.2;          // N
    double forceMax = 2.6;
    int forces = 25;

    int cellCount() const { return accelerations * forces; }
    double acceleration(int i) const;
    double force(int j) const;
};

struct GuettlerSettings {
    GuettlerGrid grid;
    double periods = 22.0;       // nominal periods each attack runs
    int gridPoints = 101;        // N_x: the Schelleng-scan grid, where beta = 1/10 and 1/20 fall on nodes
    AttackCriteria criteria;     // the instrument's attack criteria (threshold 0.5 v_b, 6 regular periods)
    double maxSpeed = std::numeric_limits<double>::infinity();  // m/s; infinite: v_b = a t throughout, as the paper
    unsigned threads = 0;        // 0 = all cores
};

struct GuettlerDiagram {
    OpenString string = kOpenStrings[2];
    double beta = 0.1;
    GuettlerSettings settings;
    std::vector<AttackTransient> cells;  // index i + accelerations * j: acceleration i, force j

    const AttackTransient& at(int i, int j) const { return cells[static_cast<std::size_t>(i + settings.grid.accelerations * j)]; }
};

// Throws std::invalid_argument naming the value for an empty or inverted grid, a negative force or
// acceleration, or what the string scheme or the batched engine refuses (beta, N_x, periods).
void checkGuettlerSettings(const GuettlerSettings& settings);

// onDone(count) after each block of up to eight attacks, from a worker thread.
GuettlerDiagram measureGuettlerDiagram(const OpenString& string, double beta, const GuettlerSettings& settings,
                                       const std::function<void(std::size_t)>& onDone = {});

struct GuettlerSummary {
    int cells = 0;
    int established = 0;       // cells that reach regular triggering within the window
    int clean = 0;             // ... from the first slip
    int oneSlip = 0;           // ... after exactly one slip
    double medianRatio = 0.0;       // median a / F_N over established cells, (m/s^2)/N; NaN if none
    double medianRatioClean = 0.0;  // over clean cells; NaN if none
    int worstSlips = 0;        // most slips before regular triggering among established cells
    int fewestSlips = -1;      // fewest among established cells; -1 if none establishes
};
// Medians of an even count are the mean of the middle two.
GuettlerSummary summarizeGuettler(const GuettlerDiagram& diagram);

} // namespace arco
