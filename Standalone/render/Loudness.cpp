#include "render/Loudness.h"

#include <ebur128.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace arco::cli {

struct LoudnessMeter::State {
    ebur128_state* meter = nullptr;
    ~State()
    {
        if (meter)
            ebur128_destroy(&meter);
    }
};

LoudnessMeter::LoudnessMeter(int sampleRate) : state_(std::make_unique<State>())
{
    state_->meter = ebur128_init(1, static_cast<unsigned long>(sampleRate), EBUR128_MODE_I | EBUR128_MODE_TRUE_PEAK);
    if (!state_->meter)
        throw std::runtime_error("libebur128 could not start a loudness meter at " + std::to_string(sampleRate) + " Hz");
}

LoudnessMeter::~LoudnessMeter() = default;

void LoudnessMeter::add(const float* samples, std::size_t count)
{
    if (count > 0 && ebur128_add_frames_float(state_->meter, samples, count) != EBUR128_SUCCESS)
        throw std::runtime_error("libebur128 failed while measuring loudness (out of memory?)");
}

double LoudnessMeter::integratedLufs() const
{
    double lufs = -std::numeric_limits<double>::infinity();
    if (ebur128_loudness_global(state_->meter, &lufs) != EBUR128_SUCCESS)
        return -std::numeric_limits<double>::infinity();
    return lufs;  // libebur128 itself answers -HUGE_VAL when every block is gated out
}

double LoudnessMeter::truePeakDb() const
{
    double peak = 0.0;
    if (ebur128_true_peak(state_->meter, 0, &peak) != EBUR128_SUCCESS || !(peak > 0.0))
        return -std::numeric_limits<double>::infinity();
    return 20.0 * std::log10(peak);
}

LoudnessGain normalisationGain(double measuredLufs, double truePeakDbtp, double targetLufs, double ceilingDbtp)
{
    LoudnessGain g;
    if (!std::isfinite(measuredLufs))
        return g;
    g.gainDb = targetLufs - measuredLufs;
    if (std::isfinite(truePeakDbtp) && truePeakDbtp + g.gainDb > ceilingDbtp) {
        g.gainDb = ceilingDbtp - truePeakDbtp;
        g.limitedByCeiling = true;
    }
    return g;
}

} // namespace arco::cli
