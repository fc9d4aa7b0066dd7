#pragma once
// The colours every figure shares, so a regime looks the same in a map and in an episode.
//
// Helmholtz motion is the goal of bowing, so it alone is strong and saturated; the five failure
// regimes are light and desaturated, different enough in hue to tell apart but visually behind
// the playable region.

#include "diagnostics/Regime.h"
#include "plot/Canvas.h"

#include <array>
#include <string_view>

namespace arco::cli {

inline constexpr std::array kAllRegimes{Regime::Helmholtz, Regime::MultipleSlipping, Regime::Raucous,
                                        Regime::Subharmonic, Regime::Sticking,         Regime::Slipping};

Rgb regimeColour(Regime regime);
// "Helmholtz", "Multiple slipping", ...: the names a legend shows.
std::string_view regimeDisplayName(Regime regime);

// A perceptually ordered dark-blue -> green -> yellow scale for values in [0, 1] (clamped);
// NaN maps to ink::missingValue.
Rgb sequentialColour(double value);

namespace ink {
inline constexpr Rgb background{255, 255, 255};
inline constexpr Rgb text{30, 30, 30};
inline constexpr Rgb axis{60, 60, 60};
inline constexpr Rgb grid{232, 232, 232};
inline constexpr Rgb reference{110, 110, 110};     // dashed ideal / nominal lines
inline constexpr Rgb missingValue{200, 200, 200};  // a cell or step without a measurement
inline constexpr Rgb primaryLine{40, 40, 40};
inline constexpr Rgb force{31, 90, 170};
inline constexpr Rgb speed{214, 110, 0};
inline constexpr Rgb slipFrequency{0, 120, 110};
// Steps whose bow speed the disturbance protocol forced: hatched grey, a texture no regime uses.
inline constexpr Rgb overriddenBase{243, 243, 243};
inline constexpr Rgb overriddenStripe{196, 196, 196};
} // namespace ink

} // namespace arco::cli
