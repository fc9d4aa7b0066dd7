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

struct RenderJob {
    std::string midi;   // exactly one of midi and score
    std::string score;
    std::string out;
    int sampleRate = 48000;
    std::string bitDepth = "24";
    int blockSize = 512;
    // After the input: until the output stays below tailFloorDb (NaN: exactly tailSeconds), for
    // at most tailSeconds.
    double tailSeconds = 30.0;
    double tailFloorDb = -90.0;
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
};

// Throws with a message naming the bad value; on any failure nothing is written.
RenderOutcome runRenderJob(const RenderJob& job);

} // namespace arco::cli
