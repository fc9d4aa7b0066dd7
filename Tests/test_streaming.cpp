// A render's memory does not grow with its length: score ramps are generated as the render reaches
// them (the same events, in the same order, as the expanded list they replace), the step reports are
// summarised and streamed instead of kept, and the peak memory of a long render is that of a short one.

#include "MidiBuilder.h"
#include "TempDirectory.h"
#include "io/CsvWriter.h"
#include "render/RenderJob.h"
#include "instrument/RampSteps.h"
#include "render/StepStream.h"
#include "util/SplitMix64.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace arco;
using namespace arco::cli;
namespace fs = std::filesystem;

namespace {

struct Expanded {
    std::int64_t sample;
    std::uint32_t rank;
    InstrumentEvent event;
};

// The list the renderer used to build: every step of every ramp, in item order, stably sorted by
// sample then rank.
std::vector<Expanded> expand(const std::vector<TimelineRamp>& ramps)
{
    std::vector<Expanded> all;
    for (const TimelineRamp& r : ramps)
        for (std::int64_t k = r.step; k < r.length + r.step; k += r.step) {
            const std::int64_t at = std::min(k, r.length);
            InstrumentEvent e = r.event;
            e.value = r.event.value + (r.to - r.event.value) * static_cast<double>(at) / static_cast<double>(r.length);
            all.push_back({r.start + at, r.rank, e});
        }
    std::stable_sort(all.begin(), all.end(), [](const Expanded& a, const Expanded& b) {
        return a.sample != b.sample ? a.sample < b.sample : a.rank < b.rank;
    });
    return all;
}

} // namespace

TEST_CASE("ramps generated block by block are the expanded list, event for event", "[render][streaming]")
{
    SplitMix64 random(2026);
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<TimelineRamp> ramps(1 + random.index(30));
        for (std::size_t i = 0; i < ramps.size(); ++i) {
            TimelineRamp& r = ramps[i];
            r.start = static_cast<std::int64_t>(random.index(20000));
            r.length = 1 + static_cast<std::int64_t>(random.index(9000));
            r.step = 1 + static_cast<std::int64_t>(random.index(700));
            r.event.type = EventType::ControlChange;
            r.event.number = static_cast<int>(random.index(4));
            r.event.value = static_cast<double>(random.index(1000)) / 1000.0;
            r.to = static_cast<double>(random.index(1000)) / 1000.0;
            r.rank = static_cast<std::uint32_t>(random.index(3));
            r.origin = static_cast<std::uint32_t>(i);
        }
        const std::vector<Expanded> expected = expand(ramps);
        std::stable_sort(ramps.begin(), ramps.end(), [](const TimelineRamp& a, const TimelineRamp& b) { return a.start < b.start; });
        RampCursor cursor(ramps);
        std::vector<Expanded> got;
        for (std::int64_t from = 0; from < 40000;) {
            const std::int64_t count = 1 + static_cast<std::int64_t>(random.index(trial % 2 ? 3 : 2048));
            EventKey key;
            while (cursor.peek(from + count, key)) {
                CHECK(key.sample >= from);
                got.push_back({key.sample, key.rank, cursor.pop()});
            }
            from += count;
        }
        REQUIRE(got.size() == expected.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            INFO("trial " << trial << ", event " << i);
            CHECK(got[i].sample == expected[i].sample);
            CHECK(got[i].rank == expected[i].rank);
            CHECK(got[i].event.number == expected[i].event.number);
            CHECK(got[i].event.value == expected[i].event.value);  // to the bit
        }
    }
}

