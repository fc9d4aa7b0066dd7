#include "instrument/RampSteps.h"

#include <algorithm>

namespace arco {

namespace {

// A min-heap on the key: std::push_heap keeps the largest first under this order.
struct Later {
    template <class A>
    bool operator()(const A& a, const A& b) const
    {
        return b.key < a.key;
    }
};

} // namespace

std::int64_t TimelineRamp::sampleOf(std::int64_t k) const
{
    return start + std::min(k * step, length);
}

double TimelineRamp::valueOf(std::int64_t k) const
{
    // The arithmetic of the expanded list, in its order, so the values are the same to the bit.
    const std::int64_t at = std::min(k * step, length);
    return event.value + (to - event.value) * static_cast<double>(at) / static_cast<double>(length);
}

RampCursor::RampCursor(std::span<const TimelineRamp> ramps) : ramps_(ramps)
{
    heap_.reserve(ramps.size());
}

void RampCursor::activate(std::int64_t end)
{
    // A ramp's steps all come after its start, so one that starts at or after `end` has none yet.
    while (next_ < ramps_.size() && ramps_[next_].start < end) {
        const TimelineRamp& r = ramps_[next_];
        heap_.push_back({{r.sampleOf(1), r.rank, r.origin, 1}, next_});
        std::push_heap(heap_.begin(), heap_.end(), Later{});
        ++next_;
    }
}

bool RampCursor::peek(std::int64_t end, EventKey& key)
{
    activate(end);
    if (heap_.empty() || heap_.front().key.sample >= end)
        return false;
    key = heap_.front().key;
    return true;
}

InstrumentEvent RampCursor::pop()
{
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    Active& a = heap_.back();
    const TimelineRamp& r = ramps_[a.ramp];
    InstrumentEvent e = r.event;
    e.value = r.valueOf(a.key.step);
    if (a.key.step < r.steps()) {
        ++a.key.step;
        a.key.sample = r.sampleOf(a.key.step);
        std::push_heap(heap_.begin(), heap_.end(), Later{});
    } else {
        heap_.pop_back();
    }
    return e;
}

} // namespace arco
