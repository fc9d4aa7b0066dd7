#include "render/RenderJob.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "commands/OptionParsing.h"
#include "instrument/Preset.h"
#include "io/CsvWriter.h"
#include "io/MidiFile.h"
#include "io/ScoreFile.h"
#include "plot/PhraseFigure.h"
#include "render/Loudness.h"
#include "render/StagedFiles.h"
#include "report/Progress.h"

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStemNames[] = {"G", "D", "A", "E"};

// Two outputs naming the same file would overwrite each other.
void requireDistinct(const std::vector<fs::path>& paths)
{
    std::vector<fs::path> seen;
    for (const fs::path& p : paths) {
        std::error_code ec;
        const fs::path normal = fs::weakly_canonical(p, ec);
        for (const fs::path& q : seen)
            if (q == (ec ? p : normal))
                throw std::invalid_argument("'" + p.string() + "' is named as two different outputs");
        seen.push_back(ec ? p : normal);
    }
}

// The figure's waveform is gathered this much finer than drawn, so that a render whose tail ends
// early (once the ring-down is below the floor) still fills the plot's width when re-binned.
constexpr int kTailColumnsFactor = 8;

class FileSink : public RenderSink {
public:
    FileSink(WavStream& mix, std::array<WavStream*, kStringCount> stems, WaveformEnvelope* envelope, LoudnessMeter& meter)
        : mix_(mix), stems_(stems), envelope_(envelope), meter_(meter)
    {
    }
    void block(const float* mix, std::span<const float* const> stems, int count) override
    {
        mix_.write(mix, static_cast<std::size_t>(count));
        meter_.add(mix, static_cast<std::size_t>(count));
        for (std::size_t s = 0; s < stems.size(); ++s)
            if (stems_[s])
                stems_[s]->write(stems[s], static_cast<std::size_t>(count));
        if (envelope_)
            envelope_->add(mix, count);
    }

private:
    WavStream& mix_;
    std::array<WavStream*, kStringCount> stems_;
    WaveformEnvelope* envelope_;
    LoudnessMeter& meter_;
};

std::string seconds(double s)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.2f s", s);
    return b;
}

void writeMeters(const AtomicFile& file, const std::vector<StepReport>& steps)
{
    CsvWriter csv(file, {"time_s", "string", "note", "eta", "regime", "frog_force_N", "bow_speed_m_per_s",
                         "stroke_position", "direction", "slip_frequency_Hz", "cpp_dB"});
    for (const StepReport& r : steps)
        csv.textRow({formatCsvNumber(r.time), kStemNames[r.string & 3], std::to_string(r.note), formatCsvNumber(r.stickFraction),
                     std::string(regimeId(r.regime)), formatCsvNumber(r.frogForce), formatCsvNumber(r.bowSpeed),
                     formatCsvNumber(r.strokePosition), r.direction > 0 ? "down" : "up", formatCsvNumber(r.slipFrequency),
                     formatCsvNumber(r.cepstralPeakProminence)});
    csv.close();
}

} // namespace

void checkRenderSettings(const RenderJob& job)
{
    requireRange("--sample-rate", job.sampleRate, kMinRenderSampleRate, kMaxRenderSampleRate, "Hz");
    requireRange("--block-size", job.blockSize, 1, kMaxRenderBlockSize);
    requireRange("--tail", job.tailSeconds, 0.0, kMaxTailSeconds, "s");
    (void)sampleFormatFromName(job.bitDepth);
    checkInstrumentChoice(job.instrument);
    if (job.loudness)
        requireRange("--loudness", *job.loudness, kMinLoudnessLufs, kMaxLoudnessLufs, "LUFS");
    requireRange("--true-peak", job.truePeakCeiling, kMinTruePeakCeiling, 0.0, "dBTP");
    requireRange("--tolerance-db", job.toleranceDb, kMinToleranceDb, 0.0, "dB");
}

RenderInput readRenderInput(const RenderJob& job)
{
    if (job.midi.empty() == job.score.empty())
        throw std::invalid_argument("give one input: --midi FILE or --score FILE");
    RenderInput input;
    input.title = fs::path(job.midi.empty() ? job.score : job.midi).filename().string();
    if (!job.midi.empty()) {
        input.timeline = timelineFromMidi(readMidiFile(job.midi), job.sampleRate);
    } else {
        const Score score = readScoreFile(job.score);
        input.timeline = timelineFromScore(score, job.sampleRate);
        if (!score.title.empty())
            input.title = score.title;
    }
    return input;
}

std::unique_ptr<Instrument> makeRenderInstrument(const RenderJob& job)
{
    auto instrument = std::make_unique<Instrument>();
    instrument->prepare(job.sampleRate, job.blockSize);
    applyInstrumentChoice(*instrument, job.instrument);
    return instrument;
}

