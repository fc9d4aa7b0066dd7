#include "plot/Palette.h"

#include <algorithm>
#include <cmath>

namespace arco::cli {

Rgb regimeColour(Regime regime)
{
    switch (regime) {
    case Regime::Helmholtz: return {196, 22, 42};          // strong crimson
    case Regime::MultipleSlipping: return {240, 216, 160};  // light sand
    case Regime::Raucous: return {215, 196, 230};           // light lavender
    case Regime::Subharmonic: return {184, 222, 200};       // light mint
    case Regime::Sticking: return {178, 206, 232};          // light steel blue
    case Regime::Slipping: return {222, 222, 216};          // pale grey
    }
    return ink::missingValue;
}

std::string_view regimeDisplayName(Regime regime)
{
    switch (regime) {
    case Regime::Helmholtz: return "Helmholtz";
    case Regime::MultipleSlipping: return "Multiple slipping";
    case Regime::Raucous: return "Raucous";
    case Regime::Subharmonic: return "Sub-harmonic";
    case Regime::Sticking: return "Sticking";
    case Regime::Slipping: return "Slipping";
    }
    return "Unknown";
}

Rgb sequentialColour(double value)
{
    if (std::isnan(value)) return ink::missingValue;
    // Anchor colours sampled along a viridis-like path; lightness rises monotonically, so the
    // scale still reads in grey scale.
    static constexpr Rgb anchors[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    constexpr int segments = static_cast<int>(std::size(anchors)) - 1;
    const double position = std::clamp(value, 0.0, 1.0) * segments;
    const int segment = std::min(static_cast<int>(position), segments - 1);
    const double t = position - segment;
    const auto mix = [t](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(a + (b - a) * t));
    };
    const Rgb& a = anchors[segment];
    const Rgb& b = anchors[segment + 1];
    return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

} // namespace arco::cli
