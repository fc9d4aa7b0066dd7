#pragma once
// Mono PCM WAV output of rendered string velocity/force signals, via libsndfile.

#include <cstddef>
#include <filesystem>

#include "io/AtomicFile.h"
#include <span>
#include <vector>

namespace arco::cli {

struct WavOptions {
    // Scale so the largest |sample| becomes `peak`. Engine signals are in physical units
    // (m/s, N), not in [-1, 1], so without this most renders would be silent or clip.
    bool normalise = true;
    double peak = 0.891;   // -1 dBFS: headroom for inter-sample peaks after resampling/encoding
    // Normalisation never raises a signal by more than this (60 dB). Without a cap a render at
    // 1e-6 N, or one that is rounding noise, is written as full-scale audio; capped, a quiet render
    // stays quiet, and the result says so (gainCapped).
    double maxGain = 1000.0;
    int bitDepth = 24;     // 24 or 16
};

struct WavWriteResult {
    double gain = 1.0;               // every sample was multiplied by this before writing
    bool gainCapped = false;         // normalising would have needed more than WavOptions::maxGain
    double inputPeak = 0.0;          // largest |sample| before the gain
    int fileSampleRate = 0;          // the rate stored in the file: the requested rate, rounded
    std::size_t clippedSamples = 0;  // samples outside [-1, 1] after the gain, clipped (never wrapped)
};

// Writes `samples` as a mono PCM WAV at `path`, atomically (see AtomicFile): on any failure the
// destination is left as it was and no temporary file remains.
//
// WAV stores an integer sample rate, but the engine's rate is a double (e.g. 32072.7 Hz for a
// string whose grid fixes the time step). The file carries std::lround(sampleRate); the samples
// are not resampled, so a player reproduces pitch with a relative error below 0.5/sampleRate
// (under 0.03 cents at 32 kHz).
//
// Throws std::invalid_argument for an empty span, any NaN/Inf sample, a sample rate that does not
// round to a positive int, a bit depth other than 16/24 or, when normalising, a peak outside
// (0, 1] or a gain cap below 1; std::runtime_error naming the path if the file cannot be written.
WavWriteResult writeWav(const std::filesystem::path& path, std::span<const double> samples, double sampleRate,
                        const WavOptions& options = {});
// The same into the file's temporary, without committing it (OutputSet commits).
WavWriteResult writeWav(const AtomicFile& file, std::span<const double> samples, double sampleRate,
                        const WavOptions& options = {});

// Reads the first channel of any file libsndfile can open, as doubles in [-1, 1]; sets
// `sampleRate` to the file's rate. Throws std::runtime_error naming the path on failure.
std::vector<double> readWav(const std::filesystem::path& path, double& sampleRate);

} // namespace arco::cli
