#pragma once
// TIFF (Adobe TIFF 6.0) through libtiff: the guide's "TIFF image of each
// mesh" (chapter IV). 8-bit RGB, one strip per 64 rows, Deflate (Adobe)
// compression with horizontal differencing, an ImageDescription tag, and
// written atomically (io/atomic_output.h).

#include <filesystem>
#include <string>

#include "vakhum/imaging/rgb_image.h"

namespace vakhum {

/// Throws InputError for an empty image, std::runtime_error if libtiff fails.
void write_tiff_rgb8(const std::filesystem::path& path, const RgbImage& image, const std::string& description = {});

}  // namespace vakhum
