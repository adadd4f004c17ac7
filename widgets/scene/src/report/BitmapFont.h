#pragma once
/// \file BitmapFont.h
/// A built-in 5 x 7 pixel font for the report's plots (digits, letters, common punctuation;
/// lower case is drawn as upper case).

#include <cstdint>
#include <string>

#include "pvgrid/scene/Image.h"

namespace pvgrid::report {

/// An RGB colour.
struct Rgb {
  /// Red.
  std::uint8_t r = 0;
  /// Green.
  std::uint8_t g = 0;
  /// Blue.
  std::uint8_t b = 0;
};

/// Glyph cell width including one column of spacing, at scale 1.
inline constexpr int kGlyphAdvance = 6;
/// Glyph height at scale 1.
inline constexpr int kGlyphHeight = 7;

/// Sets pixel (x, y) when inside the image.
void putPixel(RgbImage& image, int x, int y, Rgb color);

/// Draws `text` with its top-left corner at (x, y), each font pixel `scale` x `scale`;
/// characters without a glyph are drawn as a small box. Vertical text reads bottom to top.
void drawText(RgbImage& image, int x, int y, const std::string& text, Rgb color, int scale = 1,
              bool vertical = false);

/// Width in pixels of `text` at `scale`.
int textWidth(const std::string& text, int scale = 1);

}  // namespace pvgrid::report
