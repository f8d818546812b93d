#pragma once
// Triangulation of one planar (or nearly planar) polygon given by its
// corners in order: a fan when the polygon is convex, ear clipping in the
// polygon's plane otherwise. Used by the readers of formats whose faces may
// have more than three corners (VRML IndexedFaceSet, and OBJ/PLY polygons).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace vakhum {

/// Largest polygon that is ear-clipped; bigger ones (never seen in surface
/// models) are fanned, which keeps the cost O(n).
constexpr std::size_t ear_clipping_max_corners = 1024;

/// Appends to `triangles` the n - 2 triangles of the polygon `corners`
/// (n >= 3), as indices into `corners`, wound like the polygon (the normal
/// of every triangle points to the side the polygon's Newell normal points
/// to). Appends nothing for n < 3. Collinear or self-intersecting polygons
/// still give n - 2 triangles (some may be degenerate), never an error.
/// @param[in] corners  #n corner positions, in polygon order
void triangulate_polygon(std::span<const Eigen::Vector3d> corners, std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace vakhum
