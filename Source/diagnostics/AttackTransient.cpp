#include "diagnostics/AttackTransient.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace arco {

void checkAttackCriteria(const AttackCriteria& c, double sampleRate, double nominalF0)
{
    const auto fail = [](const std::string& what, double value) {
        throw std::invalid_argument("attack measurement: " + what + ", got " + std::to_string(value));
    };
    if (!(sampleRate > 0.0) || !std::isfinite(sampleRate))
        fail("sample rate must be positive", sampleRate);
    if (!(nominalF0 > 0.0) || !std::isfinite(nominalF0))
        fail("nominal f0 must be positive", nominalF0);
    if (!(c.stickThresholdRatio >= 0.0) || !std::isfinite(c.stickThresholdRatio))
        fail("stick threshold ratio must be finite and >= 0", c.stickThresholdRatio);
    if (!(c.thresholdFloor >= 0.0) || !std::isfinite(c.thresholdFloor))
        fail("threshold floor must be finite and >= 0", c.thresholdFloor);
    if (c.regularPeriods < 1)
        fail("regular periods must be at least 1", c.regularPeriods);
    if (!(c.periodTolerance >= 0.0 && c.periodTolerance <= 1.0))
        fail("period tolerance must be in [0, 1]", c.periodTolerance);
    if (!(c.minimumStick >= 0.0 && c.minimumStick <= 1.0))
        fail("minimum stick fraction must be in [0, 1]", c.minimumStick);
}

AttackSlipCounter::AttackSlipCounter(double sampleRate, double nominalF0, const AttackCriteria& criteria)
    : sampleRate_(sampleRate), period_(1.0 / nominalF0), criteria_(criteria)
{
    checkAttackCriteria(criteria, sampleRate, nominalF0);
}

void AttackSlipCounter::reset()
{
    onsets_.clear();
    stuckBefore_.clear();
    slipping_ = false;
    stuck_ = 0;
    samples_ = 0;
}

AttackTransient AttackSlipCounter::result(double periodLimit) const
{
    const std::size_t regular = static_cast<std::size_t>(criteria_.regularPeriods);
    for (std::size_t k = 0; k + regular < onsets_.size(); ++k) {
        bool ok = true;
        for (std::size_t j = 0; j < regular && ok; ++j) {
            const double intervalSamples = static_cast<double>(onsets_[k + j + 1] - onsets_[k + j]);
            const double interval = intervalSamples / sampleRate_;
            const double stickFraction = stuckBefore_[k + j + 1] / intervalSamples;
            ok = std::fabs(interval / period_ - 1.0) < criteria_.periodTolerance &&
                 stickFraction > criteria_.minimumStick;
        }
        if (ok)
            return {true, static_cast<int>(k), onsets_[k] / sampleRate_ / period_};
    }
    return {false, static_cast<int>(onsets_.size()), periodLimit};
}

} // namespace arco
