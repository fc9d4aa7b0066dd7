#pragma once
// Offline render tests for users' own CI (`arco render ... --compare ref.wav`, docs/render-tests.md):
// a render is compared, sample by sample, with a reference WAV that an earlier build wrote.

#include <cstdint>
#include <filesystem>
#include <string>

namespace arco::cli {

// Refuses, before anything is rendered, a reference that cannot be compared with the render: not a
// readable sound file, or of another sample rate, length or channel count (the message names which,
// with both values). `frames` is the render's length in samples; -1 leaves the length unchecked,
// for the check before a render whose tail ends when its ring-down does (checked again after it).
void checkReference(const std::filesystem::path& reference, int sampleRate, std::int64_t frames, int channels = 1);

struct Comparison {
    std::string reference;
    double maxDifferenceDb = 0.0;  // dB re full scale of the largest |render - reference|; -inf when equal
    double rmsDifferenceDb = 0.0;  // dB re full scale of the RMS difference; -inf when equal
    std::int64_t firstDifference = -1;  // the first sample that differs at all; -1 when none does
    double renderAtFirst = 0.0, referenceAtFirst = 0.0;
    double toleranceDb = -100.0;
    bool withinTolerance() const { return maxDifferenceDb <= toleranceDb; }
};

// Compares two mono WAVs of equal rate and length (checkReference), both read as written.
Comparison compareWithReference(const std::filesystem::path& rendered, const std::filesystem::path& reference,
                                double toleranceDb);

} // namespace arco::cli
