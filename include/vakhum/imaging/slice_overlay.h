#pragma once
// Bone contours on a CT slice (guide Figure 1: "a 3D femoral bone model
// together with the original image data source"). The meshes are in the CT
// frame (§3.2), so their section by the slice plane is drawn where it falls,
// with no registration.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/rgb_image.h"
#include "vakhum/surface/plane_section.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {


/// A distinct colour for the index-th mesh (a palette of 8, then repeated).
Rgb overlay_colour(std::size_t index);

struct SliceContour {
  std::string mesh;     ///< the mesh's name (its file name)
  Rgb colour{};
  PlaneContour contour; ///< CT frame, mm
  std::vector<Eigen::Vector2d> pixels;  ///< the same points as (column, row) of the slice image
};

/// The contours of `mesh` on the plane of `image`, with their pixel positions.
std::vector<SliceContour> slice_contours(const SliceImage& image, const TriMesh& mesh, const std::string& name,
                                         const Rgb& colour);

/// The grey image as RGB, with every contour drawn on it one pixel wide.
std::vector<std::uint8_t> draw_contours(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey,
                                        const std::vector<SliceContour>& contours);

}  // namespace vakhum
