#include "render/Timeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/MidiFile.h"

namespace arco::cli {

namespace {

// 2^62 samples: far past any bound a caller keeps, and far from llround's overflow.
constexpr double kLargestSample = 4.6e18;

} // namespace

Timeline timelineFromMidi(const MidiFile& file, double sampleRate)
{
    const auto sampleAt = [&](double seconds) {
        const double x = seconds * sampleRate;
        if (!(x < kLargestSample))
            throw std::invalid_argument("a MIDI time of " + std::to_string(seconds) + " s does not fit a sample count");
        return std::llround(x);
    };
    Timeline t;
    t.events.reserve(file.messages.size());
    TempoWalk tempo(file);  // one walk of the tempo map: messages come in tick order
    for (const MidiMessage& m : file.messages) {
        InstrumentEvent e;
        if (!eventFromMidi(m.status, m.data1, m.data2, 0, e))
            continue;
        t.events.push_back({sampleAt(tempo.secondsAt(m.tick)), e, 0, static_cast<std::uint32_t>(t.events.size())});
    }
    // Sorted by tick already; rounding a monotone map keeps the order.
    t.endSample = sampleAt(file.secondsAt(file.endTick));
    if (!t.events.empty())
        t.endSample = std::max(t.endSample, t.events.back().sample);
    return t;
}

TimelineCursor::TimelineCursor(const Timeline& timeline) : timeline_(timeline), ramps_(timeline.ramps) {}

void TimelineCursor::eventsInBlock(std::int64_t from, int count, std::vector<InstrumentEvent>& out, std::size_t limit)
{
    out.clear();
    const std::int64_t to = from + count;
    const auto& events = timeline_.events;
    EventKey ramp;
    while (out.size() < limit) {
        const bool haveRamp = ramps_.peek(to, ramp);
        const bool haveEvent = next_ < events.size() && events[next_].sample < to;
        if (!haveRamp && !haveEvent)
            break;
        const bool takeEvent =
            haveEvent && (!haveRamp || !(ramp < EventKey{events[next_].sample, events[next_].rank, events[next_].origin, 0}));
        InstrumentEvent e;
        std::int64_t sample = 0;
        if (takeEvent) {
            e = events[next_].event;
            sample = events[next_].sample;
            ++next_;
        } else {
            e = ramps_.pop();
            sample = ramp.sample;
        }
        // An event before the block (never, for a sorted timeline walked from 0 without a limit)
        // plays at its start.
        if (sample < from)
            ++late_;
        e.offset = static_cast<int>(std::max<std::int64_t>(0, sample - from));
        out.push_back(e);
    }
}

std::vector<TimedEvent> allEvents(const Timeline& timeline)
{
    std::vector<TimedEvent> all;
    TimelineCursor cursor(timeline);
    std::vector<InstrumentEvent> block;
    // Each event's offset in its block gives back its sample.
    const std::int64_t end = timeline.endSample + 1;
    std::int64_t from = 0;
    while (from < end) {
        cursor.eventsInBlock(from, 4096, block);
        for (const InstrumentEvent& e : block)
            all.push_back({from + e.offset, e});
        from += 4096;
    }
    return all;
}

} // namespace arco::cli
