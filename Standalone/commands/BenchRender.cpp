#include "commands/BenchRender.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

#include "io/MidiFile.h"
#include "io/ScoreFile.h"
#include "render/OfflineRender.h"
#include "render/RenderJob.h"
#include "util/ResourceLocator.h"

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

class DiscardSink : public RenderSink {
public:
    void block(const float*, std::span<const float* const>, int) override {}
};

struct TemporaryDirectory {
    fs::path path = fs::temp_directory_path() / ("arco-bench-render-" + std::to_string(::getpid()));
    TemporaryDirectory() { fs::create_directories(path); }
    ~TemporaryDirectory()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

} // namespace

RenderBench benchRender(int repeats)
{
    const fs::path score = resourceDirectory() / "scores" / "demo-phrase.json";
    TemporaryDirectory temp;
    RenderJob job;
    job.score = score.string();
    job.out = (temp.path / "demo.wav").string();
    job.tailSeconds = 1.5;  // a fixed tail, so the benchmark renders the same length whatever the ring-down
    job.tailFloorDb = std::numeric_limits<double>::quiet_NaN();
    RenderBench b;
    for (int k = 0; k < std::max(1, repeats); ++k) {
        const auto start = std::chrono::steady_clock::now();
        const RenderOutcome r = runRenderJob(job);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        b.audioSeconds = static_cast<double>(r.stats.samples) / r.stats.sampleRate;
        b.renderWallSeconds = k == 0 ? wall : std::min(b.renderWallSeconds, wall);
    }
    b.renderRealtimeFactor = b.audioSeconds / b.renderWallSeconds;

    const Timeline timeline = timelineFromScore(readScoreFile(score), job.sampleRate);
    double best = 0.0;
    for (int k = 0; k < std::max(1, repeats); ++k) {
        Instrument instrument;
        instrument.prepare(job.sampleRate, job.blockSize);
        DiscardSink sink;
        RenderSettings settings;
        settings.blockSize = job.blockSize;
        settings.tailSeconds = job.tailSeconds;
        const RenderStats stats = renderTimeline(instrument, timeline, settings, sink);
        best = std::max(best, static_cast<double>(stats.samples) / stats.sampleRate / stats.wallSeconds);
    }
    b.instrumentRealtimeFactor = best;

    MidiFile dense;
    dense.ticksPerQuarter = 480;
    b.tempoMapEvents = 200000;
    for (int k = 0; k < b.tempoMapEvents; ++k) {
        const auto tick = static_cast<std::uint64_t>(k) * 10;
        dense.tempi.push_back({tick, static_cast<std::uint32_t>(400000 + k % 200000)});
        dense.messages.push_back({tick + 5, 0, 0xB0, 1, static_cast<std::uint8_t>(k % 128)});
    }
    dense.endTick = dense.messages.back().tick;
    const auto start = std::chrono::steady_clock::now();
    const Timeline denseTimeline = timelineFromMidi(dense, job.sampleRate);
    b.tempoMapSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    (void)denseTimeline;
    return b;
}

} // namespace arco::cli
