#include "control/ControlStep.h"

#include <algorithm>
#include <cmath>

namespace arco {

ControlFeatures controlFeatures(const StickSlipMetrics& m, double strokePosition, double amplitude, double targetF0,
                                double targetAmplitude, const BowCommands& commands, const ControlSettings& settings)
{
    const double fClip = settings.frequencyErrorClip;
    const double aClip = settings.amplitudeErrorClip;
    ControlFeatures z{};
    z[kStroke] = strokePosition;
    z[kRegimeLabel] = regimeLabel(m.regime);
    z[kStick] = m.stickFraction;
    z[kFrequencyError] = std::isfinite(m.slipFrequency) ? std::clamp(targetF0 - m.slipFrequency, -fClip, fClip) : fClip;
    z[kAmplitudeError] = amplitude > 0.0 ? std::clamp(std::log10(targetAmplitude / amplitude), -aClip, aClip) : aClip;
    z[kFrogForce] = commands.frogForce;
    z[kBowSpeed] = commands.bowSpeed;
    return z;
}

BowCommands applyIncrement(const BowCommands& commands, ControlIncrement inc, const ControlSettings& settings,
                           const CommandBox& box, bool& nonFinite)
{
    nonFinite = !std::isfinite(inc.frogForce) || !std::isfinite(inc.bowSpeed);
    if (nonFinite)
        inc = {};
    inc = limitRate(inc, settings);
    return clampToBox({commands.frogForce + inc.frogForce, commands.bowSpeed + inc.bowSpeed}, box);
}

} // namespace arco
