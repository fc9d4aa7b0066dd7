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

} // namespace arco::cli
