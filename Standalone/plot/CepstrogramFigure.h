#pragma once
// The paper's figure "cepstrogram": for each recording a short-time spectrum (upper panel, to
// 2 kHz) above its real cepstrum (lower panel, over the CPP search band), both against time.
// Darker is larger, so periodicity shows as a dark band at the quefrency of the period.

#include <string>
#include <vector>

#include "diagnostics/AcousticFrames.h"
#include "plot/Canvas.h"

namespace arco::cli {

struct CepstrogramPanel {
    std::string title;
    const AcousticAnalysis* analysis = nullptr;  // with images (FrameImages)
    double markSeconds = -1.0;                    // a dashed vertical line (e.g. a disturbance onset); < 0: none
};

struct CepstrogramRanges {
    double maxFrequency = 2000.0;  // Hz
    double minQuefrency = 0.8e-3, maxQuefrency = 6e-3;  // s
    double periodMark = 0.0;       // s, a tick right of each cepstrum at this quefrency (0: none)
};

// Two columns of panel pairs. Throws std::invalid_argument for an empty list or a panel without images.
Canvas renderCepstrogram(const std::vector<CepstrogramPanel>& panels, const CepstrogramRanges& ranges,
                         const std::string& title, const std::string& subtitle);

} // namespace arco::cli
