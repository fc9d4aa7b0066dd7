#include "io/MidiFile.h"

#include "util/BoundedFile.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

std::string hexByte(std::uint8_t b)
{
    char h[8];
    std::snprintf(h, sizeof h, "0x%02X", b);
    return h;
}

class Reader {
public:
    Reader(std::span<const std::uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    [[noreturn]] void fail(std::size_t offset, const std::string& what) const
    {
        throw std::runtime_error("'" + name_ + "' is not a valid MIDI file: " + what + " (at byte " +
                                 std::to_string(offset) + ")");
    }

    std::size_t size() const { return bytes_.size(); }
    std::uint8_t at(std::size_t offset) const { return bytes_[offset]; }

    std::uint32_t be32(std::size_t offset) const
    {
        return std::uint32_t(bytes_[offset]) << 24 | std::uint32_t(bytes_[offset + 1]) << 16 |
               std::uint32_t(bytes_[offset + 2]) << 8 | std::uint32_t(bytes_[offset + 3]);
    }
    std::uint16_t be16(std::size_t offset) const
    {
        return static_cast<std::uint16_t>(bytes_[offset] << 8 | bytes_[offset + 1]);
    }
    bool tagIs(std::size_t offset, const char* tag) const { return std::memcmp(bytes_.data() + offset, tag, 4) == 0; }

    std::string tagText(std::size_t offset) const
    {
        std::string t;
        for (std::size_t i = 0; i < 4; ++i) {
            const std::uint8_t c = bytes_[offset + i];
            if (c >= 0x20 && c < 0x7F)
                t += static_cast<char>(c);
            else {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02X", c);
                t += hex;
            }
        }
        return t;
    }

private:
    std::span<const std::uint8_t> bytes_;
    const std::string& name_;
};

struct Chunk {
    std::size_t start = 0;   // offset of the chunk's tag
    std::size_t data = 0;    // offset of its first data byte
    std::size_t length = 0;  // data bytes
};

// A chunk header at `offset`: its length is checked against what the file holds before anything
// is done with it, so a lying length can cost nothing.
Chunk readChunk(const Reader& r, std::size_t offset, const char* what)
{
    if (r.size() - offset < 8)
        r.fail(offset, std::string("truncated: ") + what + " needs an 8-byte chunk header, only " +
                           std::to_string(r.size() - offset) + " bytes remain");
    const std::uint32_t length = r.be32(offset + 4);
    const std::size_t remaining = r.size() - offset - 8;
    if (length > remaining)
        r.fail(offset, std::string("chunk '") + r.tagText(offset) + "' (" + what + ") claims " + std::to_string(length) +
                           " bytes but only " + std::to_string(remaining) + " remain in the file");
    return {offset, offset + 8, length};
}

struct TrackParse {
    std::vector<MidiMessage> messages;
    std::vector<MidiTempo> tempi;
    std::uint64_t endTick = 0;
};

int dataBytesFor(std::uint8_t status)
{
    const int kind = status & 0xF0;
    return kind == 0xC0 || kind == 0xD0 ? 1 : 2;
}

TrackParse parseTrack(const Reader& r, const Chunk& chunk, int track)
{
    TrackParse out;
    const std::size_t end = chunk.data + chunk.length;
    std::size_t p = chunk.data;
    const std::string where = "track " + std::to_string(track + 1);

    auto need = [&](std::size_t count, const char* what) {
        if (end - p < count)
            r.fail(p, "truncated: " + where + " ends inside " + what);
    };
    // Variable-length quantities are at most four bytes (28 bits) in a MIDI file.
    auto vlq = [&](const char* what) -> std::uint32_t {
        std::uint32_t value = 0;
        const std::size_t first = p;
        for (int i = 0; i < 4; ++i) {
            need(1, what);
            const std::uint8_t b = r.at(p++);
            value = value << 7 | (b & 0x7F);
            if (!(b & 0x80))
                return value;
        }
        r.fail(first, where + ": " + what + " is longer than four bytes");
    };

    std::uint64_t tick = 0;
    std::uint8_t running = 0;
    bool ended = false;
    while (p < end) {
        if (ended)
            r.fail(p, where + " has " + std::to_string(end - p) + " bytes after its End of Track event");
        tick += vlq("a delta time");
        need(1, "an event");
        const std::size_t eventStart = p;
        std::uint8_t status = r.at(p);
        if (status < 0x80) {
            if (running == 0)
                r.fail(p, where + ": data byte " + hexByte(status) + " without a status byte (no running status is in effect)");
            status = running;
        } else {
            ++p;
        }

        if (status < 0xF0) {
            running = status;
            const int count = dataBytesFor(status);
            need(static_cast<std::size_t>(count), "a channel message");
            MidiMessage m;
            m.tick = tick;
            m.track = track;
            m.status = status;
            m.data1 = r.at(p);
            m.data2 = count == 2 ? r.at(p + 1) : 0;
            if (m.data1 >= 0x80 || m.data2 >= 0x80)
                r.fail(eventStart, where + ": a channel message has a data byte of 0x80 or more");
            p += static_cast<std::size_t>(count);
            out.messages.push_back(m);
        } else if (status == 0xFF) {
            running = 0;  // meta events cancel running status
            need(1, "a meta event");
            const std::uint8_t type = r.at(p++);
            const std::uint32_t length = vlq("a meta event's length");
            if (end - p < length)
                r.fail(eventStart, where + ": meta event " + hexByte(type) + " claims " + std::to_string(length) +
                                       " bytes but only " + std::to_string(end - p) + " remain in the track");
            if (type == 0x51) {
                if (length != 3)
                    r.fail(eventStart, where + ": a tempo event must hold 3 bytes, not " + std::to_string(length));
                const std::uint32_t uspq = std::uint32_t(r.at(p)) << 16 | std::uint32_t(r.at(p + 1)) << 8 | r.at(p + 2);
                if (uspq == 0)
                    r.fail(eventStart, where + ": a tempo of 0 microseconds per quarter note");
                out.tempi.push_back({tick, uspq});
            } else if (type == 0x2F) {
                if (length != 0)
                    r.fail(eventStart, where + ": an End of Track event must be empty, not " + std::to_string(length) + " bytes");
                ended = true;
                out.endTick = tick;
            }
            p += length;
        } else if (status == 0xF0 || status == 0xF7) {
            running = 0;
            const std::uint32_t length = vlq("a system-exclusive length");
            if (end - p < length)
                r.fail(eventStart, where + ": a system-exclusive event claims " + std::to_string(length) + " bytes but only " +
                                       std::to_string(end - p) + " remain in the track");
            p += length;
        } else {
            r.fail(eventStart, where + ": status byte " + hexByte(status) + " (a system common or real-time message) has no place in a file");
        }
    }
    if (!ended)
        r.fail(end, where + " ends without an End of Track event");
    return out;
}

} // namespace

