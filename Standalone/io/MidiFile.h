#pragma once
// A strict reader of Standard MIDI Files, type 0 and type 1, with metrical (ticks per quarter)
// division. It keeps what a renderer needs: every channel-voice message of every track, merged in
// time order, and the tempo map. It refuses, with the byte offset and the reason, anything that is
// not a well-formed file: a missing or short header, a chunk whose length runs past the end of the
// file (a 1 GB claim is refused before anything is allocated for it), a track without its End of
// Track or with bytes after it, a data byte without a running status, an over-long variable-length
// quantity, a system-common byte inside a track, SMPTE division, and format 2.
//
// Why not libsmf: it has not had a release since 2010, it reports problems through glib's
// g_critical on stderr (so a message cannot name the offending byte in our own error), and it
// accepts files this reader must refuse. The format is small; a strict reader of ~300 lines
// with tests for every refusal is easier to trust.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace arco::cli {

struct MidiMessage {
    std::uint64_t tick = 0;
    int track = 0;
    std::uint8_t status = 0;  // 0x80..0xEF, channel in the low nibble
    std::uint8_t data1 = 0;
    std::uint8_t data2 = 0;   // 0 for program change and channel pressure
};

struct MidiTempo {
    std::uint64_t tick = 0;
    std::uint32_t microsecondsPerQuarter = 500000;
};

struct MidiFile {
    int format = 0;
    int trackCount = 0;
    int ticksPerQuarter = 0;
    std::vector<MidiMessage> messages;  // sorted by tick, then track, then order in the track
    std::vector<MidiTempo> tempi;       // sorted by tick; the first is at tick 0 (120 bpm if the file sets none)
    std::uint64_t endTick = 0;          // the latest End of Track of any track

    // Seconds from the start of the file to `tick`, through the tempo map (for many ticks in order,
    // TempoWalk).
    double secondsAt(std::uint64_t tick) const;
    // Where the file ends: its last End of Track (or a later message), in seconds. A 37-byte file can
    // claim 16 days; callers bound it before turning it into samples.
    double lengthSeconds() const;
};

// Seconds at ticks visited in increasing order, in one walk of the tempo map: the timeline of a file
// with 200,000 tempo changes and 200,000 messages is then linear, where asking secondsAt() for each
// message (a walk from the start every time) is quadratic.
class TempoWalk {
public:
    explicit TempoWalk(const MidiFile& file) : file_(file) {}
    // `tick` may not be less than the tick of the previous call.
    double secondsAt(std::uint64_t tick);

private:
    const MidiFile& file_;
    std::size_t next_ = 0;           // the first tempo change not yet passed
    std::uint64_t segmentTick_ = 0;  // where the current tempo began
    double segmentSeconds_ = 0.0;
    std::uint32_t uspq_ = 500000;
};

inline constexpr std::uintmax_t kMaximumMidiFileBytes = 64u << 20;

// Parses a whole file held in memory. `name` is used in messages ("'song.mid': ...").
// Throws std::runtime_error naming the file, the byte offset and what is wrong.
MidiFile parseMidi(std::span<const std::uint8_t> bytes, const std::string& name);

// Reads and parses a file. Refuses what is not a regular file, and files over 64 MiB.
MidiFile readMidiFile(const std::filesystem::path& path);

} // namespace arco::cli
