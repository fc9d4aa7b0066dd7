#include "diagnostics/Regime.h"

#include <array>
#include <cmath>

namespace arco {

namespace {

constexpr std::array allRegimes{Regime::Helmholtz, Regime::MultipleSlipping, Regime::Raucous,
                                Regime::Subharmonic, Regime::Sticking,         Regime::Slipping};

} // namespace

std::string_view regimeId(Regime regime)
{
    switch (regime) {
    case Regime::Helmholtz: return "helmholtz";
    case Regime::MultipleSlipping: return "multiple";
    case Regime::Raucous: return "raucous";
    case Regime::Subharmonic: return "subharmonic";
    case Regime::Sticking: return "sticking";
    case Regime::Slipping: return "slipping";
    }
    // Only reachable through a cast of an out-of-range integer; an id that regimeFromId rejects
    // keeps such a value from round-tripping into a file as a valid regime.
    return "unknown";
}

bool regimeFromId(std::string_view id, Regime& regime)
{
    for (Regime candidate : allRegimes) {
        if (regimeId(candidate) == id) {
            regime = candidate;
            return true;
        }
    }
    return false;
}

Regime classifyRegime(double stickFraction, double slipsPerPeriod, double jitter,
                      const RegimeThresholds& thresholds)
{
    // The stick-fraction extremes come first: with the bow never releasing or never gripping,
    // slip counts and timing describe noise, not a regime.
    if (stickFraction > thresholds.constantSticking)
        return Regime::Sticking;
    if (stickFraction < thresholds.constantSlipping)
        return Regime::Slipping;
    if (slipsPerPeriod > thresholds.multipleSlips)
        return Regime::MultipleSlipping;
    if (slipsPerPeriod < thresholds.subharmonicSlips)
        return Regime::Subharmonic;
    // NaN jitter means too few slips to measure spread; the comparison is false, as intended,
    // but spelled out so nobody "fixes" it into a NaN-propagating expression.
    const bool irregularSlips = !std::isnan(jitter) && jitter > thresholds.raucousJitter;
    // Periodic but with almost no stick phase is small-amplitude slipping, not Helmholtz motion.
    if (irregularSlips || stickFraction < thresholds.minimumStick)
        return Regime::Raucous;
    return Regime::Helmholtz;
}

} // namespace arco
