#pragma once
// Triangle-triangle intersection tests (Möller, "A fast triangle-triangle
// intersection test", Journal of Graphics Tools 2(2), 1997: plane
// rejection, then the overlap of the two intervals the triangles cut on
// the line where their planes meet; coplanar triangles in 2D).
//
// Floating point, no exact predicates: a corner closer to the other plane
// than about 1e-12 of the triangles' size counts as lying in it, so that
// touching triangles are reported (closed sets) and exactly coplanar data
// (synthetic meshes, duplicated facets) takes the 2D path.

#include <Eigen/Core>

namespace vakhum {

/// True if triangles (a0 a1 a2) and (b0 b1 b2) share at least one point,
/// touching included. Both must be non-degenerate.
bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// True if segment (s0 s1) and triangle (t0 t1 t2) share at least one
/// point, touching included. The triangle must be non-degenerate.
bool segment_intersects_triangle(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const Eigen::Vector3d& t0,
                                 const Eigen::Vector3d& t1, const Eigen::Vector3d& t2);

/// Two triangles with one common corner p, (p a1 a2) and (p b1 b2): true if
/// they meet anywhere other than at p (one pierces or overlaps the other),
/// which for neighbours of a mesh is a self-intersection. Both must be
/// non-degenerate.
bool triangles_sharing_corner_intersect(const Eigen::Vector3d& p, const Eigen::Vector3d& a1,
                                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                                        const Eigen::Vector3d& b2);

}  // namespace vakhum
