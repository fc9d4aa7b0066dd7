#include "experiments/HelmholtzBand.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "simulation/BatchSteadyState.h"

namespace arco {

std::vector<double> geometricForces(double minForce, double maxForce, int count)
{
    if (count < 2 || !(minForce > 0.0) || !(maxForce > minForce))
        throw std::invalid_argument("band scan needs at least two forces in an increasing positive range");
    const double ratio = std::pow(maxForce / minForce, 1.0 / (count - 1));
    std::vector<double> forces;
    for (int i = 0; i < count; ++i)
        forces.push_back(minForce * std::pow(ratio, i));
    return forces;
}

BandScan bandFromVerdicts(std::vector<double> forces, std::vector<Regime> regimes)
{
    if (forces.size() != regimes.size())
        throw std::invalid_argument("bandFromVerdicts: " + std::to_string(forces.size()) + " forces but " +
                                    std::to_string(regimes.size()) + " verdicts");
    BandScan scan;
    scan.forces = std::move(forces);
    scan.regimes = std::move(regimes);
    const int n = static_cast<int>(scan.forces.size());
    int bestStart = -1, bestLength = 0;
    for (int i = 0; i < n;) {
        if (scan.regimes[i] != Regime::Helmholtz) {
            ++i;
            continue;
        }
        int j = i;
        while (j < n && scan.regimes[j] == Regime::Helmholtz)
            ++j;
        if (j - i > bestLength) {
            bestLength = j - i;
            bestStart = i;
        }
        i = j;
    }
    for (int i = 1; i < n; ++i)
        scan.verdictChanges += (scan.regimes[i] == Regime::Helmholtz) != (scan.regimes[i - 1] == Regime::Helmholtz);
    if (bestStart < 0)
        return scan;
    scan.found = true;
    const int last = bestStart + bestLength - 1;
    scan.lowerBounded = bestStart > 0;
    scan.upperBounded = last + 1 < n;
    scan.lower = scan.lowerBounded ? std::sqrt(scan.forces[bestStart - 1] * scan.forces[bestStart]) : scan.forces[0];
    scan.upper = scan.upperBounded ? std::sqrt(scan.forces[last] * scan.forces[last + 1]) : scan.forces[last];
    return scan;
}

BandScan scanHelmholtzBand(const BowedStringSetup& setup, const BandScanSettings& settings,
                           const std::function<void()>& onCellDone)
{
    std::vector<double> forces = geometricForces(settings.minForce, settings.maxForce, settings.forces);
    std::vector<HeldBowing> bowings(forces.size());
    for (std::size_t i = 0; i < forces.size(); ++i) {
        bowings[i].force = forces[i];
        bowings[i].speed = settings.speed;
    }
    const std::vector<SteadyState> results = measureSteadyStates(setup, bowings, settings.window, {}, {}, settings.threads,
                                                                 [&](std::size_t count) {
                                                                     if (onCellDone)
                                                                         for (std::size_t c = 0; c < count; ++c)
                                                                             onCellDone();
                                                                 });
    std::vector<Regime> regimes;
    for (const SteadyState& r : results)
        regimes.push_back(r.metrics.regime);
    return bandFromVerdicts(std::move(forces), std::move(regimes));
}

} // namespace arco
