// Triangle-triangle intersection: Möller, "A fast triangle-triangle
// intersection test", Journal of Graphics Tools 2(2):25-30, 1997.
//   1. Reject when the corners of one triangle lie strictly on one side of
//      the other's plane (both ways round).
//   2. Otherwise each triangle cuts the line L where the planes meet in an
//      interval; they intersect iff the two intervals overlap. Intervals
//      are compared by projection onto L's direction n_a x n_b.
//   3. Coplanar triangles: project onto the coordinate plane most nearly
//      parallel to them and test edges against edges and corners inside.
// Signed distances below a relative tolerance count as zero, so touching
// counts as intersecting.
#include "vakhum/geometry/triangle_intersection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace vakhum {
namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

// Distances below this fraction of the data's size are zero.
constexpr double relative_tolerance = 1e-12;

double snap(double value, double tolerance) { return std::abs(value) <= tolerance ? 0.0 : value; }

// The largest coordinate extent of a set of points: the length scale the
// tolerances are relative to.
double length_scale(std::initializer_list<const Eigen::Vector3d*> points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d* p : points) box.extend(*p);
  return box.sizes().maxCoeff();
}

// --- 2D, for coplanar configurations --------------------------------------

struct Plane2d {
  int u = 0, v = 1;  // the two coordinates kept: the normal's largest component is dropped
  explicit Plane2d(const Eigen::Vector3d& normal) {
    Eigen::Index dropped = 0;
    normal.cwiseAbs().maxCoeff(&dropped);
    u = dropped == 0 ? 1 : 0;
    v = dropped == 2 ? 1 : 2;
  }
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const { return {p[u], p[v]}; }
};

// Twice the signed area of (a b c): > 0 counter-clockwise.
double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  return ab.x() * ac.y() - ab.y() * ac.x();
}

// Closed segments p0p1 and q0q1 share a point; `tolerance` is in area units.
bool segments_intersect_2d(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                           const Eigen::Vector2d& q1, double tolerance) {
  const double d0 = snap(orient(q0, q1, p0), tolerance);
  const double d1 = snap(orient(q0, q1, p1), tolerance);
  const double d2 = snap(orient(p0, p1, q0), tolerance);
  const double d3 = snap(orient(p0, p1, q1), tolerance);
  if (d0 * d1 > 0.0 || d2 * d3 > 0.0) return false;
  if (d0 != 0.0 || d1 != 0.0 || d2 != 0.0 || d3 != 0.0) return true;
  // Collinear: do the extents overlap along the line?
  const Eigen::Vector2d direction = (p1 - p0).squaredNorm() >= (q1 - q0).squaredNorm() ? p1 - p0 : q1 - q0;
  // (Values, not std::minmax's pair of references to the temporaries.)
  const double p_along[2] = {p0.dot(direction), p1.dot(direction)};
  const double q_along[2] = {q0.dot(direction), q1.dot(direction)};
  return std::min(p_along[0], p_along[1]) <= std::max(q_along[0], q_along[1]) &&
         std::min(q_along[0], q_along[1]) <= std::max(p_along[0], p_along[1]);
}

// p lies in the closed triangle t.
bool point_in_triangle_2d(const Eigen::Vector2d& p, const std::array<Eigen::Vector2d, 3>& t, double tolerance) {
  const double d0 = snap(orient(t[0], t[1], p), tolerance);
  const double d1 = snap(orient(t[1], t[2], p), tolerance);
  const double d2 = snap(orient(t[2], t[0], p), tolerance);
  const bool has_negative = d0 < 0.0 || d1 < 0.0 || d2 < 0.0;
  const bool has_positive = d0 > 0.0 || d1 > 0.0 || d2 > 0.0;
  return !(has_negative && has_positive);
}

std::array<Eigen::Vector2d, 3> project(const Plane2d& plane, const Triangle& t) {
  return {plane(t[0]), plane(t[1]), plane(t[2])};
}

bool coplanar_triangles_intersect(const Triangle& a, const Triangle& b, const Eigen::Vector3d& normal,
                                  double length) {
  const Plane2d plane(normal);
  const auto a2 = project(plane, a);
  const auto b2 = project(plane, b);
  const double tolerance = relative_tolerance * length * length;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (segments_intersect_2d(a2[i], a2[(i + 1) % 3], b2[j], b2[(j + 1) % 3], tolerance)) return true;
    }
  }
  return point_in_triangle_2d(a2[0], b2, tolerance) || point_in_triangle_2d(b2[0], a2, tolerance);
}

bool coplanar_segment_intersects_triangle(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const Triangle& t,
                                          const Eigen::Vector3d& normal, double length) {
  const Plane2d plane(normal);
  const auto t2 = project(plane, t);
  const double tolerance = relative_tolerance * length * length;
  for (int j = 0; j < 3; ++j) {
    if (segments_intersect_2d(plane(s0), plane(s1), t2[j], t2[(j + 1) % 3], tolerance)) return true;
  }
  return point_in_triangle_2d(plane(s0), t2, tolerance);
}

