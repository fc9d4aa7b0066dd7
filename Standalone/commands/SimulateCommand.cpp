// arco simulate: render a held bowed note, write the bridge force as a WAV, print its diagnostics.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "simulation/Render.h"
#include "commands/Commands.h"
#include "commands/OptionParsing.h"
#include "io/CsvWriter.h"
#include "io/OutputSet.h"
#include "io/WavWriter.h"

namespace arco::cli {

namespace {

struct SimulateOptions {
    std::string string = "A";
    std::string note;
    double force = 1.5;
    std::optional<double> frogForce;
    double alphaTip = 0.5;
    double strokeStart = 0.0;
    double speed = 0.30;
    double beta = kDefaultBeta;
    double seconds = 2.0;
    std::string out = "arco-demo.wav";
    std::string csv;
    bool json = false;
    double window = 0.5;
    std::string windowUnit = "seconds";
    double tolerance = 1e-3;
    std::string toleranceMode = "absolute";
    std::string contact = "implicit";
    std::string phaseRule = "branch";
    std::string onset = "step";
    double rampMs = 10.0;
    double frictionScale = 1.0;
};

const char* phaseName(ContactPhase p)
{
    return p == ContactPhase::Stick ? "stick" : (p == ContactPhase::SlipPositive ? "slip+" : "slip-");
}

int runSimulate(const SimulateOptions& o)
{
    // Validate everything before any work starts, so a bad value costs nothing and leaves nothing.
    BowedStringSetup setup;
    setup.geometry.string = openString(o.string);
    if (!o.note.empty())
        setup.geometry.semitones = semitonesAbove(setup.geometry.string, o.note);
    if (!(o.beta > 0.0 && o.beta < 0.5))
        throw std::invalid_argument("--beta must lie in (0, 0.5), got " + number(o.beta));
    setup.geometry.beta = o.beta;
    setup.contact = parseContact(o.contact);
    setup.solver.phaseRule = parsePhaseRule(o.phaseRule);
    requireRange("--friction-scale", o.frictionScale, 0.0, 10.0);
    setup.frictionScale = o.frictionScale;
    requireRange("--seconds", o.seconds, 1e-3, kMaxRenderSeconds, "s");
    requireRange("--speed", o.speed, -kMaxBowSpeed, kMaxBowSpeed, "m/s");
    HeldBowing bowing;
    if (o.frogForce) {
        requireRange("--frog-force", *o.frogForce, 0.0, kMaxContactForce, "N");
        requireRange("--alpha-tip", o.alphaTip, 0.0, 1.0);
        requireRange("--stroke-start", o.strokeStart, 0.0, 1.0);
        bowing.force = *o.frogForce;
        bowing.atFrog = true;
        bowing.stroke.alphaTip = o.alphaTip;
        bowing.stroke.position = o.strokeStart;
    } else {
        requireRange("--force", o.force, 0.0, kMaxContactForce, "N");
        bowing.force = o.force;
    }
    bowing.speed = o.speed;
    bowing.onset = parseOnsetOptions(o.onset, o.rampMs);
    StickTolerance tolerance;
    tolerance.mode = parseToleranceMode(o.toleranceMode);
    requireRange("--tolerance", o.tolerance, 1e-9, 1.0, "m/s");
    tolerance.absolute = o.tolerance;
    const AnalysisWindow::Unit unit = parseWindowUnit(o.windowUnit);
    if (!(o.window > 0.0))
        throw std::invalid_argument("--window must be positive, got " + number(o.window));
    OutputSet outputs;
    AtomicFile& wavFile = outputs.add("--out", o.out);
    AtomicFile* csvFile = o.csv.empty() ? nullptr : &outputs.add("--csv", o.csv);

    BowedString string(setup);
    const StringScheme& scheme = string.scheme();
    const auto total = static_cast<std::size_t>(std::llround(o.seconds * scheme.sampleRate));
    const double windowSamplesD = unit == AnalysisWindow::Unit::Seconds ? o.window * scheme.sampleRate
                                                                         : o.window * scheme.sampleRate / scheme.f0;
    const auto windowSamples = static_cast<std::size_t>(std::llround(windowSamplesD));
    if (windowSamples < 2 || windowSamples > total)
        throw std::invalid_argument("--window " + number(o.window) + " " + o.windowUnit +
                                    " does not fit in a render of " + number(o.seconds) + " s");

    const Trace trace = renderHeld(string, bowing, total);
    for (double x : trace.bridgeForce)
        if (!std::isfinite(x))
            throw std::runtime_error("the simulation produced a non-finite sample (please report this)");

    Trace window;
    window.sampleRate = trace.sampleRate;
    const std::size_t from = total - windowSamples;
    window.relativeVelocity.assign(trace.relativeVelocity.begin() + from, trace.relativeVelocity.end());
    window.bowDisplacement.assign(trace.bowDisplacement.begin() + from, trace.bowDisplacement.end());
    const double eps = tolerance.at(o.speed);
    const StickSlipMetrics m = analyseTrace(window, scheme.f0, eps);

    const WavWriteResult wav = writeWav(wavFile, trace.bridgeForce, scheme.sampleRate);
    if (csvFile) {
        CsvWriter csv(*csvFile, {"sample", "time_s", "v_rel_m_per_s", "bow_displacement_m", "friction_force_N",
                              "bridge_force_N", "phase"});
        for (std::size_t i = 0; i < trace.size(); ++i)
            csv.textRow({std::to_string(i), number(static_cast<double>(i) / scheme.sampleRate),
                     formatCsvNumber(trace.relativeVelocity[i]), formatCsvNumber(trace.bowDisplacement[i]),
                     formatCsvNumber(trace.frictionForce[i]), formatCsvNumber(trace.bridgeForce[i]),
                     phaseName(trace.phase[i])});
        csv.close();
    }
    outputs.commitAll();
    std::FILE* report = outputs.reportStream();

    const ContactCounters& c = string.counters();
    const double itersPerSolve = c.solves ? static_cast<double>(c.iterations) / c.solves : 0.0;
    if (o.json) {
        nlohmann::json j;
        j["string"] = std::string(1, setup.geometry.string.name);
        j["semitones"] = setup.geometry.semitones;
        j["f0_hz"] = scheme.f0;
        j["sample_rate_hz"] = scheme.sampleRate;
        j["contact_force_n"] = bowing.atFrog ? nlohmann::json() : nlohmann::json(bowing.force);
        j["frog_force_n"] = bowing.atFrog ? nlohmann::json(bowing.force) : nlohmann::json();
        j["bow_speed_m_per_s"] = o.speed;
        j["beta"] = o.beta;
        j["seconds"] = o.seconds;
        j["window_seconds"] = m.windowSeconds;
        j["tolerance_m_per_s"] = eps;
        auto finiteOrNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
        j["stick_fraction"] = m.stickFraction;
        j["slip_onsets"] = m.slipOnsets;
        j["slip_frequency_hz"] = finiteOrNull(m.slipFrequency);
        j["jitter"] = finiteOrNull(m.jitter);
        j["slips_per_period"] = m.slipsPerPeriod;
        j["displacement_pp_m"] = m.displacementPeakToPeak;
        j["regime"] = std::string(regimeId(m.regime));
        j["solver"] = {{"iterations_per_solve", itersPerSolve}, {"bisections", c.bisections}, {"capped", c.capped}};
        j["wav"] = {{"path", o.out}, {"gain", wav.gain}, {"gain_capped", wav.gainCapped},
                    {"file_sample_rate_hz", wav.fileSampleRate}};
        if (!o.csv.empty())
            j["csv"] = o.csv;
        std::fprintf(report, "%s\n", j.dump(2).c_str());
        return 0;
    }
    std::fprintf(report, "string %c%s  f0 %.3f Hz  fs %.1f Hz  beta %.4g\n", setup.geometry.string.name,
                o.note.empty() ? " (open)" : (" stopped at " + o.note).c_str(), scheme.f0, scheme.sampleRate, o.beta);
    if (bowing.atFrog)
        std::fprintf(report, "bow      frog force %.4g N (alpha_tip %.3g, from s = %.3g), speed %.4g m/s, %.4g s\n", bowing.force,
                    o.alphaTip, o.strokeStart, o.speed, o.seconds);
    else
        std::fprintf(report, "bow      contact force %.4g N, speed %.4g m/s, %.4g s\n", bowing.force, o.speed, o.seconds);
    std::fprintf(report, "window   last %.4g s, stick tolerance %.3g m/s\n", m.windowSeconds, eps);
    std::fprintf(report, "  stick fraction        %.4f\n", m.stickFraction);
    std::fprintf(report, "  slip onsets           %d\n", m.slipOnsets);
    std::fprintf(report, "  slip frequency        %.4f Hz\n", m.slipFrequency);
    std::fprintf(report, "  jitter                %.3e\n", m.jitter);
    std::fprintf(report, "  slips per period      %.4f\n", m.slipsPerPeriod);
    std::fprintf(report, "  displacement p-p      %.2f um\n", m.displacementPeakToPeak * 1e6);
    std::fprintf(report, "  regime                %s\n", std::string(regimeId(m.regime)).c_str());
    std::fprintf(report, "solver   %.3f iterations per solve, %llu bisections, %llu capped\n", itersPerSolve,
                static_cast<unsigned long long>(c.bisections), static_cast<unsigned long long>(c.capped));
    std::fprintf(report, "wrote    %s (24-bit, %d Hz, gain %.4g)%s%s\n", o.out.c_str(), wav.fileSampleRate, wav.gain,
                o.csv.empty() ? "" : ", ", o.csv.c_str());
    if (wav.gainCapped)
        std::fprintf(report, "note     the bridge force peaks at %.3g N, too quiet to normalise: written at the gain cap, "
                             "%.1f dBFS, so near-silence or numerical noise is not raised to full scale\n",
                     wav.inputPeak, 20.0 * std::log10(wav.inputPeak * wav.gain));
    return 0;
}

} // namespace

void registerSimulate(CLI::App& app, int& exitCode)
{
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* sub = app.add_subcommand("simulate", "Render a held bowed note to a WAV and print its diagnostics");
    sub->add_option("--string", o->string, "String: G, D, A or E")->capture_default_str();
    sub->add_option("--note", o->note, "Stopped note on that string, e.g. C5 (rigid stop at constant beta)");
    auto* force = sub->add_option("--force", o->force, "Contact force F_N, N")->capture_default_str();
    sub->add_option("--frog-force", o->frogForce, "Frog force instead: F_N = alpha(s) F_frog, s advancing")
        ->excludes(force);
    sub->add_option("--alpha-tip", o->alphaTip, "Transmission factor at the tip (with --frog-force)")->capture_default_str();
    sub->add_option("--stroke-start", o->strokeStart, "Stroke position s at the start, 0 frog .. 1 tip")->capture_default_str();
    sub->add_option("--speed", o->speed, "Bow speed v_b, m/s")->capture_default_str();
    sub->add_option("--beta", o->beta, "Bow position as a fraction of the sounding length, in (0, 0.5)")->capture_default_str();
    sub->add_option("--seconds", o->seconds, "Length of the render, s")->capture_default_str();
    sub->add_option("--out", o->out, "WAV file for the bridge force (normalised, 24-bit)")->capture_default_str();
    sub->add_option("--csv", o->csv, "Per-sample trace: v_rel, bow-point displacement, friction force, stick/slip");
    sub->add_flag("--json", o->json, "Print the diagnostics as JSON");
    sub->add_option("--window", o->window, "Analysis window at the end of the render")->capture_default_str();
    sub->add_option("--window-unit", o->windowUnit, "Window unit: seconds or periods")->capture_default_str();
    sub->add_option("--tolerance", o->tolerance, "Stick tolerance epsilon, m/s")->capture_default_str();
    sub->add_option("--tolerance-mode", o->toleranceMode, "absolute, or proportional (1% of bow speed)")->capture_default_str();
    sub->add_option("--contact", o->contact, "implicit (the paper's scheme) or explicit (lagged; never sticks)")
        ->capture_default_str();
    sub->add_option("--phase-rule", o->phaseRule, "Root selection: branch or tolerance (see docs/protocol.md)")
        ->capture_default_str();
    sub->add_option("--onset", o->onset, "How the bow starts: step (full force and speed at once) or ramp")->capture_default_str();
    sub->add_option("--ramp-ms", o->rampMs, "Bow-speed ramp length with --onset ramp, ms")->capture_default_str();
    sub->add_option("--friction-scale", o->frictionScale, "Scales a1 and a2 of the friction curve (rosin)")
        ->capture_default_str();
    sub->callback([o, &exitCode] { exitCode = runSimulate(*o); });
}

} // namespace arco::cli
