#pragma once
/// \file Image.h
/// An 8-bit RGB image in memory and its PNG file form (no VTK types).

#include <cstdint>
#include <string>
#include <vector>

namespace pvgrid {

/// Pixels row by row, top row first, 3 bytes (R, G, B) per pixel.
struct RgbImage {
  /// Width in pixels.
  int width = 0;
  /// Height in pixels.
  int height = 0;
  /// width * height * 3 bytes.
  std::vector<std::uint8_t> pixels;

  /// Pointer to pixel (x, y), y = 0 at the top.
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

/// Writes `image` as a PNG file, atomically (temporary file, then rename); throws FileError.
void writePng(const RgbImage& image, const std::string& path);

/// Reads a PNG file (grey, grey+alpha, RGB or RGBA; alpha dropped); throws FileError.
RgbImage readPng(const std::string& path);

}  // namespace pvgrid