RenderSettings renderSettings(const RenderJob& job)
{
    RenderSettings settings;
    settings.blockSize = job.blockSize;
    settings.tailSeconds = job.tailSeconds;
    settings.tailFloorDb = job.tailFloorDb;
    settings.stems = !job.stemsDirectory.empty();
    return settings;
}

LoudnessReport normaliseLoudness(std::vector<float>& mix, std::array<std::vector<float>, kStringCount>& stems,
                                 int sampleRate, std::optional<double> targetLufs, double ceilingDbtp)
{
    LoudnessReport report;
    auto measure = [&] {
        LoudnessMeter meter(sampleRate);
        meter.add(mix.data(), mix.size());
        report.integratedLufs = meter.integratedLufs();
        report.truePeakDbtp = meter.truePeakDb();
        report.samplePeak = 0.0;
        for (float x : mix)
            report.samplePeak = std::max(report.samplePeak, static_cast<double>(std::abs(x)));
    };
    measure();
    if (!targetLufs)
        return report;
    report.normalised = true;
    const LoudnessGain g = normalisationGain(report.integratedLufs, report.truePeakDbtp, *targetLufs, ceilingDbtp);
    report.gainDb = g.gainDb;
    report.limitedByCeiling = g.limitedByCeiling;
    const auto gain = static_cast<float>(std::pow(10.0, g.gainDb / 20.0));
    for (float& x : mix)
        x *= gain;
    for (std::vector<float>& stem : stems)
        for (float& x : stem)
            x *= gain;
    measure();  // what is reported is the output as written, measured again rather than predicted
    return report;
}

