#pragma once
// A rendered phrase as a figure: the waveform on top, then for every string the bow touched its
// command trajectory (frog force and bow speed) and its stick fraction eta over time, with each
// control step shaded by its regime. One time axis runs through all panels.

#include <filesystem>
#include <string>
#include <vector>

#include "instrument/Meters.h"
#include "plot/Axes.h"
#include "plot/Canvas.h"

namespace arco::cli {

// The waveform reduced to one (min, max) pair per column of the figure.
class WaveformEnvelope {
public:
    WaveformEnvelope(std::int64_t totalSamples, int columns);
    void add(const float* samples, int count);
    // Re-bins what was seen into `columns` (fewer than were made): for a render that ended before
    // the total it was made for (arco render's tail stops once the ring-down is over).
    void shrinkTo(int columns);
    const std::vector<float>& minimum() const { return min_; }
    const std::vector<float>& maximum() const { return max_; }

private:
    std::int64_t total_, seen_ = 0;
    std::vector<float> min_, max_;
};

struct PhraseFigureInput {
    std::string title;
    std::string subtitle;
    double seconds = 0.0;  // length of the render
    const WaveformEnvelope* waveform = nullptr;
    const std::vector<StepReport>* steps = nullptr;
};

struct PhraseFigureLayout {
    int width = 0, height = 0;
    PlotArea waveform;
    std::vector<int> strings;          // which strings have panels (0..3 = G D A E)
    std::vector<PlotArea> force;       // per shown string, left axis (N)
    std::vector<PlotArea> speed;       // same rectangle, right axis (m/s)
    std::vector<PlotArea> stickFraction;
};

inline constexpr int kPhraseFigureColumns = 1166;  // the plot width in pixels

PhraseFigureLayout phraseFigureLayout(const PhraseFigureInput& input);
Canvas renderPhrase(const PhraseFigureInput& input);

} // namespace arco::cli
