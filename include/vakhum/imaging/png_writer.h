#pragma once
// PNG output with libpng: 8-bit grey (a windowed slice), 8-bit RGB (a slice
// with contours drawn on it) and 16-bit grey (the HU values, losslessly).
// Every file is written atomically (io/atomic_output.h). The in-memory
// variants, for the website's slice previews, encode the same pixels with
// the same libpng code for speed rather than size: zlib level 1 and the Sub
// filter on every row, against the files' level 3 with libpng's adaptive
// filters (a CT slice with contours: 5.6 instead of 8.6 ms of CPU, 29 instead
// of 23 KiB; docs/previews.md).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vakhum {

/// The 16-bit PNG stores HU + hu_png_offset, so that every int16 HU fits.
inline constexpr int hu_png_offset = 32768;

/// The PNG bytes of an 8-bit grey image: `grey` is width * height bytes,
/// row-major. Throws InputError for an empty or oversized image,
/// std::invalid_argument when `grey` has another size.
std::string png_grey8(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey);

/// The PNG bytes of an 8-bit RGB image: `rgb` is width * height * 3 bytes, row-major.
std::string png_rgb8(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb);

/// `grey`: width * height bytes, row-major.
void write_png_grey8(const std::filesystem::path& path, std::size_t width, std::size_t height,
                     const std::vector<std::uint8_t>& grey);

/// `rgb`: width * height * 3 bytes, row-major.
void write_png_rgb8(const std::filesystem::path& path, std::size_t width, std::size_t height,
                    const std::vector<std::uint8_t>& rgb);

/// `hu`: width * height values, rounded to the nearest HU and clamped to int16,
/// stored as HU + hu_png_offset; a tEXt "Comment" chunk says so.
void write_png_hu16(const std::filesystem::path& path, std::size_t width, std::size_t height,
                    const std::vector<float>& hu);

}  // namespace vakhum
