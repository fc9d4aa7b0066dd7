#pragma once
// Renders a timeline through the instrument, block by block, exactly as a host would: events are
// handed to process() at their sample offsets inside each block, so the output does not depend on
// the block size. What comes out goes to a sink (files, memory); every control step's report is
// collected.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "instrument/Instrument.h"
#include "render/Timeline.h"

namespace arco::cli {

struct RenderSettings {
    int blockSize = 512;
    double tailSeconds = 1.5;  // rendered after the timeline's end (at most, when tailFloorDb is set)
    // When finite: the render ends as soon as the output, after the timeline's end, has stayed
    // below this level (dBFS, sample peak) for kQuietTailSeconds; tailSeconds bounds it.
    double tailFloorDb = std::numeric_limits<double>::quiet_NaN();
    bool stems = false;        // ask the instrument for each string's signal too
};

class RenderSink {
public:
    virtual ~RenderSink() = default;
    // `stems` is empty unless RenderSettings::stems; otherwise four pointers (G, D, A, E).
    virtual void block(const float* mix, std::span<const float* const> stems, int count) = 0;
};

struct RenderStats {
    std::int64_t samples = 0;
    double sampleRate = 0.0;
    double peak = 0.0;
    std::uint64_t nonFiniteSamples = 0;
    std::uint32_t droppedStepReports = 0;
    std::vector<StepReport> steps;  // in the order the instrument reported them
    double wallSeconds = 0.0;
};

// The instrument must be prepared (at its sample rate, for settings.blockSize) and at rest.
// `progress` is called after each block with the samples done so far, when given.
RenderStats renderTimeline(Instrument& instrument, const Timeline& timeline, const RenderSettings& settings,
                           RenderSink& sink, const std::function<void(std::int64_t done, std::int64_t total)>& progress = {});

// How long the output must stay below the floor for the ring-down to count as over.
inline constexpr double kQuietTailSeconds = 0.1;

// Samples the render of `timeline` will have at most: its end plus the tail.
std::int64_t renderLength(const Timeline& timeline, double sampleRate, double tailSeconds);

// Keeps everything in memory (tests, benchmarks).
class MemorySink : public RenderSink {
public:
    void block(const float* mix, std::span<const float* const> stems, int count) override;
    std::vector<float> mix;
    std::array<std::vector<float>, kStringCount> stems;
};

// Summary of a render: per string mean eta and Helmholtz share over the steps the bow was on it.
struct StringSummary {
    std::size_t bowedSteps = 0;
    double meanStickFraction = 0.0;  // NaN when never bowed
    double helmholtzShare = 0.0;     // NaN when never bowed
};
struct RenderSummary {
    std::array<StringSummary, kStringCount> strings;
    double meanCepstralPeakProminence = 0.0;  // over bowed steps that carry one (not 0); NaN when none
};
RenderSummary summarise(const std::vector<StepReport>& steps);

// A step counts as bowed when its command moves the bow with some force.
bool bowedStep(const StepReport& step);

} // namespace arco::cli
