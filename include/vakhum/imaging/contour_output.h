#pragma once
// The contours of a slice overlay as numbers: SVG (pixel coordinates over
// the slice image, one group per mesh, in its overlay colour) and CSV (one
// row per point, CT frame and pixel coordinates). Written atomically.

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/imaging/slice_overlay.h"

namespace vakhum {

/// SVG of width x height pixels; `background` (may be empty) is the slice PNG,
/// referenced by that path relative to the SVG, drawn under the contours.
void write_contours_svg(const std::filesystem::path& path, const SliceImage& image,
                        const std::vector<SliceContour>& contours, const std::string& background);

/// CSV: mesh,contour,closed,point,x,y,z,column,row (mm, CT frame; pixels).
void write_contours_csv(const std::filesystem::path& path, const std::vector<SliceContour>& contours);

}  // namespace vakhum