RenderOutcome runRenderJob(const RenderJob& job)
{
    // Everything is checked before the instrument is built, and nothing is created until then.
    if (job.midi.empty() == job.score.empty())
        throw std::invalid_argument("give one input: --midi FILE or --score FILE");
    if (job.out.empty())
        throw std::invalid_argument("-o/--out must name the WAV to write");
    checkRenderSettings(job);
    const SampleFormat format = sampleFormatFromName(job.bitDepth);
    const double rate = job.sampleRate;
    const RenderInput input = readRenderInput(job);
    const Timeline& timeline = input.timeline;
    const std::string& title = input.title;
    if (!job.compare.empty())
        checkReference(job.compare, job.sampleRate,
                       std::isfinite(job.tailFloorDb) ? -1 : renderLength(timeline, rate, job.tailSeconds));
    if (!job.instrument.preset.empty())
        (void)resolvePreset(job.instrument.preset);  // refused now rather than after the instrument loads

    std::vector<fs::path> outputs{job.out};
    if (!job.meters.empty())
        outputs.push_back(job.meters);
    if (!job.png.empty())
        outputs.push_back(job.png);
    for (const fs::path& p : outputs) {
        // '-' means standard output to AtomicFile, but render prints its summary there.
        if (isStandardOutput(p))
            throw std::invalid_argument("render cannot write '-' (standard output carries its summary): name a file");
        checkWritable(p);
    }
    fs::path stemsPath = fs::path(job.stemsDirectory).lexically_normal();
    if (!stemsPath.empty() && !stemsPath.has_filename())
        stemsPath = stemsPath.parent_path();  // "stems/" -> "stems"
    if (!job.stemsDirectory.empty()) {
        // The stems' directory may be missing (it is then created), but its parent may not.
        std::error_code ec;
        const bool exists = fs::exists(stemsPath, ec);
        if (exists && !fs::is_directory(stemsPath, ec))
            throw std::runtime_error("cannot write stems to '" + job.stemsDirectory + "': it is not a directory");
        for (const char* name : kStemNames) {
            outputs.push_back(stemsPath / (std::string(name) + ".wav"));
            if (exists)
                checkWritable(outputs.back());
        }
        if (!exists)
            checkWritable(stemsPath);  // as a file name: its parent must exist and be writable
    }
    requireDistinct(outputs);

    const std::unique_ptr<Instrument> instrument = makeRenderInstrument(job);

    // Declared before the staged files, so a failure removes the temporaries, then the directory.
    std::unique_ptr<CreatedDirectory> stemsDirectory;
    if (!job.stemsDirectory.empty())
        stemsDirectory = std::make_unique<CreatedDirectory>(stemsPath);
    StagedFiles staged;
    WavStream& mix = staged.stageWav(job.out, job.sampleRate, format);
    std::array<WavStream*, kStringCount> stems{};
    if (!job.stemsDirectory.empty())
        for (int s = 0; s < kStringCount; ++s)
            stems[s] = &staged.stageWav(stemsPath / (std::string(kStemNames[s]) + ".wav"), job.sampleRate, format);
    AtomicFile* meters = job.meters.empty() ? nullptr : &staged.stage(job.meters);
    AtomicFile* png = job.png.empty() ? nullptr : &staged.stage(job.png);

    const RenderSettings settings = renderSettings(job);
    const std::int64_t total = renderLength(timeline, rate, job.tailSeconds);
    std::unique_ptr<WaveformEnvelope> envelope;
    if (png)
        envelope = std::make_unique<WaveformEnvelope>(total, kPhraseFigureColumns * kTailColumnsFactor);
    // A loudness target needs the whole render before the first sample can be written: it is kept in
    // memory then. Otherwise the render streams to its files and is measured on the way.
    LoudnessMeter meter(job.sampleRate);
    FileSink fileSink(mix, stems, envelope.get(), meter);
    MemorySink memorySink;
    RenderSink& sink = job.loudness ? static_cast<RenderSink&>(memorySink) : fileSink;

    Progress progress("render " + fs::path(job.out).filename().string(), static_cast<std::size_t>(total), job.progress);
    std::int64_t reported = 0;
    RenderOutcome outcome;
    outcome.stats = renderTimeline(*instrument, timeline, settings, sink, [&](std::int64_t done, std::int64_t) {
        progress.advance(static_cast<std::size_t>(done - reported));
        reported = done;
    });
    progress.finish();
    if (outcome.stats.nonFiniteSamples > 0)
        throw std::runtime_error("the instrument produced " + std::to_string(outcome.stats.nonFiniteSamples) +
                                 " non-finite samples; nothing was written (please report this with the input)");
    if (job.loudness) {
        outcome.loudness = normaliseLoudness(memorySink.mix, memorySink.stems, job.sampleRate, job.loudness,
                                             job.truePeakCeiling);
        outcome.stats.peak = outcome.loudness.samplePeak;
        constexpr std::size_t chunk = 65536;
        for (std::size_t at = 0; at < memorySink.mix.size(); at += chunk) {
            const std::size_t count = std::min(chunk, memorySink.mix.size() - at);
            std::array<const float*, kStringCount> stemChunk{};
            if (settings.stems)
                for (std::size_t s = 0; s < stemChunk.size(); ++s)
                    stemChunk[s] = memorySink.stems[s].data() + at;
            fileSink.block(memorySink.mix.data() + at,
                           settings.stems ? std::span<const float* const>(stemChunk) : std::span<const float* const>(),
                           static_cast<int>(count));
        }
    } else {
        outcome.loudness.integratedLufs = meter.integratedLufs();
        outcome.loudness.truePeakDbtp = meter.truePeakDb();
    }
    outcome.summary = summarise(outcome.stats.steps);
    outcome.inputSeconds = static_cast<double>(timeline.endSample) / rate;
    const double duration = static_cast<double>(outcome.stats.samples) / rate;
    if (envelope)
        envelope->shrinkTo(kPhraseFigureColumns);
    if (!job.compare.empty())  // its length, now that the ring-down has said where the render ends
        checkReference(job.compare, job.sampleRate, outcome.stats.samples);

    if (meters)
        writeMeters(*meters, outcome.stats.steps);
    if (png) {
        PhraseFigureInput figure;
        figure.title = title;
        figure.subtitle = seconds(duration) + " at " + std::to_string(job.sampleRate) + " Hz, peak " +
                          formatFixed(outcome.stats.peak, 3) + ", " + std::to_string(outcome.stats.steps.size()) +
                          " control steps";
        figure.seconds = duration;
        figure.waveform = envelope.get();
        figure.steps = &outcome.stats.steps;
        writePng(renderPhrase(figure), *png);
    }
    staged.commitAll();
    if (stemsDirectory)
        stemsDirectory->keep();
    if (!job.compare.empty())
        outcome.comparison = compareWithReference(job.out, job.compare, job.toleranceDb);

    const std::string detail = std::string(sampleFormatName(format)) + ", " + std::to_string(job.sampleRate) + " Hz, " + seconds(duration);
    outcome.clippedSamples = mix.clippedSamples();
    outcome.written.push_back({job.out, detail});
    for (int s = 0; s < kStringCount; ++s)
        if (stems[s])
            outcome.written.push_back({stems[s]->destination().string(), std::string(kStemNames[s]) + " string, " + detail});
    if (meters)
        outcome.written.push_back({job.meters, std::to_string(outcome.stats.steps.size()) + " control steps"});
    if (png)
        outcome.written.push_back({job.png, "figure"});
    return outcome;
}

} // namespace arco::cli
