#include "instrument/NoteLevel.h"

#include <algorithm>
#include <cmath>

#include "instrument/ViolinBody.h"

namespace arco {

void NoteLevel::prepare(const ViolinBody& body)
{
    std::array<double, kSteps> power{};
    for (int i = 0; i < kSteps; ++i) {
        const double g = body.sawtoothGain(kLowestHz * std::exp2(static_cast<double>(i) / kStepsPerOctave));
        power[static_cast<std::size_t>(i)] = g * g;
    }
    // Averaged over +-kSmoothingSteps (fewer at the table's ends).
    for (int i = 0; i < kSteps; ++i) {
        double sum = 0.0;
        int n = 0;
        for (int j = std::max(0, i - kSmoothingSteps); j <= std::min(kSteps - 1, i + kSmoothingSteps); ++j, ++n)
            sum += power[static_cast<std::size_t>(j)];
        levelDb_[static_cast<std::size_t>(i)] = sum > 0.0 ? 10.0 * std::log10(sum / n) : -120.0;
    }
    // The mean over the violin's range, G3 (196 Hz) to E6 (1318.5 Hz), by semitone.
    double mean = 0.0;
    int count = 0;
    for (int midi = 55; midi <= 88; ++midi, ++count)
        mean += interpolate(440.0 * std::exp2((midi - 69) / 12.0));
    mean /= count;
    for (double& level : levelDb_)
        level -= mean;
}

double NoteLevel::interpolate(double hz) const
{
    const double x = std::clamp(std::log2(hz / kLowestHz) * kStepsPerOctave, 0.0, static_cast<double>(kSteps - 1));
    const auto i = std::min(static_cast<int>(x), kSteps - 2);
    const double f = x - i;
    return levelDb_[static_cast<std::size_t>(i)] * (1.0 - f) + levelDb_[static_cast<std::size_t>(i + 1)] * f;
}

double NoteLevel::bodyLevelDb(double hz) const { return interpolate(hz); }

double NoteLevel::gain(double hz) const
{
    if (!(hz > 0.0))
        return 1.0;
    return std::pow(10.0, -kStrength * interpolate(hz) / 20.0);
}

} // namespace arco
