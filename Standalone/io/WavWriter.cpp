#include "io/WavWriter.h"

#include "io/AtomicFile.h"
#include "io/WavStream.h"

#include <sndfile.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

struct SndfileCloser {
    void operator()(SNDFILE* file) const noexcept { sf_close(file); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

[[noreturn]] void failWrite(const fs::path& path, const std::string& reason)
{
    throw std::runtime_error("cannot write '" + path.string() + "': " + reason);
}

// Bad arguments are the caller's bug, not the file system's, hence a different exception type;
// the path is still named so a command line user can tell which output was refused.
[[noreturn]] void rejectArgument(const fs::path& path, const std::string& reason)
{
    throw std::invalid_argument("cannot write '" + path.string() + "': " + reason);
}

int pcmSubformat(const fs::path& path, int bitDepth)
{
    switch (bitDepth) {
    case 16: return SF_FORMAT_PCM_16;
    case 24: return SF_FORMAT_PCM_24;
    default: rejectArgument(path, "WAV bit depth must be 16 or 24, not " + std::to_string(bitDepth));
    }
}

int roundedSampleRate(const fs::path& path, double sampleRate)
{
    if (!std::isfinite(sampleRate) || sampleRate < 0.5 || sampleRate >= static_cast<double>(INT_MAX)) {
        rejectArgument(path, "sample rate must be a positive number, not " + std::to_string(sampleRate));
    }
    return static_cast<int>(std::lround(sampleRate));
}

// Validates every sample up front: a NaN found halfway through writing would otherwise cost
// a half-written temporary file, and libsndfile would silently turn it into some integer.
double peakOf(const fs::path& path, std::span<const double> samples)
{
    if (samples.empty()) rejectArgument(path, "no samples");
    double peak = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!std::isfinite(samples[i])) {
            rejectArgument(path, "sample " + std::to_string(i) + " is not finite (" + std::to_string(samples[i]) + ")");
        }
        peak = std::max(peak, std::abs(samples[i]));
    }
    return peak;
}

void applyGain(const fs::path& path, const WavOptions& options, WavWriteResult& result)
{
    if (!options.normalise) return;
    if (!(options.peak > 0.0 && options.peak <= 1.0)) {
        rejectArgument(path, "normalisation peak must be in (0, 1], not " + std::to_string(options.peak));
    }
    if (!(options.maxGain >= 1.0 && std::isfinite(options.maxGain))) {
        rejectArgument(path, "normalisation gain cap must be at least 1, not " + std::to_string(options.maxGain));
    }
    // Silence stays silence rather than becoming 0/0.
    if (!(result.inputPeak > 0.0)) return;
    result.gain = options.peak / result.inputPeak;
    result.gainCapped = result.gain > options.maxGain;
    if (result.gainCapped) result.gain = options.maxGain;
}

} // namespace

WavWriteResult writeWav(const fs::path& path, std::span<const double> samples, double sampleRate,
                        const WavOptions& options)
{
    AtomicFile file(path);
    const WavWriteResult result = writeWav(file, samples, sampleRate, options);
    file.commit();
    return result;
}

WavWriteResult writeWav(const AtomicFile& file, std::span<const double> samples, double sampleRate,
                        const WavOptions& options)
{
    const fs::path& path = file.destination();
    WavWriteResult result;
    result.inputPeak = peakOf(path, samples);
    applyGain(path, options, result);
    result.fileSampleRate = roundedSampleRate(path, sampleRate);

    SF_INFO info{};
    info.samplerate = result.fileSampleRate;
    info.channels = 1;
    info.format = wavContainerFor(samples.size(), options.bitDepth / 8) | pcmSubformat(path, options.bitDepth);
    if (!sf_format_check(&info)) {
        rejectArgument(path, "libsndfile rejects a mono " + std::to_string(options.bitDepth) + "-bit WAV at " +
                                 std::to_string(result.fileSampleRate) + " Hz");
    }

    SndfileHandle handle(sf_open(file.tempPath().c_str(), SFM_WRITE, &info));
    if (!handle) failWrite(path, sf_strerror(nullptr));
    // Without clipping libsndfile converts an out-of-range double by integer overflow, turning a
    // slight overshoot into a full-scale click of the opposite sign.
    configureSndfile(handle.get());

    // The gain is applied chunk by chunk so a long render is not duplicated in memory.
    constexpr std::size_t chunkSize = 8192;
    std::vector<double> chunk(std::min(samples.size(), chunkSize));
    for (std::size_t offset = 0; offset < samples.size(); offset += chunkSize) {
        const std::size_t count = std::min(chunkSize, samples.size() - offset);
        for (std::size_t i = 0; i < count; ++i) {
            chunk[i] = samples[offset + i] * result.gain;
            if (std::abs(chunk[i]) > 1.0) ++result.clippedSamples;
        }
        const sf_count_t written = sf_write_double(handle.get(), chunk.data(), static_cast<sf_count_t>(count));
        if (written != static_cast<sf_count_t>(count)) failWrite(path, sf_strerror(handle.get()));
    }

    // Closing writes the final header sizes, so its failure means a broken file.
    if (sf_close(handle.release()) != 0) failWrite(path, "closing the file failed (disk full?)");
    return result;
}

std::vector<double> readWav(const fs::path& path, double& sampleRate)
{
    SF_INFO info{};
    SndfileHandle handle(sf_open(path.c_str(), SFM_READ, &info));
    if (!handle) throw std::runtime_error("cannot read '" + path.string() + "': " + sf_strerror(nullptr));
    if (info.channels < 1 || info.frames < 0) throw std::runtime_error("cannot read '" + path.string() + "': no audio channels");

    const auto frames = static_cast<std::size_t>(info.frames);
    const auto channels = static_cast<std::size_t>(info.channels);
    std::vector<double> interleaved(frames * channels);
    const sf_count_t read = sf_readf_double(handle.get(), interleaved.data(), info.frames);
    if (read != info.frames) {
        throw std::runtime_error("cannot read '" + path.string() + "': file ends after " + std::to_string(read) +
                                 " of " + std::to_string(info.frames) + " frames");
    }

    std::vector<double> firstChannel(frames);
    for (std::size_t frame = 0; frame < frames; ++frame) firstChannel[frame] = interleaved[frame * channels];
    sampleRate = info.samplerate;
    return firstChannel;
}

} // namespace arco::cli
