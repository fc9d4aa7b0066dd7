#pragma once
// What the renderer and the live player play: instrument events at host sample times, from a MIDI
// file or a score, and a score's ramps, whose steps are generated as playing reaches them (never
// expanded into a list: RampSteps.h). Events at the same sample keep their order (the file's, or
// the score's rule).

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "instrument/InstrumentEvent.h"
#include "render/RampSteps.h"

namespace arco::cli {

struct MidiFile;

struct TimedEvent {
    std::int64_t sample = 0;  // host sample from the start of the render
    InstrumentEvent event;    // its offset is filled in per block
    std::uint32_t rank = 0;   // among events at one sample (scores: their rule; MIDI: 0)
    std::uint32_t origin = 0; // the item it came from, for ties with ramp steps
};

struct Timeline {
    std::vector<TimedEvent> events;    // sorted by sample, then rank, stable
    std::vector<TimelineRamp> ramps;   // sorted by start; their first values are in `events`
    std::int64_t endSample = 0;        // where the input ends (its last event, or a later declared end)
};

// Every channel-voice message the instrument understands (all channels merged), through the
// file's tempo map, at round(seconds * sampleRate). Throws std::invalid_argument when a time would
// not fit a sample count (callers bound the file's length first: RenderJob.h).
Timeline timelineFromMidi(const MidiFile& file, double sampleRate);

// The timeline's events block by block, ramp steps merged in order. Allocates only when constructed,
// so the live player's audio callback can use it. The timeline must outlive it.
class TimelineCursor {
public:
    explicit TimelineCursor(const Timeline& timeline);
    // The events in [from, from + count), offsets relative to `from`, appended to `out` (cleared
    // first), at most `limit` of them (the rest come in the next call). `from` must not go back.
    // Does not allocate when `out` has the capacity.
    void eventsInBlock(std::int64_t from, int count, std::vector<InstrumentEvent>& out,
                       std::size_t limit = std::numeric_limits<std::size_t>::max());
    // Events handed out with a sample before the block they came in (the live player's late events).
    std::uint64_t late() const { return late_; }

private:
    const Timeline& timeline_;
    std::size_t next_ = 0;
    RampCursor ramps_;
    std::uint64_t late_ = 0;
};

// Every event of the timeline, ramp steps included, in order: for tests and short timelines.
std::vector<TimedEvent> allEvents(const Timeline& timeline);

} // namespace arco::cli
