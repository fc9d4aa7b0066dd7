#pragma once
// `arco simulate` as a function: a held bowed note on one string, checked option by option, rendered
// and measured over an analysis window at its end. The command and the Python module (Python/) both
// call it, so they refuse the same arguments with the same messages and print the same numbers.

#include <cstddef>
#include <optional>
#include <string>

#include "diagnostics/StickSlipAnalysis.h"
#include "physics/BowedString.h"
#include "simulation/Render.h"

namespace arco::cli {

// The options of `arco simulate` that shape the note and its measurement (the files it writes are
// the command's own).
struct HeldNoteOptions {
    std::string string = "A";
    std::string note;                  // stopped note on that string ("C5"); empty: the open string
    double force = 1.5;                // N, contact force, unless frogForce is given
    std::optional<double> frogForce;   // N: F_N = alpha(s) F_frog with s advancing
    double alphaTip = 0.5;
    double strokeStart = 0.0;
    double speed = 0.30;
    double beta = kDefaultBeta;
    double seconds = 2.0;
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

// Everything checked and resolved, before any work. The error messages name the command's options
// ("--beta must lie in (0, 0.5), got 0.7").
struct HeldNotePlan {
    BowedStringSetup setup;
    HeldBowing bowing;
    double tolerance = 0.0;  // epsilon at this bow speed, m/s
    double seconds = 0.0;    // the whole render
    double window = 0.0;     // the analysis window at its end, in `unit`
    std::string windowUnit;
    AnalysisWindow::Unit unit = AnalysisWindow::Unit::Seconds;
};

// Throws std::invalid_argument naming the option and the value.
HeldNotePlan planHeldNote(const HeldNoteOptions& options);

struct HeldNoteResult {
    Trace trace;
    StickSlipMetrics metrics;  // over the window
    ContactCounters counters;
    double f0 = 0.0;           // Hz, the string's nominal fundamental
    double sampleRate = 0.0;   // Hz, the string's own rate
};

// Renders and measures. Throws std::invalid_argument naming --window, before rendering, when the
// window does not fit in the render (that needs the string's rate), and std::runtime_error if the
// simulation produced a non-finite sample.
HeldNoteResult runHeldNote(const HeldNotePlan& plan);

const char* contactPhaseName(ContactPhase phase);  // stick, slip+, slip-

} // namespace arco::cli
