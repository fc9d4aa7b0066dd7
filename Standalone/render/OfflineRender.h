#pragma once
// The render of a timeline through the instrument (instrument/TimelinePlayer.h, shared with the
// plugin's host tests), and what the command line says about one.

#include <array>
#include <vector>

#include "instrument/Instrument.h"
#include "render/Timeline.h"

namespace arco::cli {

using arco::MemorySink;
using arco::renderLength;
using arco::RenderSettings;
using arco::RenderSink;
using arco::RenderStats;
using arco::renderTimeline;

// Summary of a render (StepStream.h sums it): per string mean eta and Helmholtz share over the steps the bow was on it.
struct StringSummary {
    std::size_t bowedSteps = 0;
    double meanStickFraction = 0.0;  // NaN when never bowed
    double helmholtzShare = 0.0;     // NaN when never bowed
};
struct RenderSummary {
    std::array<StringSummary, kStringCount> strings;
    double meanCepstralPeakProminence = 0.0;  // over bowed steps that carry one (not 0); NaN when none
};
// A step counts as bowed when its command moves the bow with some force.
bool bowedStep(const StepReport& step);

} // namespace arco::cli
