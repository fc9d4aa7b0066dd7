// arco.episode: `arco episode` (one bow stroke under a controller from one of the paper's starts).

#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "Bindings.h"
#include "commands/ControllerFactory.h"
#include "commands/ResearchRuns.h"

namespace arco::python {

namespace {

py::dict episode(const std::string& string, const std::string& controller, const std::string& start,
                 std::optional<std::string> map, double stepMs, double rateScale, double alphaTip, int maxSteps)
{
    cli::EpisodeRequestOptions o;
    o.string = string;
    o.start = start;
    o.stepMs = stepMs;
    o.rateScale = rateScale;
    o.alphaTip = alphaTip;
    o.maxSteps = maxSteps;
    const cli::EpisodeRequest request = cli::planEpisode(o);
    cli::ControllerChoice choice = cli::makeController(controller, request.setup, map.value_or(""));

    ComputeInterval interval;
    const EpisodeRecord e = computeWithoutGil(
        interval, [&] { return runEpisode(request.setup, *choice.controller, request.start, request.options); });

    // The same columns, under the same names, as `arco episode --csv`.
    using R = ControlStepRecord;
    const std::vector<R>& rows = e.steps;
    py::dict steps;
    steps["step"] = column(rows, &R::step);
    steps["s"] = column(rows, &R::strokePosition);
    steps["frog_force_n"] = column(rows, &R::frogForce);
    steps["contact_force_n"] = column(rows, &R::contactForce);
    steps["bow_speed_m_per_s"] = column(rows, &R::bowSpeed);
    steps["overridden"] = column(rows, &R::overridden);
    steps["regime"] = column(rows, &R::regime);
    steps["stick_fraction"] = column(rows, &R::stickFraction);
    steps["slip_frequency_hz"] = column(rows, &R::slipFrequency);
    steps["amplitude_m"] = column(rows, &R::amplitude);
    steps["d_frog_force_n"] = column(rows, &R::frogForceIncrement);
    steps["d_bow_speed_m_per_s"] = column(rows, &R::bowSpeedIncrement);
    steps["non_finite_decision"] = column(rows, &R::nonFiniteDecision);

    // The score as `arco episode --json` prints it.
    const EpisodeSummary& summary = e.summary;
    py::dict score;
    score["steps"] = summary.steps;
    score["helmholtz_percent"] = summary.helmholtzPercent;
    score["mean_stick_fraction"] = summary.meanStickFraction;
    score["completed"] = summary.completed;
    score["final_s"] = summary.finalPosition;
    score["non_finite_decisions"] = summary.nonFiniteDecisions;

    py::dict result;
    result["string"] = std::string(1, e.string);
    result["controller"] = choice.description;
    result["start"] = start;
    result["steps"] = steps;
    result["score"] = score;
    result["compute_interval"] = interval.tuple();
    return result;
}

} // namespace

void bindEpisode(py::module_& m)
{
    const cli::EpisodeRequestOptions d;
    m.def("episode", &episode,
          "One bow stroke under a controller, as `arco episode`: a dict with 'steps' (the per-step record, a dict of "
          "arrays named like the --csv columns) and 'score' (as --json prints it).\n"
          "controller: 'lookup' (the map teacher), 'hold', or the path of a trained model (.json).",
          py::arg("string") = d.string, py::arg("controller") = "lookup", py::arg("start") = d.start, py::kw_only(),
          py::arg("map") = py::none(), py::arg("step_ms") = d.stepMs, py::arg("rate_scale") = d.rateScale,
          py::arg("alpha_tip") = d.alphaTip, py::arg("max_steps") = d.maxSteps);
}

} // namespace arco::python
