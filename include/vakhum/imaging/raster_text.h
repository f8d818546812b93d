#pragma once
// Text drawn into an RgbImage with FreeType (anti-aliased, DejaVu Sans):
// the titles and colour-bar labels of the rendered pictures. The font is
// the file found when vakhum was built (Debian fonts-dejavu-core), or the
// one named by the environment variable VAKHUM_FONT.

#include <string>

#include "vakhum/imaging/rgb_image.h"

namespace vakhum {

struct TextStyle {
  int pixel_height = 16;  ///< the em size, px
  Rgb colour = {0, 0, 0};
};

/// Draws UTF-8 `text` with its baseline at row `baseline`, starting at
/// column `left`; clipped to the image. Returns the advance width, px.
/// Throws std::runtime_error if the font cannot be loaded.
long draw_text(RgbImage& image, long left, long baseline, const std::string& text, const TextStyle& style);

/// The advance width `text` would take, px.
long text_width(const std::string& text, const TextStyle& style);

}  // namespace vakhum
