#include "vakhum/imaging/rgb_image.h"

#include <algorithm>
#include <cstdio>

namespace vakhum {

std::string hex_colour(const Rgb& colour) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", colour[0], colour[1], colour[2]);
  return text;
}

void fill_rectangle(RgbImage& image, long x0, long y0, long x1, long y1, Rgb colour) {
  const long w = static_cast<long>(image.width), h = static_cast<long>(image.height);
  for (long y = std::max(0L, y0); y < std::min(h, y1); ++y) {
    for (long x = std::max(0L, x0); x < std::min(w, x1); ++x) {
      image.set(static_cast<std::size_t>(x), static_cast<std::size_t>(y), colour);
    }
  }
}

}  // namespace vakhum
