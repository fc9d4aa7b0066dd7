#pragma once
// `arco render` as a function: read a MIDI file or a score, render it through the instrument, and
// write the WAV and whichever of stems, meters CSV and figure were asked for, all or nothing.
// The command and the benchmark both call it.

#include <optional>
#include <string>
#include <vector>

#include "commands/CommonOptions.h"
#include "render/OfflineRender.h"

namespace arco::cli {

// The longest render arco render makes unless told otherwise (--max-length): four hours, a 2 GB
// 24-bit WAV at 48 kHz. Longer inputs are refused before any work, with the length they would have had.
inline constexpr double kDefaultMaxRenderSeconds = 4 * 3600.0;
// What --max-length may raise it to: 30 days (at 192 kHz, 5e11 samples: far from int64's end).
inline constexpr double kLargestMaxRenderSeconds = 30 * 86400.0;

struct RenderJob {
    std::string midi;   // exactly one of midi and score
    std::string score;
    std::string out;
    int sampleRate = 48000;
    std::string bitDepth = "24";
    int blockSize = 512;
    double tailSeconds = 1.5;
    double maxSeconds = kDefaultMaxRenderSeconds;  // the input plus the tail may not be longer
    std::string stemsDirectory;
    std::string meters;
    std::string png;
    InstrumentChoice instrument;
    bool progress = false;  // a progress line on stderr (the caller decides: terminal and not --quiet)
};

struct RenderOutcome {
    RenderStats stats;
    RenderSummary summary;
    std::size_t clippedSamples = 0;
    std::vector<WrittenFile> written;
    double inputSeconds = 0.0;  // the input's own length, before the tail
    std::uint32_t unplayableNotes = 0;
    std::uint64_t controlSteps = 0;  // step reports (one per string and control step)  // notes no string could play (silent): the caller warns
};

// Throws with a message naming the bad value; on any failure nothing is written.
RenderOutcome runRenderJob(const RenderJob& job);

// Refuses (std::invalid_argument) a render of `inputSeconds` plus the tail that is longer than
// job.maxSeconds, or not finite, saying how long it would have been, how large its WAVs, and the
// option that raises the bound.
void requireRenderLength(const RenderJob& job, double inputSeconds);

// "16 days 3 h", "2 h 05 min", "4.20 s": a duration as a person reads it.
std::string formatDuration(double seconds);

} // namespace arco::cli
