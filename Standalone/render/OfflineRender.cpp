#include "render/OfflineRender.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arco::cli {

bool bowedStep(const StepReport& step)
{
    return step.bowSpeed > 0.0 && step.frogForce > 0.0;
}

RenderSummary summarise(const std::vector<StepReport>& steps)
{
    RenderSummary summary;
    std::array<double, kStringCount> eta{}, helmholtz{};
    double cpp = 0.0;
    std::size_t cppCount = 0;
    for (const StepReport& r : steps) {
        if (r.string < 0 || r.string >= kStringCount || !bowedStep(r))
            continue;
        StringSummary& s = summary.strings[static_cast<std::size_t>(r.string)];
        ++s.bowedSteps;
        eta[static_cast<std::size_t>(r.string)] += r.stickFraction;
        helmholtz[static_cast<std::size_t>(r.string)] += r.regime == Regime::Helmholtz ? 1.0 : 0.0;
        // A prominence of exactly 0 dB is the instrument saying it has not measured one (no frame yet).
        if (std::isfinite(r.cepstralPeakProminence) && r.cepstralPeakProminence != 0.0) {
            cpp += r.cepstralPeakProminence;
            ++cppCount;
        }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < summary.strings.size(); ++k) {
        StringSummary& s = summary.strings[k];
        s.meanStickFraction = s.bowedSteps ? eta[k] / static_cast<double>(s.bowedSteps) : nan;
        s.helmholtzShare = s.bowedSteps ? helmholtz[k] / static_cast<double>(s.bowedSteps) : nan;
    }
    summary.meanCepstralPeakProminence = cppCount ? cpp / static_cast<double>(cppCount) : nan;
    return summary;
}

} // namespace arco::cli
