// arco.simulate: `arco simulate` (a held bowed note and its stick-slip diagnostics) from Python.

#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "Bindings.h"
#include "render/HeldNote.h"

namespace arco::python {

namespace {

struct Simulation {
    py::array_t<double> bridgeForce, relativeVelocity, bowDisplacement, frictionForce;
    double sampleRate = 0.0, f0 = 0.0, tolerance = 0.0, windowSeconds = 0.0;
    double stickFraction = 0.0, slipFrequency = 0.0, jitter = 0.0, slipsPerPeriod = 0.0, displacementPeakToPeak = 0.0;
    int slipOnsets = 0;
    std::string regime;
    py::tuple computeInterval;
};

Simulation simulate(const std::string& string, double force, double speed, double beta, double seconds,
                    std::optional<std::string> note, std::optional<double> frogForce, double alphaTip, double strokeStart,
                    double window, const std::string& windowUnit, double tolerance, const std::string& toleranceMode,
                    const std::string& contact, const std::string& phaseRule, const std::string& onset, double rampMs,
                    double frictionScale)
{
    cli::HeldNoteOptions o;
    o.string = string;
    o.note = note.value_or("");
    o.force = force;
    o.frogForce = frogForce;
    o.alphaTip = alphaTip;
    o.strokeStart = strokeStart;
    o.speed = speed;
    o.beta = beta;
    o.seconds = seconds;
    o.window = window;
    o.windowUnit = windowUnit;
    o.tolerance = tolerance;
    o.toleranceMode = toleranceMode;
    o.contact = contact;
    o.phaseRule = phaseRule;
    o.onset = onset;
    o.rampMs = rampMs;
    o.frictionScale = frictionScale;
    const cli::HeldNotePlan plan = cli::planHeldNote(o);  // with the GIL: it only checks

    ComputeInterval interval;
    cli::HeldNoteResult r = computeWithoutGil(interval, [&] { return cli::runHeldNote(plan); });
    Simulation s;
    s.bridgeForce = toArray(std::move(r.trace.bridgeForce));
    s.relativeVelocity = toArray(std::move(r.trace.relativeVelocity));
    s.bowDisplacement = toArray(std::move(r.trace.bowDisplacement));
    s.frictionForce = toArray(std::move(r.trace.frictionForce));
    s.sampleRate = r.sampleRate;
    s.f0 = r.f0;
    s.tolerance = plan.tolerance;
    s.windowSeconds = r.metrics.windowSeconds;
    s.stickFraction = r.metrics.stickFraction;
    s.slipOnsets = r.metrics.slipOnsets;
    s.slipFrequency = r.metrics.slipFrequency;
    s.jitter = r.metrics.jitter;
    s.slipsPerPeriod = r.metrics.slipsPerPeriod;
    s.displacementPeakToPeak = r.metrics.displacementPeakToPeak;
    s.regime = std::string(regimeId(r.metrics.regime));
    s.computeInterval = interval.tuple();
    return s;
}

} // namespace

void bindSimulate(py::module_& m)
{
    py::class_<Simulation>(m, "Simulation", "A held bowed note: its per-sample traces at the string's rate and the "
                                            "stick-slip diagnostics of the window at its end (as arco simulate --json)")
        .def_readonly("bridge_force", &Simulation::bridgeForce, "float64 array, N, at sample_rate")
        .def_readonly("relative_velocity", &Simulation::relativeVelocity, "float64 array, v_rel at the bow, m/s")
        .def_readonly("bow_displacement", &Simulation::bowDisplacement, "float64 array, bow-point displacement, m")
        .def_readonly("friction_force", &Simulation::frictionForce, "float64 array, N")
        .def_readonly("sample_rate", &Simulation::sampleRate, "the string's own rate, Hz")
        .def_readonly("f0", &Simulation::f0, "nominal fundamental, Hz")
        .def_readonly("tolerance", &Simulation::tolerance, "stick tolerance epsilon, m/s")
        .def_readonly("window_seconds", &Simulation::windowSeconds)
        .def_readonly("stick_fraction", &Simulation::stickFraction)
        .def_readonly("slip_onsets", &Simulation::slipOnsets)
        .def_readonly("slip_frequency", &Simulation::slipFrequency, "Hz; nan with fewer than two slips")
        .def_readonly("jitter", &Simulation::jitter, "nan with fewer than three slips")
        .def_readonly("slips_per_period", &Simulation::slipsPerPeriod)
        .def_readonly("displacement_pp", &Simulation::displacementPeakToPeak, "m")
        .def_readonly("regime", &Simulation::regime, "helmholtz, multiple, raucous, subharmonic, sticking, slipping")
        .def_readonly("compute_interval", &Simulation::computeInterval,
                      "(started, finished) of the computation on time.monotonic()'s clock")
        .def("__repr__", [](const Simulation& s) {
            return "<arco.Simulation " + std::to_string(s.bridgeForce.size()) + " samples at " +
                   std::to_string(s.sampleRate) + " Hz, stick_fraction " + std::to_string(s.stickFraction) + ", " +
                   s.regime + ">";
        });

    const cli::HeldNoteOptions d;
    m.def("simulate", &simulate,
          "A held bowed note on one string: the same numbers as `arco simulate --json` with the same options.\n"
          "Raises ValueError naming the argument when one is out of range.",
          py::arg("string") = d.string, py::arg("force") = d.force, py::arg("speed") = d.speed, py::arg("beta") = d.beta,
          py::arg("seconds") = 0.5, py::arg("note") = py::none(), py::kw_only(), py::arg("frog_force") = py::none(),
          py::arg("alpha_tip") = d.alphaTip, py::arg("stroke_start") = d.strokeStart, py::arg("window") = d.window,
          py::arg("window_unit") = d.windowUnit, py::arg("tolerance") = d.tolerance,
          py::arg("tolerance_mode") = d.toleranceMode, py::arg("contact") = d.contact,
          py::arg("phase_rule") = d.phaseRule, py::arg("onset") = d.onset, py::arg("ramp_ms") = d.rampMs,
          py::arg("friction_scale") = d.frictionScale);
}

} // namespace arco::python
