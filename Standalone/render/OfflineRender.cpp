#include "render/OfflineRender.h"

namespace arco::cli {

bool bowedStep(const StepReport& step)
{
    return step.bowSpeed > 0.0 && step.frogForce > 0.0;
}

} // namespace arco::cli
