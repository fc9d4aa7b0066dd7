#pragma once
// The acoustic descriptors of a recording, frame by frame: cepstral peak prominence (the paper's
// eq. (cpp), CepstralPeakProminence.h) and harmonicity (Harmonicity.h) on the same 50 ms frames at
// a 10 ms hop, frames starting at 0, hop, 2 hop, ... while a whole frame fits. Offline: allocates.

#include <cstddef>
#include <span>
#include <vector>

#include "diagnostics/CepstralPeakProminence.h"

namespace arco {

struct AcousticFrame {
    double time = 0.0;          // s, the frame's centre
    double cpp = 0.0;           // natural-log units
    double quefrency = 0.0;     // s, q*
    double harmonicity = 0.0;   // NaN for a frame with nothing to measure
    double f0 = 0.0;            // Hz, the detected fundamental
};

struct AcousticSummary {
    double cppMean = 0.0, cppSd = 0.0;  // over frames (sd with n - 1); NaN without frames
    double harmonicity = 0.0;           // mean over the frames where it is defined; NaN if none
    int frames = 0;
};

// What to keep of every frame for a picture (spectrogram / cepstrogram): nothing by default.
struct FrameImages {
    double maxFrequency = 0.0;   // Hz; > 0 keeps ln power of bins 0 .. maxFrequency per frame
    double maxQuefrency = 0.0;   // s; > 0 keeps the cepstrum of samples 0 .. maxQuefrency per frame
    CppSettings settings;        // frames of the pictures (the paper shows a shorter frame)
};

struct AcousticAnalysis {
    std::vector<AcousticFrame> frames;
    AcousticSummary summary;
    // Only when asked for (FrameImages): one row per picture frame, with its own frame times.
    std::vector<double> imageTimes;                // s, frame centres
    std::vector<std::vector<float>> logPower;      // ln P (frame peak normalised to 1), per bin
    std::vector<std::vector<float>> cepstrum;      // C[n], per quefrency sample
    double binHertz = 0.0;                         // of logPower
    double sampleRate = 0.0;                       // of the signal (cepstrum samples are 1/fs)
};

AcousticAnalysis analyseAcoustics(std::span<const double> signal, double sampleRate, const CppSettings& settings = {},
                                  const FrameImages& images = {});

AcousticSummary summariseFrames(std::span<const AcousticFrame> frames);

} // namespace arco
