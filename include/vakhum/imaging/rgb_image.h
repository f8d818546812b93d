#pragma once
// RgbImage: an 8-bit RGB picture in memory, the canvas of the software
// renderer (fe/fe_render.h) and of the text drawn on it (raster_text.h),
// written by the PNG and TIFF writers.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vakhum {

using Rgb = std::array<std::uint8_t, 3>;

/// "#rrggbb", the colour as SVG, CSS and JSON write it.
std::string hex_colour(const Rgb& colour);

struct RgbImage {
  std::size_t width = 0;
  std::size_t height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height * 3 bytes, row-major, top row first

  RgbImage() = default;
  RgbImage(std::size_t w, std::size_t h, Rgb fill) : width(w), height(h), pixels(w * h * 3) {
    for (std::size_t i = 0; i < w * h; ++i) set(i % w, i / w, fill);
  }
  void set(std::size_t x, std::size_t y, Rgb colour) {
    std::uint8_t* p = &pixels[(y * width + x) * 3];
    p[0] = colour[0];
    p[1] = colour[1];
    p[2] = colour[2];
  }
  Rgb at(std::size_t x, std::size_t y) const {
    const std::uint8_t* p = &pixels[(y * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

/// Fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
void fill_rectangle(RgbImage& image, long x0, long y0, long x1, long y1, Rgb colour);

}  // namespace vakhum
