#pragma once
// inside_grid: which points of a regular grid lie inside a closed surface,
// by ray parity along the grid's rows (the scanline way of voxelising a
// solid: Nooruddin & Turk 2003, "Simplification and repair of polygonal
// models using volumetric techniques", IEEE TVCG 9(2), §3.1 parity count).
//
// Each row of points (fixed j, k) is a line parallel to x. Every triangle
// is projected on the y-z plane once and tested against the rows its box
// covers; where it covers a row, the x at which the row crosses it is
// kept. A point is inside when an odd number of crossings lie at smaller
// x. The cost is one pass over the triangles plus a sort per row.
//
// Robustness. A row through a vertex or along an edge of the projection
// must be counted once, not zero or two times. The point-in-triangle test
// is made as if the row were shifted by (epsilon, epsilon^2) in (y, z),
// epsilon infinitely small (simulation of simplicity: Edelsbrunner &
// Muecke 1990, ACM TOG 9(1)): an orientation that is exactly 0 takes the
// sign of the epsilon term, then of the epsilon^2 term. Each edge is
// evaluated in one canonical direction (its lexicographically smaller
// end first) and negated for the other, so that the two triangles of a
// shared edge agree bit for bit on which side the row passes. Points whose
// x equals a crossing's x are on the surface; they get either answer.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// Classifies the points first + spacing * (i, j, k), 0 <= i < counts[0],
/// 0 <= j < counts[1], 0 <= k < counts[2].
/// @param[in] surface  closed and consistently oriented (not checked here:
///                     the parity of an open surface means nothing)
/// @return #counts[0]*counts[1]*counts[2] flags, 1 inside, 0 outside, at
///         index i + counts[0] * (j + counts[1] * k)
/// Work is spread over `threads` threads (parallel_for; 0: all cores).
std::vector<std::uint8_t> inside_grid(const TriMesh& surface, const Eigen::Vector3d& first, double spacing,
                                      const std::array<std::size_t, 3>& counts, std::size_t threads = 0);

}  // namespace vakhum
