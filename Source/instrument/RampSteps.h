#pragma once
// A score's ramps, generated step by step as the render reaches them instead of expanded into
// memory first: a ramp is a line from one value to another, sent every `step` samples and ending
// exactly on its target. Expanded, one hour-long ramp is 360,000 events, and a 120 KB score of ramps
// asked for more than 50 GB; generated, each costs one entry whatever its length.
//
// The events come out in the order the expanded list had: by sample, then by rank (the score's
// rule for events at one sample), then by the item they came from, then by step.

#include <cstdint>
#include <span>
#include <vector>

#include "instrument/InstrumentEvent.h"

namespace arco {

struct TimelineRamp {
    std::int64_t start = 0;   // the sample of its first value (sent as an ordinary event)
    std::int64_t length = 1;  // samples to the target
    std::int64_t step = 1;    // samples between values
    InstrumentEvent event;    // type and number; value is where the ramp starts
    double to = 0.0;
    std::uint32_t rank = 0;
    std::uint32_t origin = 0;  // the item it came from: ties at one sample and rank keep item order

    // Values sent after the first: at start + min(k * step, length), k = 1 .. steps().
    std::int64_t steps() const { return (length + step - 1) / step; }
    std::int64_t sampleOf(std::int64_t k) const;
    double valueOf(std::int64_t k) const;
};

// The order of two events at one sample: rank, then item, then step (a plain event is step 0).
struct EventKey {
    std::int64_t sample = 0;
    std::uint32_t rank = 0;
    std::uint32_t origin = 0;
    std::int64_t step = 0;
    bool operator<(const EventKey& o) const
    {
        if (sample != o.sample)
            return sample < o.sample;
        if (rank != o.rank)
            return rank < o.rank;
        if (origin != o.origin)
            return origin < o.origin;
        return step < o.step;
    }
};

// The ramps' steps in order, a block at a time. Allocates only when constructed (its heap holds one
// entry per ramp), so the live player's audio callback can use it.
class RampCursor {
public:
    // `ramps` sorted by start; they must outlive the cursor.
    explicit RampCursor(std::span<const TimelineRamp> ramps);

    // The key of the next step, if there is one before `end` (exclusive); false otherwise.
    bool peek(std::int64_t end, EventKey& key);
    // The next step (after a successful peek): its event, with its value set.
    InstrumentEvent pop();

private:
    struct Active {
        EventKey key;
        std::size_t ramp;
    };
    void activate(std::int64_t end);

    std::span<const TimelineRamp> ramps_;
    std::size_t next_ = 0;  // the first ramp not yet active
    std::vector<Active> heap_;
};

} // namespace arco
