#include "diagnostics/NoteListening.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace arco {

namespace {

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    const double at = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

} // namespace

double centsBetween(double f, double reference) { return 1200.0 * std::log2(f / reference); }

double equalTemperedHz(double midiNote, double a4) { return a4 * std::exp2((midiNote - 69.0) / 12.0); }

NoteMeasure measureNote(std::span<const PitchFrame> frames, const NoteWindow& w)
{
    if (!(w.steadyTo > w.steadyFrom))
        throw std::invalid_argument("note window: steadyTo (" + std::to_string(w.steadyTo) + ") must follow steadyFrom (" +
                                    std::to_string(w.steadyFrom) + ")");
    if (!(w.targetHz > 0.0))
        throw std::invalid_argument("note window: target must be positive, got " + std::to_string(w.targetHz));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    NoteMeasure m;
    std::vector<double> periodicCents, allCents;
    int periodic = 0;
    for (const PitchFrame& f : frames) {
        if (f.time < w.steadyFrom || f.time > w.steadyTo || !std::isfinite(f.f0))
            continue;
        const double c = centsBetween(f.f0, w.targetHz);
        allCents.push_back(c);
        if (f.periodic()) {
            periodicCents.push_back(c);
            ++periodic;
        }
    }
    m.frames = static_cast<int>(allCents.size());
    if (allCents.empty()) {
        m.f0 = m.cents = m.spreadCents = m.settlingSeconds = nan;
        return m;
    }
    const std::vector<double>& use = periodicCents.empty() ? allCents : periodicCents;
    m.cents = percentile(use, 0.5);
    m.f0 = w.targetHz * std::exp2(m.cents / 1200.0);
    m.spreadCents = percentile(use, 0.9) - percentile(use, 0.1);
    m.periodicShare = static_cast<double>(periodic) / static_cast<double>(allCents.size());

    // Walk back from the end of the steady window to the last unsettled frame.
    double settledFrom = nan;
    for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
        const PitchFrame& f = *it;
        if (f.time > w.steadyTo)
            continue;
        if (f.time < w.onset)
            break;
        const bool settled = f.periodic() && std::isfinite(f.f0) &&
                             std::fabs(centsBetween(f.f0, m.f0)) <= w.settleCents;
        if (!settled)
            break;
        settledFrom = f.time;
    }
    m.settlingSeconds = std::isfinite(settledFrom) ? std::max(0.0, settledFrom - w.onset) : nan;
    return m;
}

} // namespace arco
