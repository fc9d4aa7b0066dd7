#pragma once
// The fits of the Schelleng scan's band edges: per-string power-law exponents, the joint fit of the
// minimum force over Z, v_b and beta, and the one-parameter law F_min = C Z v_b / beta.

#include <vector>

#include "diagnostics/Regime.h"
#include "experiments/LeastSquares.h"
#include "experiments/SchellengScan.h"

namespace arco {

// Cells whose edge is "well resolved" have at most this many verdict changes (the paper's cut).
inline constexpr int kWellResolvedCrossings = 4;

enum class BandEdge { Minimum, Maximum };
enum class CellAxis { Beta, Speed };

// One measured minimum force and where it was measured.
struct EdgePoint {
    double impedance = 0.0, speed = 0.0, beta = 0.0, force = 0.0;
    int crossings = 0;
    char string = 'A';
};

// log F = a + p log Z + q log v_b + r log beta; coefficients {a, p, q, r}. Needs five points.
LinearFit fitJointPowerLaw(const std::vector<EdgePoint>& points);

// log(F beta / (Z v_b)): the log of the constant C one point implies.
double logConstant(const EdgePoint& point);

// F = C Z v_b / beta fitted in logarithms: C is the geometric mean of F beta / (Z v_b).
struct ConstantLaw {
    double c = 0.0;
    double standardError = 0.0;    // C times the standard error of the mean log ratio
    double residualSd = 0.0;       // standard deviation of the log residuals (a fraction)
    double medianError = 0.0;      // median |F / (C Z v_b / beta) - 1|
    double residualSumOfSquares = 0.0;  // of the log residuals
    int points = 0;
};
// Throws std::invalid_argument for fewer than two points.
ConstantLaw fitConstantLaw(const std::vector<EdgePoint>& points);

// The measured edge of a cell, if it has one bounded on the scan: F_min needs a failing force
// below the band, F_max one above it.
bool edgeOf(const SchellengCell& cell, BandEdge edge, double& force);

// log F on log beta (axis Beta: the cells at the reference speed) or on log v_b (axis Speed: at
// the reference beta), one string; coefficients {intercept, exponent}. `points` gets how many cells
// had the edge. Returns a fit with no coefficients when fewer than three did.
LinearFit fitEdgeExponent(const std::vector<SchellengCell>& cells, char string, BandEdge edge, CellAxis axis,
                          int* points = nullptr);

// The minimum-force points of the selected cells (those with a bounded lower edge).
std::vector<EdgePoint> minimumPoints(const std::vector<SchellengCell>& cells, bool heldOut, int maxCrossings);

} // namespace arco
