#pragma once
// Helpers shared by the plugin tests: phrases as MIDI, and checks on rendered audio.

#include <cmath>
#include <cstdint>
#include <vector>

#include <juce_audio_basics/juce_audio_basics.h>

namespace arco::plugintest {

struct TimedMidi {
    double seconds;
    juce::MidiMessage message;
};

// A short phrase: a detached A4, a legato finger change to B4 under the same bow with vibrato
// (CC1) and a pitch bend, a double stop with D4, all released; then silence for the ring-down.
inline std::vector<TimedMidi> phrase()
{
    return {{0.00, juce::MidiMessage::noteOn(1, 69, 0.7f)},     {0.40, juce::MidiMessage::controllerEvent(1, 1, 40)},
            {0.55, juce::MidiMessage::noteOn(1, 71, 0.6f)},     {0.60, juce::MidiMessage::noteOff(1, 69)},
            {0.80, juce::MidiMessage::pitchWheel(1, 9000)},     {0.95, juce::MidiMessage::noteOn(1, 62, 0.8f)},
            {1.10, juce::MidiMessage::controllerEvent(1, 11, 90)}, {1.40, juce::MidiMessage::noteOff(1, 71)},
            {1.45, juce::MidiMessage::noteOff(1, 62)},          {1.50, juce::MidiMessage::pitchWheel(1, 8192)}};
}

// The phrase with every message other than a note moved to the start of its block of `block`
// samples. JUCE's VST3 *host* (not the plugin) hands a plugin MIDI CCs and pitch bend through VST3
// parameter changes at the block's first sample, so only notes keep their exact offset there; a DAW
// that sends sample offsets (as the LV2 path does) plays the phrase as written.
inline std::vector<TimedMidi> controllersOnBlocks(std::vector<TimedMidi> events, double rate, int block)
{
    for (TimedMidi& e : events)
        if (!e.message.isNoteOnOrOff()) {
            const long at = std::lround(e.seconds * rate);
            e.seconds = static_cast<double>(at / block * block) / rate;
        }
    return events;
}

// The MIDI of [start, start + n) samples at `rate`, at exact sample positions.
inline void midiForBlock(const std::vector<TimedMidi>& events, double rate, long start, int n, juce::MidiBuffer& out)
{
    out.clear();
    for (const TimedMidi& e : events) {
        const long at = std::lround(e.seconds * rate);
        if (at >= start && at < start + n)
            out.addEvent(e.message, static_cast<int>(at - start));
    }
}

struct AudioCheck {
    bool finite = true;
    bool denormal = false;
    double peak = 0.0;
};

inline void check(const float* x, int n, AudioCheck& c)
{
    for (int i = 0; i < n; ++i) {
        const float v = x[i];
        if (!std::isfinite(v))
            c.finite = false;
        else if (v != 0.0f && std::fabs(v) < 1.17549435e-38f)
            c.denormal = true;
        c.peak = std::max(c.peak, static_cast<double>(std::fabs(v)));
    }
}

} // namespace arco::plugintest
