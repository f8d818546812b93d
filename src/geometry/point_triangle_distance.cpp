// Closest point on a triangle: Ericson, "Real-Time Collision Detection"
// (2005), §5.1.5. The point p is classified by the Voronoi region of the
// triangle it lies in (vertex a, b, c; edge ab, ac, bc; the face), each
// test using only dot products of the edge vectors with p - corner.
#include "vakhum/geometry/point_triangle_distance.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace vakhum {
namespace {

// The closest point of segment ab to p; a when a == b.
Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

// A collinear or point-like triangle: the closest of its three sides.
Eigen::Vector3d closest_point_on_degenerate(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d best = closest_point_on_segment(p, a, b);
  for (const Eigen::Vector3d& candidate : {closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)}) {
    if ((candidate - p).squaredNorm() < (best - p).squaredNorm()) best = candidate;
  }
  return best;
}

}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  // The region tests divide by |ab|^2, |ac|^2, |bc|^2 and the squared
  // area; a triangle whose sine of angle is below ~1e-14 is a segment.
  if (ab.cross(ac).squaredNorm() <= 1e-28 * ab.squaredNorm() * ac.squaredNorm()) {
    return closest_point_on_degenerate(p, a, b, c);
  }

  // Vertex region a.
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  // Vertex region b.
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  // Edge region ab: vc is the (scaled) barycentric coordinate of c.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;

  // Vertex region c.
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  // Edge region ac.
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;

  // Edge region bc.
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }

  // Face region: barycentric coordinates (va, vb, vc) / (va + vb + vc).
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

double squared_distance_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  return (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
}

}  // namespace vakhum
