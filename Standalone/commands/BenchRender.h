#pragma once
// The renderer's benchmark, kept apart from BenchCommand.cpp: `arco render` of the demo phrase
// with its file writing, against the instrument alone on the same events.

namespace arco::cli {

struct RenderBench {
    double audioSeconds = 0.0;              // length of the rendered phrase, tail included
    double renderWallSeconds = 0.0;         // runRenderJob: read, render, write the WAV
    double renderRealtimeFactor = 0.0;      // audioSeconds / renderWallSeconds
    double instrumentRealtimeFactor = 0.0;  // Instrument::process alone on the same timeline, same block size
    // The timeline of a MIDI file with 200,000 tempo changes and 200,000 control changes (2.2 MB):
    // linear in the tempo map since issue 21 (it was quadratic, more than a minute).
    int tempoMapEvents = 0;
    double tempoMapSeconds = 0.0;
};

// Best of `repeats` runs of each.
RenderBench benchRender(int repeats);

} // namespace arco::cli