double TempoWalk::secondsAt(std::uint64_t tick)
{
    // Each tempo segment adds (ticks in it) * (microseconds per quarter) / ticksPerQuarter.
    // The same arithmetic as ever, in the same order: a sample time must not move by a rounding.
    const double ticksPerSecondScale = 1e6 * file_.ticksPerQuarter;
    while (next_ < file_.tempi.size() && file_.tempi[next_].tick < tick) {
        const MidiTempo& t = file_.tempi[next_++];
        segmentSeconds_ += static_cast<double>(t.tick - segmentTick_) * uspq_ / ticksPerSecondScale;
        segmentTick_ = t.tick;
        uspq_ = t.microsecondsPerQuarter;
    }
    return segmentSeconds_ + static_cast<double>(tick - segmentTick_) * uspq_ / ticksPerSecondScale;
}

double MidiFile::secondsAt(std::uint64_t tick) const
{
    return TempoWalk(*this).secondsAt(tick);
}

double MidiFile::lengthSeconds() const
{
    const std::uint64_t last = messages.empty() ? endTick : std::max(endTick, messages.back().tick);
    return secondsAt(last);
}

MidiFile parseMidi(std::span<const std::uint8_t> bytes, const std::string& name)
{
    const Reader r(bytes, name);
    if (bytes.empty())
        throw std::runtime_error("'" + name + "' is not a valid MIDI file: it is empty");
    if (bytes.size() < 4 || !r.tagIs(0, "MThd"))
        r.fail(0, "it does not start with 'MThd'");
    const Chunk header = readChunk(r, 0, "the header");
    if (header.length < 6)
        r.fail(4, "the header chunk holds " + std::to_string(header.length) + " bytes, it needs 6");

    MidiFile file;
    file.format = r.be16(header.data);
    const int tracks = r.be16(header.data + 2);
    const std::uint16_t division = r.be16(header.data + 4);
    if (file.format == 2)
        r.fail(8, "format 2 (independent sequences) is not supported; use format 0 or 1");
    if (file.format > 2)
        r.fail(8, "unknown format " + std::to_string(file.format));
    if (tracks == 0)
        r.fail(10, "the header declares no tracks");
    if (file.format == 0 && tracks != 1)
        r.fail(10, "a format 0 file must hold one track, the header declares " + std::to_string(tracks));
    if (division & 0x8000)
        r.fail(12, "SMPTE time division is not supported; save the file with ticks per quarter note");
    if (division == 0)
        r.fail(12, "a division of 0 ticks per quarter note");
    file.ticksPerQuarter = division;
    file.trackCount = tracks;

    std::vector<TrackParse> parsed;
    std::size_t offset = header.data + header.length;
    while (offset < bytes.size()) {
        const Chunk chunk = readChunk(r, offset, static_cast<int>(parsed.size()) < tracks ? "a track" : "a chunk after the tracks");
        if (r.tagIs(offset, "MTrk")) {
            if (static_cast<int>(parsed.size()) == tracks)
                r.fail(offset, "more track chunks than the " + std::to_string(tracks) + " the header declares");
            parsed.push_back(parseTrack(r, chunk, static_cast<int>(parsed.size())));
        } else {
            // The standard says to skip chunks of unknown type; their tag must still be text.
            for (std::size_t i = 0; i < 4; ++i)
                if (r.at(offset + i) < 0x20 || r.at(offset + i) >= 0x7F)
                    r.fail(offset, "garbage where a chunk should start ('" + r.tagText(offset) + "')");
        }
        offset = chunk.data + chunk.length;
    }
    if (static_cast<int>(parsed.size()) != tracks)
        r.fail(bytes.size(), "truncated: the header declares " + std::to_string(tracks) + " tracks, the file holds " +
                                 std::to_string(parsed.size()));

    std::size_t messageCount = 0;
    for (const TrackParse& t : parsed)
        messageCount += t.messages.size();
    file.messages.reserve(messageCount);
    for (TrackParse& t : parsed) {
        file.messages.insert(file.messages.end(), t.messages.begin(), t.messages.end());
        file.tempi.insert(file.tempi.end(), t.tempi.begin(), t.tempi.end());
        file.endTick = std::max(file.endTick, t.endTick);
    }
    // Tracks were appended in order and each is in time order: a stable sort by tick keeps
    // track order, then file order, among messages at the same tick.
    std::stable_sort(file.messages.begin(), file.messages.end(),
                     [](const MidiMessage& a, const MidiMessage& b) { return a.tick < b.tick; });
    std::stable_sort(file.tempi.begin(), file.tempi.end(), [](const MidiTempo& a, const MidiTempo& b) { return a.tick < b.tick; });
    if (file.tempi.empty() || file.tempi.front().tick != 0)
        file.tempi.insert(file.tempi.begin(), MidiTempo{0, 500000});
    return file;
}

MidiFile readMidiFile(const fs::path& path)
{
    const std::string bytes = readBoundedFile(path, kMaximumMidiFileBytes, "MIDI file");
    return parseMidi({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, path.string());
}

} // namespace arco::cli
