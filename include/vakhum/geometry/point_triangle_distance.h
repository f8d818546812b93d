#pragma once
// The exact closest point of a triangle to a point: Ericson, "Real-Time
// Collision Detection" (2005), §5.1.5, by the Voronoi region (three
// vertices, three edges, the face) the point projects into.

#include <Eigen/Core>

namespace vakhum {

/// The point of triangle abc closest to p. Degenerate triangles (collinear
/// or coincident corners) are handled: the answer is then the closest
/// point of the segment or point they reduce to.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// |p - closest_point_on_triangle(p, a, b, c)|^2
double squared_distance_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c);

}  // namespace vakhum
