#pragma once
// What every bow controller answers: given the features of the step just played and the commands
// in force, which increments to ask for. The loop rate-limits and clamps whatever it is told.
// Implementations must not allocate in decide(): it runs inside the audio callback in the plugin.

#include "control/ControlFeatures.h"
#include "control/ControlSettings.h"

namespace arco {

// What the loop knows that is not a feature: used by controllers that read a map.
struct ControlContext {
    double strokePosition;   // s for the coming step
    double frogForce;        // N, current command
    double bowSpeed;         // m/s, current command
    const ControlSettings* settings;
    CommandBox box;          // the string's command box
};

class BowController {
public:
    virtual ~BowController() = default;
    // Called at the start of every stroke (recurrent controllers clear their state here).
    virtual void reset() {}
    virtual ControlIncrement decide(const ControlFeatures& features, const ControlContext& context) = 0;
};

// No control: the initial commands are held for the whole stroke.
class HoldController final : public BowController {
public:
    ControlIncrement decide(const ControlFeatures&, const ControlContext&) override { return {}; }
};

} // namespace arco