// --- 3D -----------------------------------------------------------------

// The unit normal of a non-degenerate triangle.
Eigen::Vector3d unit_normal(const Triangle& t) { return (t[1] - t[0]).cross(t[2] - t[0]).normalized(); }

// Signed distances of the corners of `t` from the plane through `on_plane`
// with unit normal `normal`, zero within `tolerance`.
std::array<double, 3> plane_distances(const Triangle& t, const Eigen::Vector3d& normal,
                                      const Eigen::Vector3d& on_plane, double tolerance) {
  std::array<double, 3> d{};
  for (int i = 0; i < 3; ++i) d[i] = snap(normal.dot(t[i] - on_plane), tolerance);
  return d;
}

bool strictly_one_side(const std::array<double, 3>& d) {
  return (d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0) || (d[0] < 0.0 && d[1] < 0.0 && d[2] < 0.0);
}

// The interval, projected on `direction`, that triangle t (corner
// distances d from the other plane, not all on one side) cuts on the line
// where the planes meet: its corners in the plane and its edges' crossings.
std::array<double, 2> interval_on_line(const Triangle& t, const std::array<double, 3>& d,
                                       const Eigen::Vector3d& direction) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  const auto add = [&](const Eigen::Vector3d& p) {
    const double s = direction.dot(p);
    low = std::min(low, s);
    high = std::max(high, s);
  };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0.0) add(t[i]);
    if (d[i] * d[j] < 0.0) add(t[i] + (t[j] - t[i]) * (d[i] / (d[i] - d[j])));
  }
  return {low, high};
}

}  // namespace

bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const Triangle a{a0, a1, a2};
  const Triangle b{b0, b1, b2};
  const double length = length_scale({&a0, &a1, &a2, &b0, &b1, &b2});
  const double tolerance = relative_tolerance * length;

  // 1. Plane rejection, both ways round.
  const Eigen::Vector3d normal_b = unit_normal(b);
  const std::array<double, 3> da = plane_distances(a, normal_b, b0, tolerance);
  if (strictly_one_side(da)) return false;
  const Eigen::Vector3d normal_a = unit_normal(a);
  const std::array<double, 3> db = plane_distances(b, normal_a, a0, tolerance);
  if (strictly_one_side(db)) return false;

  // 3. Coplanar.
  if (da[0] == 0.0 && da[1] == 0.0 && da[2] == 0.0) return coplanar_triangles_intersect(a, b, normal_a, length);

  // 2. Interval overlap on the line where the planes meet.
  const Eigen::Vector3d direction = normal_a.cross(normal_b);
  const auto [a_low, a_high] = interval_on_line(a, da, direction);
  const auto [b_low, b_high] = interval_on_line(b, db, direction);
  const double slack = tolerance * direction.norm();
  return a_low <= b_high + slack && b_low <= a_high + slack;
}

bool segment_intersects_triangle(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const Eigen::Vector3d& t0,
                                 const Eigen::Vector3d& t1, const Eigen::Vector3d& t2) {
  const Triangle t{t0, t1, t2};
  const double length = length_scale({&s0, &s1, &t0, &t1, &t2});
  // The distances to the plane times |normal|, the normal not made a unit
  // one (no square root): a distance is zero when (|n| d)^2 <= (|n| tolerance)^2.
  // The crossing and the 2D projection below do not depend on the normal's length.
  const Eigen::Vector3d normal = (t1 - t0).cross(t2 - t0);
  const double tolerance = relative_tolerance * length;
  const double zone = tolerance * tolerance * normal.squaredNorm();
  const auto scaled_distance = [&](const Eigen::Vector3d& p) {
    const double d = normal.dot(p - t0);
    return d * d <= zone ? 0.0 : d;
  };
  const double d0 = scaled_distance(s0);
  const double d1 = scaled_distance(s1);
  if (d0 * d1 > 0.0) return false;
  if (d0 == 0.0 && d1 == 0.0) return coplanar_segment_intersects_triangle(s0, s1, t, normal, length);
  // The point where the segment meets the plane, then inside-or-on the triangle.
  const Eigen::Vector3d crossing = d0 == 0.0 ? s0 : s0 + (s1 - s0) * (d0 / (d0 - d1));
  const Plane2d plane(normal);
  return point_in_triangle_2d(plane(crossing), project(plane, t), relative_tolerance * length * length);
}

bool triangles_sharing_corner_intersect(const Eigen::Vector3d& p, const Eigen::Vector3d& a1,
                                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                                        const Eigen::Vector3d& b2) {
  // Both triangles are convex and hold p, so their common part is p alone
  // or a polygon from p outward; the far side of that polygon lies on the
  // side opposite p of one of them, which then meets the other triangle.
  return segment_intersects_triangle(a1, a2, p, b1, b2) || segment_intersects_triangle(b1, b2, p, a1, a2);
}

}  // namespace vakhum
