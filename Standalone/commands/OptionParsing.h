#pragma once
// Small helpers shared by the commands: turning option words into engine enums, with errors that
// name the bad value.

#include <cstdio>
#include <stdexcept>
#include <string>

#include "diagnostics/StickSlipAnalysis.h"
#include "physics/ContactSolver.h"
#include "physics/BowedString.h"
#include "simulation/Render.h"

namespace arco::cli {

inline AnalysisWindow::Unit parseWindowUnit(const std::string& word)
{
    if (word == "seconds")
        return AnalysisWindow::Unit::Seconds;
    if (word == "periods")
        return AnalysisWindow::Unit::Periods;
    throw std::invalid_argument("window unit must be 'seconds' or 'periods', got '" + word + "'");
}

inline PhaseRule parsePhaseRule(const std::string& word)
{
    if (word == "branch")
        return PhaseRule::Branch;
    if (word == "tolerance")
        return PhaseRule::Tolerance;
    throw std::invalid_argument("phase rule must be 'branch' or 'tolerance', got '" + word + "'");
}

inline BowOnset::Kind parseOnset(const std::string& word)
{
    if (word == "step")
        return BowOnset::Kind::Step;
    if (word == "ramp")
        return BowOnset::Kind::Ramp;
    throw std::invalid_argument("onset must be 'step' or 'ramp', got '" + word + "'");
}

inline ContactMode parseContact(const std::string& word)
{
    if (word == "implicit")
        return ContactMode::Implicit;
    if (word == "explicit")
        return ContactMode::Explicit;
    throw std::invalid_argument("contact must be 'implicit' or 'explicit', got '" + word + "'");
}

inline StickTolerance::Mode parseToleranceMode(const std::string& word)
{
    if (word == "absolute")
        return StickTolerance::Mode::Absolute;
    if (word == "proportional")
        return StickTolerance::Mode::ProportionalToBowSpeed;
    throw std::invalid_argument("tolerance mode must be 'absolute' or 'proportional', got '" + word + "'");
}

// Inclusive range check; the message names the option, the range and the value given.
inline void requireRange(const std::string& option, double value, double lo, double hi, const std::string& unit = "");

// --onset and --ramp-ms together. The ramp length is checked even with a step onset, so a bad value
// (nan, -1) is refused wherever it is given instead of passing unnoticed until someone uses it.
inline BowOnset parseOnsetOptions(const std::string& onset, double rampMs)
{
    BowOnset result;
    result.kind = parseOnset(onset);
    requireRange("--ramp-ms", rampMs, 0.0, 10000.0, "ms");
    result.rampSeconds = rampMs * 1e-3;
    return result;
}

// A number as a person would write it: 0.3, 1.5, 1e-05.
inline std::string number(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    return buffer;
}

inline void requireRange(const std::string& option, double value, double lo, double hi, const std::string& unit)
{
    if (!(value >= lo && value <= hi))
        throw std::invalid_argument(option + " must be in [" + number(lo) + ", " + number(hi) + "]" +
                                    (unit.empty() ? "" : " " + unit) + ", got " + number(value));
}

} // namespace arco::cli
