#pragma once
// The band-edge scan behind the paper's section "Quantitative Test of the Schelleng Limits": on each
// open string, both edges of the Helmholtz band located by a dense geometric force scan that keeps
// every verdict, at a cross of cells (beta varied at the reference bow speed, bow speed varied at
// the reference beta) and at held-out cells off both axes. docs/schelleng.md gives the protocol.

#include <functional>
#include <vector>

#include "experiments/HelmholtzBand.h"
#include "simulation/Render.h"

namespace arco {

struct SchellengProtocol {
    // The paper: 80 forces from 0.04 to 10 N (7.2% per step), N_x = 101 (twice the base grid, so
    // twice each string's base rate at the same Courant number), the window in string periods.
    double minForce = 0.04, maxForce = 10.0;
    int forces = 80;
    int gridPoints = 101;
    AnalysisWindow window{AnalysisWindow::Unit::Periods, 140.0, 60.0};
    // The cross. The paper gives the ranges and counts (six betas 0.07-0.17 at 0.30 m/s, seven
    // speeds 0.10-0.42 m/s at beta 0.10, 48 cells: so both axes hold the reference cell); the values
    // are ours: a geometric series rounded to the N_x = 101 grid, and steps of 0.05 m/s.
    double referenceBeta = 0.10, referenceSpeed = 0.30;
    std::vector<double> betas{0.07, 0.08, 0.10, 0.12, 0.14, 0.17};
    std::vector<double> speeds{0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.42};
    // Held out: four betas x four speeds, none on either axis (our values, fixed before any run).
    std::vector<double> heldOutBetas{0.07, 0.09, 0.13, 0.16};
    std::vector<double> heldOutSpeeds{0.12, 0.18, 0.24, 0.36};
    unsigned threads = 0;  // 0 = all cores
};

struct SchellengCell {
    char string = 'A';
    double impedance = 0.0;   // N s/m
    double beta = 0.0;
    double speed = 0.0;       // m/s
    bool onBetaAxis = false;  // speed == the reference speed
    bool onSpeedAxis = false; // beta == the reference beta
    bool heldOut = false;
    BandScan band;
    bool inCross() const { return onBetaAxis || onSpeedAxis; }
};

// Every cell of the protocol, in a fixed order (string G D A E, then the cross, then held out),
// each with its band unscanned. Throws std::invalid_argument for a value outside (0, 0.5) for beta,
// a non-positive speed, a held-out cell on a reference axis, or no reference cell in the cross.
std::vector<SchellengCell> schellengCells(const SchellengProtocol& protocol);

// The bowed-string setup a cell runs on (open string, beta, N_x of the protocol).
BowedStringSetup schellengSetup(const SchellengProtocol& protocol, char string, double beta);

// Scans every cell (all forces of all cells with one beta on one string go to the batched engine
// at once). onSimulations(n) is called from worker threads as simulations finish.
std::vector<SchellengCell> runSchellengScan(const SchellengProtocol& protocol,
                                            const std::function<void(std::size_t)>& onSimulations = {});

// Cells x forces: the number of simulations runSchellengScan will run.
std::size_t schellengSimulationCount(const SchellengProtocol& protocol);

// The Z-scaling of docs/scaling.md checked at the scan's own conditions: every cross cell of the
// `reference` string bowed again on each other open string at its forces times Z_other / Z_ref.
// If the model has no place other than F_N / Z where Z enters, every verdict is the same.
struct ZScalingCheck {
    char reference = 'A';
    int cells = 0;      // cell scans re-run (cross cells x other strings)
    int verdicts = 0;   // verdicts compared
    int differing = 0;  // verdicts that differ from the reference string's
    // The scan on a force grid proportional to Z: the reference string's cross cells, and those
    // cells as re-run on the other strings (with their scaled forces).
    std::vector<SchellengCell> alignedCells;
};
ZScalingCheck checkZScaling(const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells, char reference = 'A',
                            const std::function<void(std::size_t)>& onSimulations = {});
// Cross cells of one string x the other three strings x forces: what checkZScaling runs.
std::size_t zScalingSimulationCount(const SchellengProtocol& protocol);

} // namespace arco
