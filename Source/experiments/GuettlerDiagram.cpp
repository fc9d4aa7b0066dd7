#include "experiments/GuettlerDiagram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/StringScheme.h"
#include "simulation/BatchAttack.h"

namespace arco {

namespace {

double uniform(double first, double last, int count, int k)
{
    return count > 1 ? first + (last - first) * k / (count - 1) : first;
}

double median(std::vector<double> values)
{
    if (values.empty())
        return std::numeric_limits<double>::quiet_NaN();
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void requireAxis(const char* name, double first, double last, int count)
{
    if (count < 1)
        throw std::invalid_argument(std::string("Guettler grid: ") + name + " count must be >= 1, got " +
                                    std::to_string(count));
    if (!(first >= 0.0) || !std::isfinite(first) || !std::isfinite(last) || !(last >= first) ||
        (count > 1 && !(last > first)))
        throw std::invalid_argument(std::string("Guettler grid: ") + name + " range must be finite, >= 0 and rising, got [" +
                                    std::to_string(first) + ", " + std::to_string(last) + "]");
}

} // namespace

double GuettlerGrid::acceleration(int i) const { return uniform(accelerationMin, accelerationMax, accelerations, i); }
double GuettlerGrid::force(int j) const { return uniform(forceMin, forceMax, forces, j); }

void checkGuettlerSettings(const GuettlerSettings& s)
{
    requireAxis("acceleration", s.grid.accelerationMin, s.grid.accelerationMax, s.grid.accelerations);
    requireAxis("force", s.grid.forceMin, s.grid.forceMax, s.grid.forces);
    if (!(s.periods > 0.0) || !std::isfinite(s.periods))
        throw std::invalid_argument("Guettler sweep: periods must be finite and > 0, got " + std::to_string(s.periods));
    if (!(s.maxSpeed > 0.0))
        throw std::invalid_argument("Guettler sweep: maximum bow speed must be > 0, got " + std::to_string(s.maxSpeed));
}

GuettlerDiagram measureGuettlerDiagram(const OpenString& string, double beta, const GuettlerSettings& settings,
                                       const std::function<void(std::size_t)>& onDone)
{
    checkGuettlerSettings(settings);
    GuettlerDiagram diagram;
    diagram.string = string;
    diagram.beta = beta;
    diagram.settings = settings;

    BowedStringSetup setup;
    setup.geometry.string = string;
    setup.geometry.beta = beta;
    setup.geometry.gridPoints = settings.gridPoints;
    std::vector<AttackRamp> ramps;
    ramps.reserve(static_cast<std::size_t>(settings.grid.cellCount()));
    for (int j = 0; j < settings.grid.forces; ++j)
        for (int i = 0; i < settings.grid.accelerations; ++i)
            ramps.push_back({settings.grid.force(j), settings.grid.acceleration(i), settings.maxSpeed});
    diagram.cells = measureAttacks(setup, ramps, settings.periods, settings.criteria, settings.threads, onDone);
    return diagram;
}

GuettlerSummary summarizeGuettler(const GuettlerDiagram& d)
{
    GuettlerSummary s;
    const GuettlerGrid& grid = d.settings.grid;
    std::vector<double> ratios, cleanRatios;
    for (int j = 0; j < grid.forces; ++j) {
        for (int i = 0; i < grid.accelerations; ++i) {
            const AttackTransient& cell = d.at(i, j);
            ++s.cells;
            if (!cell.established)
                continue;
            const double ratio = grid.acceleration(i) / grid.force(j);
            ++s.established;
            ratios.push_back(ratio);
            s.worstSlips = std::max(s.worstSlips, cell.slipsBefore);
            s.fewestSlips = s.fewestSlips < 0 ? cell.slipsBefore : std::min(s.fewestSlips, cell.slipsBefore);
            if (cell.slipsBefore == 0) {
                ++s.clean;
                cleanRatios.push_back(ratio);
            }
            s.oneSlip += cell.slipsBefore == 1;
        }
    }
    s.medianRatio = median(ratios);
    s.medianRatioClean = median(cleanRatios);
    return s;
}

} // namespace arco
