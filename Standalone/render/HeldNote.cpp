#include "render/HeldNote.h"

#include <cmath>
#include <stdexcept>

#include "commands/OptionParsing.h"
#include "commands/ResearchRuns.h"

namespace arco::cli {

HeldNotePlan planHeldNote(const HeldNoteOptions& o)
{
    HeldNotePlan plan;
    plan.setup = stringSetup(o.string, o.note, o.beta);
    BowedStringSetup& setup = plan.setup;
    setup.contact = parseContact(o.contact);
    setup.solver.phaseRule = parsePhaseRule(o.phaseRule);
    requireRange("--friction-scale", o.frictionScale, 0.0, 10.0);
    setup.frictionScale = o.frictionScale;
    requireRange("--seconds", o.seconds, 1e-3, kMaxRenderSeconds, "s");
    requireRange("--speed", o.speed, -kMaxBowSpeed, kMaxBowSpeed, "m/s");
    HeldBowing& bowing = plan.bowing;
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
    plan.tolerance = tolerance.at(o.speed);
    plan.seconds = o.seconds;
    plan.window = o.window;
    plan.windowUnit = o.windowUnit;
    plan.unit = parseWindowUnit(o.windowUnit);
    if (!(o.window > 0.0))
        throw std::invalid_argument("--window must be positive, got " + number(o.window));
    return plan;
}

HeldNoteResult runHeldNote(const HeldNotePlan& plan)
{
    BowedString string(plan.setup);
    HeldNoteResult result;
    const StringScheme& scheme = string.scheme();
    result.f0 = scheme.f0;
    result.sampleRate = scheme.sampleRate;
    const auto samples = static_cast<std::size_t>(std::llround(plan.seconds * scheme.sampleRate));
    const double windowLength = plan.unit == AnalysisWindow::Unit::Seconds ? plan.window * scheme.sampleRate
                                                                           : plan.window * scheme.sampleRate / scheme.f0;
    const auto windowSamples = static_cast<std::size_t>(std::llround(windowLength));
    if (windowSamples < 2 || windowSamples > samples)
        throw std::invalid_argument("--window " + number(plan.window) + " " + plan.windowUnit +
                                    " does not fit in a render of " + number(plan.seconds) + " s");
    result.trace = renderHeld(string, plan.bowing, samples);
    for (double x : result.trace.bridgeForce)
        if (!std::isfinite(x))
            throw std::runtime_error("the simulation produced a non-finite sample (please report this)");

    Trace window;
    window.sampleRate = result.trace.sampleRate;
    const std::size_t from = samples - windowSamples;
    window.relativeVelocity.assign(result.trace.relativeVelocity.begin() + static_cast<std::ptrdiff_t>(from),
                                   result.trace.relativeVelocity.end());
    window.bowDisplacement.assign(result.trace.bowDisplacement.begin() + static_cast<std::ptrdiff_t>(from),
                                  result.trace.bowDisplacement.end());
    result.metrics = analyseTrace(window, result.f0, plan.tolerance);
    result.counters = string.counters();
    return result;
}

const char* contactPhaseName(ContactPhase p)
{
    return p == ContactPhase::Stick ? "stick" : (p == ContactPhase::SlipPositive ? "slip+" : "slip-");
}

} // namespace arco::cli
