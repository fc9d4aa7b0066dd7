#pragma once
// An RGB raster to draw figures on, and its PNG output. Deliberately small: filled rectangles,
// lines, discs and bitmap text are all the figures need, and exact pixel colours (no
// anti-aliasing) let tests check a figure by reading single pixels back.

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace arco::cli {

class AtomicFile;

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
};

// A pixel rectangle: columns [x, x + width), rows [y, y + height).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    int right() const { return x + width; }
    int bottom() const { return y + height; }
    int centreX() const { return x + width / 2; }
    int centreY() const { return y + height / 2; }
    bool contains(int px, int py) const { return px >= x && px < right() && py >= y && py < bottom(); }
};

enum class TextDirection {
    Horizontal,
    Up,  // rotated 90 degrees counter-clockwise, reading bottom to top (y-axis titles)
};

class Canvas {
public:
    // Throws std::invalid_argument unless both dimensions are positive.
    Canvas(int width, int height, Rgb fill = {255, 255, 255});

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    // Throws std::out_of_range outside the canvas.
    Rgb pixel(int x, int y) const;
    // Packed RGB bytes of one row, the layout PNG rows need.
    const std::uint8_t* row(int y) const;

    // All drawing silently drops pixels outside the canvas and outside the clip rectangle, so
    // callers can draw data that runs past a plot's frame without checking every point.
    void setPixel(int x, int y, Rgb colour);
    void fillRect(int x, int y, int width, int height, Rgb colour);
    void fillRect(const PixelRect& rect, Rgb colour) { fillRect(rect.x, rect.y, rect.width, rect.height, colour); }
    // Diagonal stripes of `stripe` on `base`, anchored to the canvas rather than the rectangle, so
    // neighbouring hatched rectangles join into one seamless pattern.
    void fillHatched(const PixelRect& rect, Rgb base, Rgb stripe, int spacing);
    // Outline drawn inside `rect`.
    void strokeRect(const PixelRect& rect, Rgb colour, int thickness = 1);
    // Bresenham; a thickness above 1 stamps a square of that size at every step.
    void line(int x0, int y0, int x1, int y1, Rgb colour, int thickness = 1);
    // As line(), inked for `dash` steps, then blank for `gap` steps, repeating.
    void dashedLine(int x0, int y0, int x1, int y1, Rgb colour, int thickness, int dash, int gap);
    void fillCircle(int centreX, int centreY, int radius, Rgb colour);
    // Bitmap text (see BitmapFont.h) with its box's top-left corner at (x, y). Upward text's box
    // is the horizontal box turned on its side: textHeight wide, textWidth tall.
    void text(int x, int y, std::string_view text, Rgb colour, int scale = 1,
              TextDirection direction = TextDirection::Horizontal);

    const PixelRect& clip() const noexcept { return clip_; }
    void setClip(const PixelRect& clip) { clip_ = clip; }
    void resetClip() { clip_ = {0, 0, width_, height_}; }

private:
    void stamp(int x, int y, Rgb colour, int thickness);

    int width_;
    int height_;
    std::vector<std::uint8_t> pixels_;
    PixelRect clip_;
};

// Restricts drawing to a rectangle for the lifetime of the object, restoring the previous clip.
class ClipScope {
public:
    ClipScope(Canvas& canvas, const PixelRect& clip) : canvas_(canvas), saved_(canvas.clip()) { canvas.setClip(clip); }
    ~ClipScope() { canvas_.setClip(saved_); }
    ClipScope(const ClipScope&) = delete;
    ClipScope& operator=(const ClipScope&) = delete;

private:
    Canvas& canvas_;
    PixelRect saved_;
};

// Writes an 8-bit RGB PNG through AtomicFile: the destination is either the complete image or
// untouched. Throws std::runtime_error naming the path if it cannot be written.
void savePng(const Canvas& canvas, const std::filesystem::path& path);
// The same into the file's temporary, without committing it (OutputSet commits).
void writePng(const Canvas& canvas, const AtomicFile& file);

} // namespace arco::cli
