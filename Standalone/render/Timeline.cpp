#include "render/Timeline.h"

#include <algorithm>
#include <cmath>

#include "io/MidiFile.h"

namespace arco::cli {

Timeline timelineFromMidi(const MidiFile& file, double sampleRate)
{
    Timeline t;
    t.events.reserve(file.messages.size());
    for (const MidiMessage& m : file.messages) {
        InstrumentEvent e;
        if (!eventFromMidi(m.status, m.data1, m.data2, 0, e))
            continue;
        t.events.push_back({std::llround(file.secondsAt(m.tick) * sampleRate), e});
    }
    // Sorted by tick already; rounding a monotone map keeps the order.
    t.endSample = std::llround(file.secondsAt(file.endTick) * sampleRate);
    if (!t.events.empty())
        t.endSample = std::max(t.endSample, t.events.back().sample);
    return t;
}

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

} // namespace arco::cli
