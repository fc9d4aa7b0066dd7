#pragma once
// The renderer's benchmark, kept apart from BenchCommand.cpp: `arco render` of the demo phrase
// with its file writing, against the instrument alone on the same events.

namespace arco::cli {

struct RenderBench {
    double audioSeconds = 0.0;              // length of the rendered phrase, tail included
    double renderWallSeconds = 0.0;         // runRenderJob: read, render, write the WAV
    double renderRealtimeFactor = 0.0;      // audioSeconds / renderWallSeconds
    double instrumentRealtimeFactor = 0.0;  // Instrument::process alone on the same timeline, same block size
};

// Best of `repeats` runs of each.
RenderBench benchRender(int repeats);

} // namespace arco::cli
