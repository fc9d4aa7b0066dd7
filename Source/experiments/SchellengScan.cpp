#include "experiments/SchellengScan.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "physics/StringTable.h"
#include "simulation/BatchSteadyState.h"

namespace arco {

namespace {

bool same(double a, double b) { return std::fabs(a - b) < 1e-12; }

bool contains(const std::vector<double>& values, double v)
{
    for (double x : values)
        if (same(x, v))
            return true;
    return false;
}

void requireValues(const std::vector<double>& values, const char* what, double lo, double hi)
{
    if (values.empty())
        throw std::invalid_argument(std::string("Schelleng scan: no ") + what);
    for (double v : values)
        if (!(v > lo && v < hi))
            throw std::invalid_argument(std::string("Schelleng scan: ") + what + " value " + std::to_string(v) +
                                        " outside (" + std::to_string(lo) + ", " + std::to_string(hi) + ")");
}

} // namespace

std::vector<SchellengCell> schellengCells(const SchellengProtocol& p)
{
    requireValues(p.betas, "betas", 0.0, 0.5);
    requireValues(p.heldOutBetas, "held-out betas", 0.0, 0.5);
    requireValues(p.speeds, "speeds", 0.0, 5.0);
    requireValues(p.heldOutSpeeds, "held-out speeds", 0.0, 5.0);
    if (!contains(p.betas, p.referenceBeta) || !contains(p.speeds, p.referenceSpeed))
        throw std::invalid_argument("Schelleng scan: the reference beta and speed must lie on both axes");
    for (double b : p.heldOutBetas)
        if (same(b, p.referenceBeta))
            throw std::invalid_argument("Schelleng scan: a held-out beta lies on the reference axis");
    for (double v : p.heldOutSpeeds)
        if (same(v, p.referenceSpeed))
            throw std::invalid_argument("Schelleng scan: a held-out speed lies on the reference axis");
    std::vector<SchellengCell> cells;
    for (const OpenString& s : kOpenStrings) {
        SchellengCell base;
        base.string = s.name;
        base.impedance = s.impedance;
        for (double b : p.betas) {
            SchellengCell c = base;
            c.beta = b;
            c.speed = p.referenceSpeed;
            c.onBetaAxis = true;
            c.onSpeedAxis = same(b, p.referenceBeta);
            cells.push_back(c);
        }
        for (double v : p.speeds) {
            if (same(v, p.referenceSpeed))
                continue;  // the reference cell is already in, from the beta axis
            SchellengCell c = base;
            c.beta = p.referenceBeta;
            c.speed = v;
            c.onSpeedAxis = true;
            cells.push_back(c);
        }
        for (double b : p.heldOutBetas)
            for (double v : p.heldOutSpeeds) {
                SchellengCell c = base;
                c.beta = b;
                c.speed = v;
                c.heldOut = true;
                cells.push_back(c);
            }
    }
    return cells;
}

BowedStringSetup schellengSetup(const SchellengProtocol& protocol, char string, double beta)
{
    BowedStringSetup setup;
    setup.geometry.string = openString(std::string(1, string));
    setup.geometry.beta = beta;
    setup.geometry.gridPoints = protocol.gridPoints;
    return setup;
}

std::size_t schellengSimulationCount(const SchellengProtocol& protocol)
{
    return schellengCells(protocol).size() * static_cast<std::size_t>(protocol.forces);
}

std::vector<SchellengCell> runSchellengScan(const SchellengProtocol& protocol,
                                            const std::function<void(std::size_t)>& onSimulations)
{
    std::vector<SchellengCell> cells = schellengCells(protocol);
    const std::vector<double> forces = geometricForces(protocol.minForce, protocol.maxForce, protocol.forces);
    // Cells sharing a string and a beta share a setup: one batched run covers all their forces.
    std::map<std::pair<char, long long>, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < cells.size(); ++k)
        groups[{cells[k].string, std::llround(cells[k].beta * 1e9)}].push_back(k);
    for (const auto& [key, members] : groups) {
        std::vector<HeldBowing> bowings;
        for (std::size_t k : members)
            for (double f : forces) {
                HeldBowing b;
                b.force = f;
                b.speed = cells[k].speed;
                bowings.push_back(b);
            }
        const BowedStringSetup setup = schellengSetup(protocol, key.first, cells[members.front()].beta);
        const std::vector<SteadyState> results =
            measureSteadyStates(setup, bowings, protocol.window, {}, {}, protocol.threads, onSimulations);
        for (std::size_t m = 0; m < members.size(); ++m) {
            std::vector<Regime> regimes;
            for (std::size_t i = 0; i < forces.size(); ++i)
                regimes.push_back(results[m * forces.size() + i].metrics.regime);
            cells[members[m]].band = bandFromVerdicts(forces, std::move(regimes));
        }
    }
    return cells;
}

ZScalingCheck checkZScaling(const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells, char reference,
                            const std::function<void(std::size_t)>& onSimulations)
{
    ZScalingCheck check;
    check.reference = reference;
    for (const SchellengCell& c : cells)
        if (c.string == reference && c.inCross())
            check.alignedCells.push_back(c);
    for (const OpenString& other : kOpenStrings) {
        if (other.name == reference)
            continue;
        for (const SchellengCell& c : cells) {
            if (c.string != reference || !c.inCross())
                continue;
            if (c.band.forces.empty())
                throw std::invalid_argument("checkZScaling: the scan has an unmeasured cell");
            std::vector<HeldBowing> bowings;
            for (double f : c.band.forces) {
                HeldBowing b;
                b.force = f * other.impedance / c.impedance;
                b.speed = c.speed;
                bowings.push_back(b);
            }
            const std::vector<SteadyState> results =
                measureSteadyStates(schellengSetup(protocol, other.name, c.beta), bowings, protocol.window, {}, {},
                                    protocol.threads, onSimulations);
            ++check.cells;
            std::vector<Regime> regimes;
            for (std::size_t i = 0; i < results.size(); ++i) {
                regimes.push_back(results[i].metrics.regime);
                ++check.verdicts;
                check.differing += regimes.back() != c.band.regimes[i];
            }
            SchellengCell moved = c;
            moved.string = other.name;
            moved.impedance = other.impedance;
            std::vector<double> forces;
            for (const HeldBowing& b : bowings)
                forces.push_back(b.force);
            moved.band = bandFromVerdicts(std::move(forces), std::move(regimes));
            check.alignedCells.push_back(std::move(moved));
        }
    }
    if (check.cells == 0)
        throw std::invalid_argument(std::string("checkZScaling: no cross cell on ") + reference);
    return check;
}

std::size_t zScalingSimulationCount(const SchellengProtocol& protocol)
{
    return (protocol.betas.size() + protocol.speeds.size() - 1) * (kOpenStrings.size() - 1) *
           static_cast<std::size_t>(protocol.forces);
}

} // namespace arco
