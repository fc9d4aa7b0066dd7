// arco reproduce validation: the paper's four validation checks, paper value beside measured value.

#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands/CommonOptions.h"
#include "commands/ControllerFactory.h"
#include "commands/OptionParsing.h"
#include "commands/ReproduceShared.h"
#include "report/Progress.h"
#include "experiments/Validation.h"
#include "report/ResultReport.h"

namespace arco::cli {

void printTable(const ResultTable& rows, bool json)
{
    if (json)
        std::printf("%s\n", formatResultJson(rows).c_str());
    else
        std::printf("%s", formatResultTable(rows).c_str());
}

namespace {

struct ValidationOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    std::string onset = "step";
    double rampMs = 10.0;
    std::string phaseRule = "branch";
    ValidationProtocol protocol;
};

int runValidationCommand(ValidationOptions o)
{
    o.protocol.onset = parseOnsetOptions(o.onset, o.rampMs);
    o.protocol.phaseRule = parsePhaseRule(o.phaseRule);
    o.protocol.threads = o.threads;
    requireRange("--ref-settle", o.protocol.referenceSettleSeconds, 0.0, 60.0, "s");
    requireRange("--ref-window", o.protocol.referenceWindowSeconds, 0.01, 60.0, "s");
    requireRange("--midband-settle", o.protocol.midBandSettlePeriods, 0.0, 1e5, "periods");
    requireRange("--midband-window", o.protocol.midBandWindowPeriods, 2.0, 1e5, "periods");
    Progress progress("reproduce validation", 8, !o.quiet);
    int reported = 0;
    const ResultTable rows = runValidation(o.protocol, [&](int done, int, const std::string&) {
        progress.advance(static_cast<std::size_t>(done - reported));
        reported = done;
    });
    progress.finish();
    printTable(rows, o.json);
    return 0;
}

} // namespace

void registerReproduceValidation(CLI::App& reproduce_, int& exitCode)
{
    CLI::App* reproduce = &reproduce_;
    auto v = std::make_shared<ValidationOptions>();
    CLI::App* validation = reproduce->add_subcommand(
        "validation", "The four validation checks: free vibration, reference point and flattening, explicit contact, "
                      "four strings at mid-band, stopped-position invariance");
    validation->add_flag("--json", v->json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    addThreadsOption(validation, v->threads);
    validation->add_flag("--quiet", v->quiet, "No progress on stderr");
    validation->add_option("--onset", v->onset, "How the bow starts: step (full force and speed at once) or ramp")->capture_default_str();
    validation->add_option("--ramp-ms", v->rampMs, "Ramp length with --onset ramp, ms")->capture_default_str();
    validation->add_option("--phase-rule", v->phaseRule, "Root selection: branch or tolerance")->capture_default_str();
    validation->add_option("--ref-settle", v->protocol.referenceSettleSeconds, "Reference point: settling, s")
        ->capture_default_str();
    validation->add_option("--ref-window", v->protocol.referenceWindowSeconds, "Reference point: analysis window, s")
        ->capture_default_str();
    validation->add_option("--midband-settle", v->protocol.midBandSettlePeriods, "Mid-band runs: settling, periods")
        ->capture_default_str();
    validation->add_option("--midband-window", v->protocol.midBandWindowPeriods, "Mid-band runs: window, periods")
        ->capture_default_str();
    validation->callback([v, &exitCode] { exitCode = runValidationCommand(*v); });

}

} // namespace arco::cli
