#pragma once
// Where a string's Helmholtz band lies along bow force at one bow speed: a dense geometric scan
// that keeps every verdict (the band edge is not monotone in force, so a bisection would hide it).

#include <functional>
#include <vector>

#include "simulation/Render.h"

namespace arco {

struct BandScanSettings {
    double minForce = 0.04;   // N
    double maxForce = 10.0;   // N
    int forces = 80;          // geometric steps (the paper's scan: 0.04-10 N, 80 forces, 7.2% per step)
    double speed = 0.30;      // m/s
    AnalysisWindow window{AnalysisWindow::Unit::Periods, 140.0, 60.0};
    unsigned threads = 0;     // 0 = all cores
};

struct BandScan {
    std::vector<double> forces;
    std::vector<Regime> regimes;
    bool found = false;       // at least one Helmholtz verdict
    double lower = 0.0;       // N, lower edge of the longest run of Helmholtz verdicts
    double upper = 0.0;       // N, upper edge of that run
    int verdictChanges = 0;   // how often the Helmholtz verdict flips along the scan
    bool lowerBounded = false; // a failing force lies below the run (lower is an edge, not the scan's end)
    bool upperBounded = false; // a failing force lies above the run
    double middle() const { return 0.5 * (lower + upper); }
};

// `count` forces from `minForce` to `maxForce` in equal ratios. Throws std::invalid_argument
// unless count >= 2 and 0 < minForce < maxForce.
std::vector<double> geometricForces(double minForce, double maxForce, int count);

// The band read off a scan's verdicts (regimes[i] at forces[i], forces increasing): the longest
// run of Helmholtz verdicts, its edges and the number of verdict changes. Throws
// std::invalid_argument if the two lengths differ.
BandScan bandFromVerdicts(std::vector<double> forces, std::vector<Regime> regimes);

// Edges are placed halfway (geometrically) between the last failing and first passing force.
BandScan scanHelmholtzBand(const BowedStringSetup& setup, const BandScanSettings& settings,
                           const std::function<void()>& onCellDone = {});

} // namespace arco
