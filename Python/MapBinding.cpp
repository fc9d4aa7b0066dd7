// arco.playability_map: `arco map` (the 33 x 33 regime map over contact force and bow speed).

#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "Bindings.h"
#include "commands/ResearchRuns.h"
#include "control/MapFile.h"

namespace arco::python {

namespace {

// Axes and cells as arrays: cells are [force index, speed index], like the paper's figure.
py::dict mapAsDict(const PlayabilityMap& map)
{
    const int nf = map.grid.forces, ns = map.grid.speeds;
    std::vector<double> forces(static_cast<std::size_t>(nf)), speeds(static_cast<std::size_t>(ns));
    for (int i = 0; i < nf; ++i)
        forces[static_cast<std::size_t>(i)] = map.grid.force(i);
    for (int j = 0; j < ns; ++j)
        speeds[static_cast<std::size_t>(j)] = map.grid.speed(j);
    const py::tuple shape = py::make_tuple(nf, ns);
    py::dict d;
    d["string"] = std::string(1, map.string);
    d["semitones"] = map.semitones;
    d["beta"] = map.beta;
    d["f0"] = map.f0;
    d["window"] = windowConventionName(map.window);
    d["tolerance"] = map.tolerance;
    d["force"] = toArray(std::move(forces));
    d["speed"] = toArray(std::move(speeds));
    d["stick_fraction"] = column(map.cells, &MapCell::stickFraction).attr("reshape")(shape);
    d["slip_frequency"] = column(map.cells, &MapCell::slipFrequency).attr("reshape")(shape);
    d["jitter"] = column(map.cells, &MapCell::jitter).attr("reshape")(shape);
    d["slips_per_period"] = column(map.cells, &MapCell::slipsPerPeriod).attr("reshape")(shape);
    d["regime"] = column(map.cells, &MapCell::regime).attr("reshape")(shape);
    return d;
}

py::dict playabilityMap(const std::string& string, const std::string& window, std::optional<std::string> note,
                        double beta, unsigned threads)
{
    cli::MapRequestOptions o;
    o.string = string;
    o.window = window;
    o.note = note.value_or("");
    o.beta = beta;
    o.threads = threads;
    const cli::MapRequest request = cli::planMap(o);
    ComputeInterval interval;
    const PlayabilityMap map = computeWithoutGil(interval, [&] { return generateMap(request.setup, request.settings); });
    py::dict d = mapAsDict(map);
    d["compute_interval"] = interval.tuple();
    return d;
}

py::dict readMap(const std::string& path)
{
    return mapAsDict(loadMap(path));
}

} // namespace

void bindPlayabilityMap(py::module_& m)
{
    const cli::MapRequestOptions d;
    m.def("playability_map", &playabilityMap,
          "Generates a playability map as `arco map` does: a dict with the axes 'force' (N) and 'speed' (m/s), and "
          "the cells 'regime', 'stick_fraction', 'slip_frequency', 'jitter', 'slips_per_period' as arrays of shape "
          "(forces, speeds).",
          py::arg("string") = d.string, py::arg("window") = "seconds", py::arg("note") = py::none(), py::kw_only(),
          py::arg("beta") = d.beta, py::arg("threads") = d.threads);
    m.def("read_map", &readMap, "Reads a map file (arco map's CSV, Resources/maps/) into the dict playability_map returns.",
          py::arg("path"));
}

} // namespace arco::python
