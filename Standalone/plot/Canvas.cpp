#include "plot/Canvas.h"

#include "io/AtomicFile.h"
#include "plot/BitmapFont.h"

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include <png.h>

namespace arco::cli {

Canvas::Canvas(int width, int height, Rgb fill) : width_(width), height_(height)
{
    if (width <= 0 || height <= 0) {
        throw std::invalid_argument("canvas size must be positive, got " + std::to_string(width) + " x " +
                                    std::to_string(height));
    }
    pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    for (std::size_t i = 0; i < pixels_.size(); i += 3) {
        pixels_[i] = fill.r;
        pixels_[i + 1] = fill.g;
        pixels_[i + 2] = fill.b;
    }
    resetClip();
}

Rgb Canvas::pixel(int x, int y) const
{
    if (x < 0 || y < 0 || x >= width_ || y >= height_) {
        throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                std::to_string(width_) + " x " + std::to_string(height_) + " canvas");
    }
    const std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * 3];
    return {p[0], p[1], p[2]};
}

const std::uint8_t* Canvas::row(int y) const
{
    if (y < 0 || y >= height_) throw std::out_of_range("row " + std::to_string(y) + " is outside the canvas");
    return &pixels_[static_cast<std::size_t>(y) * width_ * 3];
}

void Canvas::setPixel(int x, int y, Rgb colour)
{
    if (!clip_.contains(x, y) || x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * 3];
    p[0] = colour.r;
    p[1] = colour.g;
    p[2] = colour.b;
}

void Canvas::fillRect(int x, int y, int width, int height, Rgb colour)
{
    // Intersect first: a huge rectangle (a band across a whole plot) must not loop over pixels
    // that are thrown away.
    const int left = std::max({x, clip_.x, 0});
    const int top = std::max({y, clip_.y, 0});
    const int right = std::min({x + width, clip_.right(), width_});
    const int bottom = std::min({y + height, clip_.bottom(), height_});
    for (int row = top; row < bottom; ++row)
        for (int column = left; column < right; ++column) setPixel(column, row, colour);
}

void Canvas::fillHatched(const PixelRect& rect, Rgb base, Rgb stripe, int spacing)
{
    spacing = std::max(2, spacing);
    const int stripeWidth = std::max(1, spacing / 4);
    const int left = std::max({rect.x, clip_.x, 0});
    const int top = std::max({rect.y, clip_.y, 0});
    const int right = std::min({rect.right(), clip_.right(), width_});
    const int bottom = std::min({rect.bottom(), clip_.bottom(), height_});
    for (int row = top; row < bottom; ++row)
        for (int column = left; column < right; ++column)
            setPixel(column, row, (column + row) % spacing < stripeWidth ? stripe : base);
}

void Canvas::strokeRect(const PixelRect& rect, Rgb colour, int thickness)
{
    fillRect(rect.x, rect.y, rect.width, thickness, colour);
    fillRect(rect.x, rect.bottom() - thickness, rect.width, thickness, colour);
    fillRect(rect.x, rect.y, thickness, rect.height, colour);
    fillRect(rect.right() - thickness, rect.y, thickness, rect.height, colour);
}

void Canvas::stamp(int x, int y, Rgb colour, int thickness)
{
    if (thickness <= 1) {
        setPixel(x, y, colour);
        return;
    }
    // Centred on (x, y); an even thickness leans one pixel towards the top-left.
    const int before = thickness / 2;
    fillRect(x - before, y - before, thickness, thickness, colour);
}

void Canvas::line(int x0, int y0, int x1, int y1, Rgb colour, int thickness)
{
    dashedLine(x0, y0, x1, y1, colour, thickness, 1, 0);
}

void Canvas::dashedLine(int x0, int y0, int x1, int y1, Rgb colour, int thickness, int dash, int gap)
{
    const int dx = std::abs(x1 - x0);
    const int dy = -std::abs(y1 - y0);
    const int stepX = x0 < x1 ? 1 : -1;
    const int stepY = y0 < y1 ? 1 : -1;
    const int period = std::max(1, dash) + std::max(0, gap);
    int error = dx + dy;
    for (int count = 0;; ++count) {
        if (count % period < std::max(1, dash)) stamp(x0, y0, colour, thickness);
        if (x0 == x1 && y0 == y1) break;
        const int doubled = 2 * error;
        if (doubled >= dy) {
            error += dy;
            x0 += stepX;
        }
        if (doubled <= dx) {
            error += dx;
            y0 += stepY;
        }
    }
}

void Canvas::fillCircle(int centreX, int centreY, int radius, Rgb colour)
{
    // The +radius term rounds the disc's edge outward, so small markers look round, not diamond.
    const int limit = radius * radius + radius;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (dx * dx + dy * dy <= limit) setPixel(centreX + dx, centreY + dy, colour);
}

void Canvas::text(int x, int y, std::string_view text, Rgb colour, int scale, TextDirection direction)
{
    scale = std::max(1, scale);
    const int boxLength = textWidth(text, scale);
    for (std::size_t k = 0; k < text.size(); ++k) {
        const Glyph& glyph = glyphFor(text[k]);
        const int along = static_cast<int>(k) * kGlyphAdvance * scale;
        for (int row = 0; row < kGlyphRows; ++row) {
            for (int column = 0; column < kGlyphWidth; ++column) {
                if (!glyph.ink(column, row)) continue;
                const int u = along + column * scale;  // position along the text
                const int v = row * scale;             // position across it, from the top of the glyph
                if (direction == TextDirection::Horizontal) {
                    fillRect(x + u, y + v, scale, scale, colour);
                } else {
                    // Turned counter-clockwise: the text's start is at the bottom of its box and the
                    // glyphs' tops face left.
                    fillRect(x + v, y + boxLength - u - scale, scale, scale, colour);
                }
            }
        }
    }
}

namespace {

struct PngErrorState {
    char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp message)
{
    auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message);
    png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// Kept free of C++ objects with destructors: libpng reports errors by longjmp, which skips them.
bool encodePng(std::FILE* file, const Canvas& canvas, PngErrorState& state)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
    if (png == nullptr) {
        std::snprintf(state.message, sizeof state.message, "libpng could not start");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        png_destroy_write_struct(&png, nullptr);
        std::snprintf(state.message, sizeof state.message, "libpng could not start");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(canvas.width()), static_cast<png_uint_32>(canvas.height()), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < canvas.height(); ++y) png_write_row(png, canvas.row(y));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

} // namespace

void savePng(const Canvas& canvas, const std::filesystem::path& path)
{
    AtomicFile file(path);  // checks the directory before anything is encoded
    writePng(canvas, file);
    file.commit();
}

void writePng(const Canvas& canvas, const AtomicFile& file)
{
    const auto fail = [&](const std::string& reason) {
        throw std::runtime_error("cannot write '" + file.destination().string() + "': " + reason);
    };
    std::FILE* out = std::fopen(file.tempPath().c_str(), "wb");
    if (out == nullptr) fail("cannot create temporary file '" + file.tempPath().string() + "': " + std::strerror(errno));
    PngErrorState state;
    const bool encoded = encodePng(out, canvas, state);
    // fclose flushes the last buffer, so a full disk may only show up here.
    const bool closed = std::fclose(out) == 0;
    if (!encoded) fail(std::string("PNG encoding failed: ") + state.message);
    if (!closed) fail("writing failed (disk full?)");
}

} // namespace arco::cli
