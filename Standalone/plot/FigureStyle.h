#pragma once
// The page geometry the full-width figures share (episode, phrase, fingering): text scales, the
// canvas width, the outer margin and the gap between blocks. Newer figures take them from here so
// the figures keep one look; the older ones still carry their own copies of the same numbers.

namespace arco::cli::style {

inline constexpr int kTextScale = 2;   // tick labels, legends, subtitles
inline constexpr int kTitleScale = 3;
inline constexpr int kFigureWidth = 1400;
inline constexpr int kMargin = 24;
inline constexpr int kGap = 10;

} // namespace arco::cli::style
