#pragma once
// What the renderer and the live player play: instrument events at host sample times, from a MIDI
// file or a score. Events at the same sample keep their order (the file's, or the score's rule).

#include <cstdint>
#include <span>
#include <vector>

#include "instrument/InstrumentEvent.h"

namespace arco::cli {

struct MidiFile;

struct TimedEvent {
    std::int64_t sample = 0;  // host sample from the start of the render
    InstrumentEvent event;    // its offset is filled in per block
};

struct Timeline {
    std::vector<TimedEvent> events;  // sorted by sample, stable
    std::int64_t endSample = 0;      // where the input ends (its last event, or a later declared end)
};

// Every channel-voice message the instrument understands (all channels merged), through the
// file's tempo map, at round(seconds * sampleRate).
Timeline timelineFromMidi(const MidiFile& file, double sampleRate);

// The events of a timeline in [from, from + count), with offsets relative to `from`, appended to
// `out` (which is cleared first). `cursor` is the index of the first event not yet handed out;
// it advances. Does not allocate when `out` has the capacity.
void eventsInBlock(const Timeline& timeline, std::size_t& cursor, std::int64_t from, int count,
                   std::vector<InstrumentEvent>& out);

} // namespace arco::cli
