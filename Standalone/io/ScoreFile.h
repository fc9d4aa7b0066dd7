#pragma once
// A timed gesture score (docs/score.md): notes, control changes, pitch bends and parameter changes
// at times in seconds or in samples, as JSON. Strict: an unknown field, a wrong type, a negative
// time, a value out of range or an unknown parameter key is refused with the field and its index
// named ("'phrase.json': notes[3].velocity must be ...").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "instrument/InstrumentEvent.h"

namespace arco::cli {

struct Timeline;

// The notes a score may hold: the violin's lowest (G3) to the highest any string plays (B7, 31
// semitones above the open E). A note outside them would be silence.
inline constexpr int kLowestPlayableNote = 55;
inline constexpr int kHighestPlayableNote = 107;
// How long a score may last, at any rate: its last event, note-off or ramp end, by then.
inline constexpr double kLongestScoreSeconds = 3600.0;

// A point in time: seconds, or host samples (which only mean something at the render's rate).
struct ScoreTime {
    bool inSamples = false;
    double seconds = 0.0;
    std::int64_t samples = 0;
    std::int64_t at(double sampleRate) const;
};

struct ScoreEvent {
    ScoreTime time;
    std::optional<ScoreTime> duration;  // notes: when the note-off comes, after `time`; ramps: their length
    std::optional<double> rampTo;       // controls, bends and changes: ramp linearly to this value
    InstrumentEvent event;
    int rank = 0;  // order among events at the same sample: parameters, controls, bends, note-offs, note-ons
    std::string where;  // the item it came from ("notes[3]"), for messages
};

struct Score {
    std::string source;  // the file, as messages name it
    std::string title;
    std::vector<ScoreEvent> events;  // a ramp is one event (timelineFromScore generates its steps lazily)
    std::optional<ScoreTime> end;    // the score's declared end, if later than its last event
};

// Throws std::runtime_error naming `name`, the field and the index.
Score parseScore(std::string_view text, const std::string& name);
Score readScoreFile(const std::filesystem::path& path);

// The score's events at host sample times (note-offs added), sorted by sample then rank. Throws
// std::runtime_error naming the item when something would end after kLongestScoreSeconds at this
// rate (a time plus a duration can: each alone is bounded by the parser).
Timeline timelineFromScore(const Score& score, double sampleRate);

// "A4" -> 69, "C#5" -> 73, "Bb3" -> 58 (G3 to B7, the violin's range). Throws
// std::invalid_argument naming the value.
int midiNoteFromName(std::string_view name);

} // namespace arco::cli