TEST_CASE("step reports are summarised and streamed, and the figure keeps a bounded share", "[render][streaming]")
{
    // The CSV gets every row as it comes (what the file holds, not memory, grows).
    {
        arco::testing::TempDirectory dir("step-stream");
        AtomicFile file(dir.path / "m.csv");
        CsvWriter csv(file, meterColumns());
        StepStream stream(&csv, false);
        StepReport r;
        for (int k = 0; k < 1000; ++k)
            stream.add(r);
        CHECK(csv.rowCount() == 1000);
        CHECK(stream.figureSteps().empty());
        csv.close();
    }
    StepStream stream(nullptr, true);
    // Twenty hours of four strings bowed, 35 ms steps: eight million reports (700 MB, kept).
    const std::size_t reports = 8'000'000;
    for (std::size_t k = 0; k < reports; ++k) {
        StepReport r;
        r.string = static_cast<int>(k % 4);
        r.time = 0.035 * static_cast<double>(k / 4);
        r.frogForce = 1.0;
        r.bowSpeed = 0.2;
        r.stickFraction = r.string == 0 ? 0.5 : 0.25;
        r.regime = r.string == 0 ? Regime::Helmholtz : Regime::Slipping;
        r.cepstralPeakProminence = 0.5;
        stream.add(r);
        if (k == 1000)
            CHECK(stream.figureSteps().size() == 1001);  // a short render keeps every report
    }
    CHECK(stream.count() == reports);
    CHECK(stream.figureSteps().size() <= 2 * StepStream::kFigureSteps);
    CHECK(stream.figureSteps().size() >= StepStream::kFigureSteps / 2);
    // Thinned evenly: every string keeps its share, in time order.
    for (int s = 0; s < 4; ++s) {
        const auto n = std::count_if(stream.figureSteps().begin(), stream.figureSteps().end(), [s](const StepReport& r) { return r.string == s; });
        CHECK(std::abs(n - static_cast<long>(stream.figureSteps().size() / 4)) <= 1);
    }
    CHECK(std::is_sorted(stream.figureSteps().begin(), stream.figureSteps().end(),
                         [](const StepReport& a, const StepReport& b) { return a.time < b.time; }));
    CHECK(stream.figureSteps().back().time > 0.9 * 0.035 * reports / 4);
    const RenderSummary summary = stream.summary();
    CHECK(summary.strings[0].bowedSteps == reports / 4);
    CHECK(summary.strings[0].meanStickFraction == Approx(0.5));
    CHECK(summary.strings[0].helmholtzShare == 1.0);
    CHECK(summary.strings[1].helmholtzShare == 0.0);
    CHECK(summary.meanCepstralPeakProminence == Approx(0.5));
}

namespace {

// The peak resident memory (KB) of a child process that renders `seconds` of a silent MIDI file
// with every output but the stems (normalised to `loudness` LUFS when given).
long peakKilobytesOfRender(const arco::testing::TempDirectory& dir, double seconds, std::optional<double> loudness = {})
{
    const fs::path midi = dir.path / ("silent-" + std::to_string(static_cast<int>(seconds)) + ".mid");
    arco::testing::TrackBuilder track;
    track.tempo(0, 500000).event(0, {0xB0, 1, 0}).end(static_cast<std::uint32_t>(seconds * 960));  // 960 ticks per second
    arco::testing::writeBytes(midi, arco::testing::midiFile(0, 480, {track}));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        int code = 0;
        try {
            RenderJob job;
            job.midi = midi.string();
            job.out = (dir.path / "out.wav").string();
            job.meters = (dir.path / "m.csv").string();
            job.png = (dir.path / "p.png").string();
            job.bitDepth = "16";
            job.tailSeconds = 0.0;
            job.loudness = loudness;
            (void)runRenderJob(job);
        } catch (...) {
            code = 1;
        }
        ::_exit(code);
    }
    int status = 0;
    struct rusage usage {};
    REQUIRE(::wait4(child, &status, 0, &usage) == child);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    return usage.ru_maxrss;
}

} // namespace

TEST_CASE("a long silent render streams: its peak memory is that of a render a tenth as long", "[render][streaming]")
{
    arco::testing::TempDirectory dir("render-memory");
    const long shortRun = peakKilobytesOfRender(dir, 15.0);
    const long longRun = peakKilobytesOfRender(dir, 150.0);
    INFO("peak RSS: 15 s " << shortRun << " KB, 150 s " << longRun << " KB");
    // Kept in memory, 135 s more of 16-bit mono would be 13 MB, of float 26 MB.
    CHECK(longRun - shortRun < 3 * 1024);
    WARN("peak RSS of a silent render: 15 s " << shortRun << " KB, 150 s " << longRun << " KB");
}

TEST_CASE("a --loudness render streams too: two passes through float temporaries, not memory", "[render][streaming]")
{
    arco::testing::TempDirectory dir("render-memory-loudness");
    const long shortRun = peakKilobytesOfRender(dir, 15.0, -23.0);
    const long longRun = peakKilobytesOfRender(dir, 150.0, -23.0);
    INFO("peak RSS with --loudness: 15 s " << shortRun << " KB, 150 s " << longRun << " KB");
    // Kept in memory as floats until its gain is known, 135 s more would be 26 MB.
    CHECK(longRun - shortRun < 3 * 1024);
    std::size_t leftovers = 0;
    for (const auto& entry : fs::directory_iterator(dir.path))
        leftovers += entry.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
    CHECK(leftovers == 0);
    WARN("peak RSS of a silent --loudness render: 15 s " << shortRun << " KB, 150 s " << longRun << " KB");
}
