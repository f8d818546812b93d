#pragma once
// The convex hull of a point set (incremental construction: Clarkson &
// Shor 1989; the horizon of the faces a new point sees is re-capped with
// triangles to that point). Used for the anatomical segments of §6.1,
// drawn from a handful of landmarks.

#include <Eigen/Core>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// The convex hull of `points` as a closed triangle mesh, corners counter-
/// clockwise seen from outside; its vertices are the hull's extreme points,
/// in the order of `points`. Points within 1e-9 of the bounding-box
/// diagonal of a face's plane count as on it (they are left out).
/// Throws InputError (io/parse_error.h) if the points do not span a volume
/// (fewer than 4, or all on one plane).
/// @param[in] points  #P positions (any unit)
TriMesh convex_hull(const std::vector<Eigen::Vector3d>& points);

}  // namespace vakhum
