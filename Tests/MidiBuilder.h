#pragma once
// Writes Standard MIDI Files byte by byte for the tests, so each test owns its input (and can break
// it on purpose).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace arco::testing {

using Bytes = std::vector<std::uint8_t>;

inline void putVlq(Bytes& out, std::uint32_t value)
{
    std::uint8_t groups[4];
    int n = 0;
    do {
        groups[n++] = value & 0x7F;
        value >>= 7;
    } while (value && n < 4);
    for (int i = n - 1; i >= 0; --i)
        out.push_back(static_cast<std::uint8_t>(groups[i] | (i ? 0x80 : 0)));
}

inline void putBe(Bytes& out, std::uint32_t value, int bytes)
{
    for (int i = bytes - 1; i >= 0; --i)
        out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

// One track's events: each call adds a delta time and the event's bytes as given (so running
// status is written by simply leaving the status byte out).
class TrackBuilder {
public:
    TrackBuilder& event(std::uint32_t delta, std::initializer_list<std::uint8_t> bytes)
    {
        putVlq(data_, delta);
        data_.insert(data_.end(), bytes);
        return *this;
    }
    TrackBuilder& tempo(std::uint32_t delta, std::uint32_t microsecondsPerQuarter)
    {
        putVlq(data_, delta);
        data_.insert(data_.end(), {0xFF, 0x51, 0x03});
        putBe(data_, microsecondsPerQuarter, 3);
        return *this;
    }
    TrackBuilder& end(std::uint32_t delta = 0) { return event(delta, {0xFF, 0x2F, 0x00}); }
    const Bytes& data() const { return data_; }

private:
    Bytes data_;
};

inline Bytes midiFile(int format, int ticksPerQuarter, const std::vector<TrackBuilder>& tracks)
{
    Bytes out{'M', 'T', 'h', 'd'};
    putBe(out, 6, 4);
    putBe(out, static_cast<std::uint32_t>(format), 2);
    putBe(out, static_cast<std::uint32_t>(tracks.size()), 2);
    putBe(out, static_cast<std::uint32_t>(ticksPerQuarter), 2);
    for (const TrackBuilder& t : tracks) {
        out.insert(out.end(), {'M', 'T', 'r', 'k'});
        putBe(out, static_cast<std::uint32_t>(t.data().size()), 4);
        out.insert(out.end(), t.data().begin(), t.data().end());
    }
    return out;
}

inline void writeBytes(const std::filesystem::path& path, const Bytes& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// The test phrase: format 1, three tracks (a conductor with a tempo change, and two players on
// channels 1 and 2), running status, CC1, CC11 and a pitch bend. At 480 ticks per quarter:
//   0.0-0.9 s  A4 (track 1, 120 bpm)       1.0-1.9 s  D4 (track 1, running-status note-off)
//   2.0 s      tempo -> 90 bpm (0.666667 s per quarter)
//   2.0-2.9 s  E5 (track 2)                 3.0 s bend +0.5 (one semitone at the default range)
//   3.0-3.9 s  D5 bent to D#5 (track 2)     3.95 s bend back to 0
inline Bytes testPhrase()
{
    TrackBuilder conductor;
    conductor.tempo(0, 500000).tempo(1920, 666667).end(0);
    TrackBuilder one;
    one.event(0, {0xB0, 11, 100})   // expression
        .event(0, {0xB0, 1, 0})     // no vibrato
        .event(0, {0x90, 69, 100})  // A4 at 0 s
        .event(864, {0x80, 69, 64})  // off at 0.9 s
        .event(96, {0x90, 62, 100})  // D4 at 1.0 s
        .event(864, {62, 0})         // running status: note-on velocity 0 = off at 1.9 s
        .end(96);
    TrackBuilder two;
    // 1920 ticks = 2.0 s; then 720 ticks per second at 90 bpm.
    two.event(1920, {0x91, 76, 90})   // E5 at 2.0 s
        .event(648, {0x81, 76, 0})    // off at 2.9 s
        .event(72, {0xE1, 0x00, 0x60})  // bend +0.5 at 3.0 s (14-bit 12288)
        .event(0, {0xB1, 1, 20})        // a little vibrato
        .event(0, {0x91, 74, 90})       // D5 at 3.0 s, sounding D#5
        .event(648, {0x81, 74, 0})      // off at 3.9 s
        .event(36, {0xE1, 0x00, 0x40})  // bend back to centre at 3.95 s
        .end(36);
    return midiFile(1, 480, {conductor, one, two});
}

} // namespace arco::testing
