#pragma once
// The two commands of the bow (paper section "Formulation"), and the two limits every command
// obeys: an increment is rate-limited per control step, and the command that results is clamped
// into the string's box. The offline episodes, the data sets and the instrument all go through
// these; nothing else clamps a command.

#include <algorithm>

#include "control/ControlFeatures.h"
#include "control/ControlSettings.h"

namespace arco {

struct BowCommands {
    double frogForce = 1.6;   // N
    double bowSpeed = 0.30;   // m/s
};

// Each component of an increment limited to its rate (per control step).
inline ControlIncrement limitRate(const ControlIncrement& increment, const ControlSettings& settings)
{
    return {std::clamp(increment.frogForce, -settings.maxFrogForceStep, settings.maxFrogForceStep),
            std::clamp(increment.bowSpeed, -settings.maxBowSpeedStep, settings.maxBowSpeedStep)};
}

// A frog force clamped into the box.
inline double clampFrogForce(double frogForce, const CommandBox& box)
{
    return std::clamp(frogForce, box.frogForceMin, box.frogForceMax);
}

// Both commands clamped into the box.
inline BowCommands clampToBox(const BowCommands& commands, const CommandBox& box)
{
    return {clampFrogForce(commands.frogForce, box), std::clamp(commands.bowSpeed, box.bowSpeedMin, box.bowSpeedMax)};
}

} // namespace arco
