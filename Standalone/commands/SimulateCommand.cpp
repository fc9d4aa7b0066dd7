// arco simulate: render a held bowed note, write the bridge force as a WAV, print its diagnostics.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "commands/Commands.h"
#include "commands/OptionParsing.h"
#include "io/CsvWriter.h"
#include "io/OutputSet.h"
#include "io/WavWriter.h"
#include "render/HeldNote.h"

namespace arco::cli {

namespace {

struct SimulateOptions {
    HeldNoteOptions note;
    std::string out = "arco-demo.wav";
    std::string csv;
    bool json = false;
};

int runSimulate(const SimulateOptions& options)
{
    // Validate everything before any work starts, so a bad value costs nothing and leaves nothing.
    const HeldNoteOptions& o = options.note;
    const HeldNotePlan plan = planHeldNote(o);
    const BowedStringSetup& setup = plan.setup;
    const HeldBowing& bowing = plan.bowing;
    OutputSet outputs;
    AtomicFile& wavFile = outputs.add("--out", options.out);
    AtomicFile* csvFile = options.csv.empty() ? nullptr : &outputs.add("--csv", options.csv);

    const HeldNoteResult result = runHeldNote(plan);
    const Trace& trace = result.trace;
    const StickSlipMetrics& m = result.metrics;
    const double eps = plan.tolerance;

    const WavWriteResult wav = writeWav(wavFile, trace.bridgeForce, result.sampleRate);
    if (csvFile) {
        CsvWriter csv(*csvFile, {"sample", "time_s", "v_rel_m_per_s", "bow_displacement_m", "friction_force_N",
                              "bridge_force_N", "phase"});
        for (std::size_t i = 0; i < trace.size(); ++i)
            csv.textRow({std::to_string(i), number(static_cast<double>(i) / result.sampleRate),
                     formatCsvNumber(trace.relativeVelocity[i]), formatCsvNumber(trace.bowDisplacement[i]),
                     formatCsvNumber(trace.frictionForce[i]), formatCsvNumber(trace.bridgeForce[i]),
                     contactPhaseName(trace.phase[i])});
        csv.close();
    }
    outputs.commitAll();
    std::FILE* report = outputs.reportStream();

    const ContactCounters& c = result.counters;
    const double itersPerSolve = c.solves ? static_cast<double>(c.iterations) / c.solves : 0.0;
    if (options.json) {
        nlohmann::json j;
        j["string"] = std::string(1, setup.geometry.string.name);
        j["semitones"] = setup.geometry.semitones;
        j["f0_hz"] = result.f0;
        j["sample_rate_hz"] = result.sampleRate;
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
        j["wav"] = {{"path", options.out}, {"gain", wav.gain}, {"gain_capped", wav.gainCapped},
                    {"file_sample_rate_hz", wav.fileSampleRate}};
        if (!options.csv.empty())
            j["csv"] = options.csv;
        std::fprintf(report, "%s\n", j.dump(2).c_str());
        return 0;
    }
    std::fprintf(report, "string %c%s  f0 %.3f Hz  fs %.1f Hz  beta %.4g\n", setup.geometry.string.name,
                o.note.empty() ? " (open)" : (" stopped at " + o.note).c_str(), result.f0, result.sampleRate, o.beta);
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
    std::fprintf(report, "wrote    %s (24-bit, %d Hz, gain %.4g)%s%s\n", options.out.c_str(), wav.fileSampleRate, wav.gain,
                options.csv.empty() ? "" : ", ", options.csv.c_str());
    if (wav.gainCapped)
        std::fprintf(report, "note     the bridge force peaks at %.3g N, too quiet to normalise: written at the gain cap, "
                             "%.1f dBFS, so near-silence or numerical noise is not raised to full scale\n",
                     wav.inputPeak, 20.0 * std::log10(wav.inputPeak * wav.gain));
    return 0;
}

} // namespace

void registerSimulate(CLI::App& app, int& exitCode)
{
    auto options = std::make_shared<SimulateOptions>();
    HeldNoteOptions* o = &options->note;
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
    sub->add_option("--out", options->out, "WAV file for the bridge force (normalised, 24-bit)")->capture_default_str();
    sub->add_option("--csv", options->csv, "Per-sample trace: v_rel, bow-point displacement, friction force, stick/slip");
    sub->add_flag("--json", options->json, "Print the diagnostics as JSON");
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
    sub->callback([options, &exitCode] { exitCode = runSimulate(*options); });
}

} // namespace arco::cli
