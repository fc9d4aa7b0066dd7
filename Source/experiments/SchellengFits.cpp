#include "experiments/SchellengFits.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace arco {

double logConstant(const EdgePoint& p) { return std::log(p.force * p.beta / (p.impedance * p.speed)); }

LinearFit fitJointPowerLaw(const std::vector<EdgePoint>& points)
{
    std::vector<double> ones, z, v, b, y;
    for (const EdgePoint& p : points) {
        ones.push_back(1.0);
        z.push_back(std::log(p.impedance));
        v.push_back(std::log(p.speed));
        b.push_back(std::log(p.beta));
        y.push_back(std::log(p.force));
    }
    return fitLinear({ones, z, v, b}, y);
}

ConstantLaw fitConstantLaw(const std::vector<EdgePoint>& points)
{
    if (points.size() < 2)
        throw std::invalid_argument("fitConstantLaw: needs at least two points, got " + std::to_string(points.size()));
    std::vector<double> r;
    for (const EdgePoint& p : points)
        r.push_back(logConstant(p));
    const double m = mean(r);
    ConstantLaw law;
    law.points = static_cast<int>(r.size());
    for (double x : r)
        law.residualSumOfSquares += (x - m) * (x - m);
    law.residualSd = std::sqrt(law.residualSumOfSquares / (law.points - 1));
    law.c = std::exp(m);
    law.standardError = law.c * law.residualSd / std::sqrt(static_cast<double>(law.points));
    std::vector<double> errors;
    for (double x : r)
        errors.push_back(std::fabs(std::exp(x - m) - 1.0));
    law.medianError = median(errors);
    return law;
}

bool edgeOf(const SchellengCell& cell, BandEdge edge, double& force)
{
    if (!cell.band.found)
        return false;
    if (edge == BandEdge::Minimum) {
        force = cell.band.lower;
        return cell.band.lowerBounded;
    }
    force = cell.band.upper;
    return cell.band.upperBounded;
}

LinearFit fitEdgeExponent(const std::vector<SchellengCell>& cells, char string, BandEdge edge, CellAxis axis, int* points)
{
    std::vector<double> x, y;
    for (const SchellengCell& c : cells) {
        double f = 0.0;
        const bool onAxis = axis == CellAxis::Beta ? c.onBetaAxis : c.onSpeedAxis;
        if (c.string != string || !onAxis || !edgeOf(c, edge, f))
            continue;
        x.push_back(std::log(axis == CellAxis::Beta ? c.beta : c.speed));
        y.push_back(std::log(f));
    }
    if (points)
        *points = static_cast<int>(x.size());
    if (x.size() < 3)
        return {};
    return fitOrEmpty([&] { return fitLine(x, y); });
}

std::vector<EdgePoint> minimumPoints(const std::vector<SchellengCell>& cells, bool heldOut, int maxCrossings)
{
    std::vector<EdgePoint> points;
    for (const SchellengCell& c : cells) {
        double f = 0.0;
        if (c.heldOut != heldOut || c.band.verdictChanges > maxCrossings || !edgeOf(c, BandEdge::Minimum, f))
            continue;
        points.push_back({c.impedance, c.speed, c.beta, f, c.band.verdictChanges, c.string});
    }
    return points;
}

} // namespace arco
