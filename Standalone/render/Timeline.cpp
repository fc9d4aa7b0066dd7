#include "render/Timeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

} // namespace arco::cli
