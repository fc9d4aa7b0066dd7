#include "control/MapGeneration.h"

#include <atomic>

#include "analysis/Parallel.h"
#include "analysis/Render.h"

namespace arco {

AnalysisWindow secondsMapWindow() { return {AnalysisWindow::Unit::Seconds, 0.080, 0.080}; }
AnalysisWindow periodsMapWindow() { return {AnalysisWindow::Unit::Periods, 140.0, 60.0}; }

PlayabilityMap generateMap(const BowedStringSetup& setup, const MapGenerationSettings& settings,
                           const std::function<void(std::size_t, std::size_t)>& progress)
{
    PlayabilityMap map;
    map.string = setup.geometry.string.name;
    map.semitones = setup.geometry.semitones;
    map.beta = setup.geometry.beta;
    map.f0 = makeStringScheme(setup.geometry).f0;
    map.window = settings.window;
    map.tolerance = settings.tolerance;
    map.grid = settings.grid;
    const auto total = static_cast<std::size_t>(map.grid.cellCount());
    map.cells.assign(total, MapCell{});

    StickTolerance tolerance;
    tolerance.absolute = settings.tolerance;
    std::atomic<std::size_t> done{0};
    parallelFor(
        total,
        [&](std::size_t k) {
            const int i = static_cast<int>(k) / map.grid.speeds;
            const int j = static_cast<int>(k) % map.grid.speeds;
            HeldBowing bowing;
            bowing.force = map.grid.force(i);
            bowing.speed = map.grid.speed(j);
            const StickSlipMetrics m = measureSteadyState(setup, bowing, settings.window, tolerance).metrics;
            map.cells[k] = {m.regime, m.stickFraction, m.slipFrequency, m.jitter, m.slipsPerPeriod};
        },
        settings.threads,
        [&] {
            const std::size_t d = ++done;
            if (progress)
                progress(d, total);
        });
    return map;
}

} // namespace arco
