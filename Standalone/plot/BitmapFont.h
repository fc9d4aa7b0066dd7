#pragma once
// A tiny built-in bitmap font, so figures can carry labels without a font library.
//
// Every glyph is 5 pixels wide and 9 rows tall: rows 0-6 hold capitals, digits and ascenders,
// rows 7-8 the descenders of g, j, p, q, y and the comma. Text advances 6 pixels per character
// (one blank column between glyphs) and scales by whole pixels only, which keeps strokes crisp.

#include <array>
#include <cstdint>
#include <string_view>

namespace arco::cli {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphRows = 9;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;

// One bit per pixel: bit (kGlyphWidth - 1 - column) of rows[row] is set where the glyph has ink.
struct Glyph {
    std::array<std::uint8_t, kGlyphRows> rows{};
    bool ink(int column, int row) const { return (rows[row] >> (kGlyphWidth - 1 - column)) & 1u; }
};

// True for the characters the font draws; others render as a hollow box, so a missing glyph is
// visible in the figure rather than silently dropped.
bool hasGlyph(char c);
const Glyph& glyphFor(char c);

// Size of `text` rendered horizontally at `scale`; the box includes the descender rows.
int textWidth(std::string_view text, int scale);
int textHeight(int scale);

} // namespace arco::cli
