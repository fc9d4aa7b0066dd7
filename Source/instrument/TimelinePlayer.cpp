#include "instrument/TimelinePlayer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace arco {

void eventsInBlock(const Timeline& timeline, std::size_t& cursor, std::int64_t from, int count,
                   std::vector<InstrumentEvent>& out)
{
    out.clear();
    const std::int64_t to = from + count;
    while (cursor < timeline.events.size() && timeline.events[cursor].sample < to) {
        InstrumentEvent e = timeline.events[cursor].event;
        // An event before the block (never, for a sorted timeline that is walked from 0) plays at its start.
        e.offset = static_cast<int>(std::max<std::int64_t>(0, timeline.events[cursor].sample - from));
        out.push_back(e);
        ++cursor;
    }
}


std::int64_t renderLength(const Timeline& timeline, double sampleRate, double tailSeconds)
{
    return timeline.endSample + std::llround(tailSeconds * sampleRate);
}

RenderStats renderTimeline(Instrument& instrument, const Timeline& timeline, const RenderSettings& settings,
                           RenderSink& sink, const std::function<void(std::int64_t, std::int64_t)>& progress)
{
    const auto start = std::chrono::steady_clock::now();
    RenderStats stats;
    stats.sampleRate = instrument.sampleRate();
    const std::int64_t total = renderLength(timeline, stats.sampleRate, settings.tailSeconds);
    const int block = std::max(1, settings.blockSize);

    std::vector<float> mix(static_cast<std::size_t>(block));
    std::array<std::vector<float>, kStringCount> stemBuffers;
    std::array<float*, kStringCount> stemPointers{};
    std::span<float* const> stems;
    if (settings.stems) {
        for (int s = 0; s < kStringCount; ++s) {
            stemBuffers[s].assign(static_cast<std::size_t>(block), 0.0f);
            stemPointers[s] = stemBuffers[s].data();
        }
        stems = stemPointers;
    }
    std::vector<InstrumentEvent> events;
    events.reserve(1024);
    std::size_t cursor = 0;
    StepReport report;
    std::uint32_t droppedBefore = 0;
    {
        InstrumentMeters m;
        instrument.meters().read(m);
        droppedBefore = m.droppedStepReports;
    }

    const bool untilQuiet = std::isfinite(settings.tailFloorDb);
    const double floor = untilQuiet ? std::pow(10.0, settings.tailFloorDb / 20.0) : 0.0;
    const auto quietNeeded = static_cast<std::int64_t>(std::llround(kQuietTailSeconds * stats.sampleRate));
    std::int64_t quiet = 0, done = 0;
    while (done < total) {
        const int count = static_cast<int>(std::min<std::int64_t>(block, total - done));
        eventsInBlock(timeline, cursor, done, count, events);
        instrument.process(mix.data(), count, events, stems);
        double blockPeak = 0.0;
        for (int i = 0; i < count; ++i) {
            const float x = mix[static_cast<std::size_t>(i)];
            if (!std::isfinite(x))
                ++stats.nonFiniteSamples;
            else
                blockPeak = std::max(blockPeak, static_cast<double>(std::abs(x)));
        }
        stats.peak = std::max(stats.peak, blockPeak);
        std::array<const float*, kStringCount> constStems{};
        for (int s = 0; s < kStringCount; ++s)
            constStems[s] = stemPointers[s];
        sink.block(mix.data(), settings.stems ? std::span<const float* const>(constStems) : std::span<const float* const>(),
                   count);
        while (instrument.stepReports().pop(report))
            stats.steps.push_back(report);
        done += count;
        if (progress)
            progress(done, total);
        if (untilQuiet && done > timeline.endSample) {
            quiet = blockPeak < floor ? quiet + count : 0;
            if (quiet >= quietNeeded)
                break;  // the ring-down is over
        }
    }
    InstrumentMeters m;
    instrument.meters().read(m);
    stats.droppedStepReports = m.droppedStepReports - droppedBefore;
    stats.samples = done;
    stats.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

void MemorySink::block(const float* samples, std::span<const float* const> stemBlocks, int count)
{
    mix.insert(mix.end(), samples, samples + count);
    for (std::size_t s = 0; s < stemBlocks.size() && s < stems.size(); ++s)
        stems[s].insert(stems[s].end(), stemBlocks[s], stemBlocks[s] + count);
}

} // namespace arco
