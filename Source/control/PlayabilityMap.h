#pragma once
// A playability map: the steady-state regime of the bowed string over a grid of contact force F_N
// and bow speed v_b (paper section "Playability"), the tabulation the lookup teacher reads.

#include <string>
#include <vector>

#include "diagnostics/Regime.h"
#include "diagnostics/StickSlipAnalysis.h"

namespace arco {

// The grid of the paper: 33 x 33, F_N from 0.05 to 4 N and v_b from 0.02 to 0.42 m/s, both linear.
struct MapGrid {
    double forceMin = 0.05, forceMax = 4.0;  // N, contact force
    int forces = 33;
    double speedMin = 0.02, speedMax = 0.42;  // m/s
    int speeds = 33;

    double force(int i) const { return forces == 1 ? forceMin : forceMin + (forceMax - forceMin) * i / (forces - 1); }
    double speed(int j) const { return speeds == 1 ? speedMin : speedMin + (speedMax - speedMin) * j / (speeds - 1); }
    int cellCount() const { return forces * speeds; }
    bool operator==(const MapGrid&) const = default;
};

struct MapCell {
    Regime regime = Regime::Slipping;
    double stickFraction = 0.0;
    double slipFrequency = 0.0;   // Hz, NaN when fewer than two slips
    double jitter = 0.0;          // NaN when fewer than three slips
    double slipsPerPeriod = 0.0;
};

struct PlayabilityMap {
    // 2: the trailer carries a checksum of everything before it.
    static constexpr int kFormatVersion = 2;

    char string = 'A';              // open string
    int semitones = 0;              // stop above the open string the map was measured at
    double beta = 0.1;
    double f0 = 440.0;              // Hz, nominal fundamental of the measured position
    AnalysisWindow window;          // settle + analysis window used for every cell
    double tolerance = 1e-3;        // m/s, stick tolerance
    MapGrid grid;
    std::vector<MapCell> cells;     // force-major: cells[i * grid.speeds + j] is (force(i), speed(j))

    const MapCell& at(int forceIndex, int speedIndex) const { return cells[forceIndex * grid.speeds + speedIndex]; }
    MapCell& at(int forceIndex, int speedIndex) { return cells[forceIndex * grid.speeds + speedIndex]; }
    // How many cells carry each regime, indexed by Regime's underlying value.
    std::vector<int> regimeCounts() const;
};

// "seconds" or "periods": the window convention a map was measured with.
std::string windowConventionName(const AnalysisWindow& window);

} // namespace arco
