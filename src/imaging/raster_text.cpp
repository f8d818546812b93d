// Text through FreeType 2: each glyph rendered as an 8-bit coverage bitmap
// (FT_RENDER_MODE_NORMAL) and blended onto the image.
#include "vakhum/imaging/raster_text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace vakhum {
namespace {

// The font is loaded once; FreeType faces are not thread-safe, so every use
// holds the mutex.
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;

  Font() {
    const char* from_environment = std::getenv("VAKHUM_FONT");
    const std::string file = from_environment != nullptr && *from_environment ? from_environment : VAKHUM_FONT_FILE;
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType could not start");
    if (FT_New_Face(library, file.c_str(), 0, &face) != 0) {
      FT_Done_FreeType(library);
      throw std::runtime_error(file + ": cannot load the font for the picture's text (install fonts-dejavu-core, "
                                      "or name a TrueType font in VAKHUM_FONT)");
    }
  }
  ~Font() {
    FT_Done_Face(face);
    FT_Done_FreeType(library);
  }
};

Font& font() {
  static Font instance;
  return instance;
}

// The next code point of UTF-8 `text` from `i`; a malformed byte is taken as
// Latin-1, so that nothing is lost silently.
char32_t next_code_point(const std::string& text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  int length = lead < 0x80 ? 1 : (lead >> 5) == 6 ? 2 : (lead >> 4) == 14 ? 3 : (lead >> 3) == 30 ? 4 : 0;
  if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) {
    ++i;
    return lead;
  }
  char32_t code = length == 1 ? lead : lead & (0x7f >> length);
  for (int k = 1; k < length; ++k) {
    if ((byte(i + static_cast<std::size_t>(k)) >> 6) != 2) {
      ++i;
      return lead;
    }
    code = (code << 6) | (byte(i + static_cast<std::size_t>(k)) & 0x3f);
  }
  i += static_cast<std::size_t>(length);
  return code;
}

// Lays out `text`; with an image, draws it. Returns the advance, px.
long lay_out(RgbImage* image, long left, long baseline, const std::string& text, const TextStyle& style) {
  Font& f = font();
  std::lock_guard lock(f.mutex);
  FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(std::max(1, style.pixel_height)));
  long pen = left;
  for (std::size_t i = 0; i < text.size();) {
    const char32_t code = next_code_point(text, i);
    if (FT_Load_Char(f.face, code, image != nullptr ? FT_LOAD_RENDER : FT_LOAD_DEFAULT) != 0) continue;
    const FT_GlyphSlot glyph = f.face->glyph;
    if (image != nullptr) {
      const FT_Bitmap& bitmap = glyph->bitmap;
      for (unsigned row = 0; row < bitmap.rows; ++row) {
        const long y = baseline - glyph->bitmap_top + static_cast<long>(row);
        if (y < 0 || y >= static_cast<long>(image->height)) continue;
        for (unsigned column = 0; column < bitmap.width; ++column) {
          const long x = pen + glyph->bitmap_left + static_cast<long>(column);
          if (x < 0 || x >= static_cast<long>(image->width)) continue;
          const unsigned coverage = bitmap.buffer[static_cast<long>(row) * bitmap.pitch + column];
          if (coverage == 0) continue;
          const auto ux = static_cast<std::size_t>(x), uy = static_cast<std::size_t>(y);
          Rgb blended = image->at(ux, uy);
          for (int c = 0; c < 3; ++c) {
            blended[c] = static_cast<std::uint8_t>((style.colour[c] * coverage + blended[c] * (255 - coverage)) / 255);
          }
          image->set(ux, uy, blended);
        }
      }
    }
    pen += glyph->advance.x >> 6;  // 26.6 fixed point
  }
  return pen - left;
}

}  // namespace

long draw_text(RgbImage& image, long left, long baseline, const std::string& text, const TextStyle& style) {
  return lay_out(&image, left, baseline, text, style);
}

long text_width(const std::string& text, const TextStyle& style) { return lay_out(nullptr, 0, 0, text, style); }

}  // namespace vakhum
