// PNG (ISO/IEC 15948) through libpng, into memory; the files are then written atomically.
#include "vakhum/imaging/png_writer.h"
#include "vakhum/io/parse_error.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <stdexcept>
#include <string>

#include "vakhum/io/atomic_output.h"

namespace vakhum {
namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}

// How hard to compress: the files at zlib level 3 with libpng's adaptive
// filter choice per row; the website's previews at level 1 with the Sub
// filter on every row (a third less CPU for a slice, a quarter more bytes).
enum class Effort { compact, fast };

// Encodes rows of `row_bytes` bytes each; false if libpng fails. Every C++
// object it needs is made before setjmp, as libpng's error path longjmps.
bool encode(std::string& out, const unsigned char* pixels, std::size_t width, std::size_t height, int colour_type,
            int bit_depth, std::size_t row_bytes, const char* comment, Effort effort) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, append_bytes, no_flush);
  if (effort == Effort::fast) {
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  } else {
    png_set_compression_level(png, 3);
  }
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_text text{};
  if (comment != nullptr) {
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = const_cast<char*>("Comment");
    text.text = const_cast<char*>(comment);
    png_set_text(png, info, &text, 1);
  }
  png_write_info(png, info);
  for (std::size_t row = 0; row < height; ++row) png_write_row(png, pixels + row * row_bytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// The PNG of the pixels; errors name `context` (the file, or "PNG").
std::string png_bytes(const std::string& context, const unsigned char* pixels, std::size_t width, std::size_t height,
                      int colour_type, int bit_depth, std::size_t bytes_per_pixel, Effort effort,
                      const char* comment = nullptr) {
  if (width == 0 || height == 0 || width > 0x7fffffff || height > 0x7fffffff) {
    throw InputError(context + ": cannot write a " + std::to_string(width) + " x " + std::to_string(height) + " PNG");
  }
  std::string out;
  if (!encode(out, pixels, width, height, colour_type, bit_depth, width * bytes_per_pixel, comment, effort)) {
    throw std::runtime_error(context + ": libpng failed to encode the image");
  }
  return out;
}

void check_size(const std::string& context, std::size_t actual, std::size_t expected) {
  if (actual != expected) {
    throw std::invalid_argument(context + ": " + std::to_string(expected) + " pixel values expected, " +
                                std::to_string(actual) + " given");
  }
}

std::string grey8(const std::string& context, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey,
                  Effort effort) {
  check_size(context, grey.size(), width * height);
  return png_bytes(context, grey.data(), width, height, PNG_COLOR_TYPE_GRAY, 8, 1, effort);
}

std::string rgb8(const std::string& context, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb,
                 Effort effort) {
  check_size(context, rgb.size(), width * height * 3);
  return png_bytes(context, rgb.data(), width, height, PNG_COLOR_TYPE_RGB, 8, 3, effort);
}

}  // namespace

std::string png_grey8(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey) {
  return grey8("PNG", width, height, grey, Effort::fast);
}

std::string png_rgb8(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb) {
  return rgb8("PNG", width, height, rgb, Effort::fast);
}

void write_png_grey8(const std::filesystem::path& path, std::size_t width, std::size_t height,
                     const std::vector<std::uint8_t>& grey) {
  write_file_atomically(path, grey8(path.string(), width, height, grey, Effort::compact));
}

void write_png_rgb8(const std::filesystem::path& path, std::size_t width, std::size_t height,
                    const std::vector<std::uint8_t>& rgb) {
  write_file_atomically(path, rgb8(path.string(), width, height, rgb, Effort::compact));
}

void write_png_hu16(const std::filesystem::path& path, std::size_t width, std::size_t height,
                    const std::vector<float>& hu) {
  check_size(path.string(), hu.size(), width * height);
  std::vector<unsigned char> big_endian(hu.size() * 2);  // PNG samples are big-endian
  for (std::size_t i = 0; i < hu.size(); ++i) {
    const long value = std::clamp(std::lround(hu[i]), -32768L, 32767L) + hu_png_offset;
    big_endian[2 * i] = static_cast<unsigned char>(value >> 8);
    big_endian[2 * i + 1] = static_cast<unsigned char>(value & 0xff);
  }
  write_file_atomically(path, png_bytes(path.string(), big_endian.data(), width, height, PNG_COLOR_TYPE_GRAY, 16, 2,
                                        Effort::compact, "vakhum: value = HU + 32768"));
}

}  // namespace vakhum
