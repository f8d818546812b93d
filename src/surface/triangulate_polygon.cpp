// Polygon triangulation by ear clipping: G. H. Meisters, "Polygons have
// ears", Amer. Math. Monthly 82, 648-651, 1975 (every simple polygon with
// n > 3 corners has two non-overlapping ears), in the form of D. Eberly,
// "Triangulation by Ear Clipping", Geometric Tools, 2002. The plane of a
// non-planar polygon is the one of its Newell normal (M. E. Newell, 1972;
// see F. Tampieri, "Newell's method for computing the plane equation of a
// polygon", Graphics Gems III, 1992).
#include "vakhum/surface/triangulate_polygon.h"

#include <Eigen/Geometry>

namespace vakhum {
namespace {

using Point2 = Eigen::Vector2d;

// Twice the signed area of triangle abc: > 0 when a, b, c turn left.
double cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

void fan(std::size_t n, std::vector<std::array<std::uint32_t, 3>>& triangles) {
  for (std::size_t i = 1; i + 1 < n; ++i) {
    triangles.push_back({0u, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
  }
}

// Closed triangle test: points on an edge count as inside, so that an ear
// is never cut through a touching corner.
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

void triangulate_polygon(std::span<const Eigen::Vector3d> corners, std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const std::size_t n = corners.size();
  if (n < 3) return;
  if (n == 3) {
    triangles.push_back({0u, 1u, 2u});
    return;
  }

  // 1. The polygon's plane: Newell normal, and a right-handed basis (u, v)
  //    of the plane, so that the polygon turns counter-clockwise in 2D.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = corners[i];
    const Eigen::Vector3d& q = corners[(i + 1) % n];
    normal += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                              (p.x() - q.x()) * (p.y() + q.y()));
  }
  if (!(normal.norm() > 0.0) || n > ear_clipping_max_corners) {  // no area: any split is as good
    fan(n, triangles);
    return;
  }
  normal.normalize();
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  std::vector<Point2> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = Point2(corners[i].dot(u), corners[i].dot(v));

  // 2. Convex polygons are fanned.
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) convex = cross(q[(i + n - 1) % n], q[i], q[(i + 1) % n]) >= 0.0;
  if (convex) {
    fan(n, triangles);
    return;
  }

  // 3. Ear clipping over a doubly linked ring of the remaining corners.
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const auto is_reflex = [&](std::size_t i) { return cross(q[prev[i]], q[i], q[next[i]]) < 0.0; };
  const auto is_ear = [&](std::size_t i) {
    const std::size_t a = prev[i], c = next[i];
    if (cross(q[a], q[i], q[c]) <= 0.0) return false;
    // Only reflex corners can lie inside a convex corner's triangle.
    for (std::size_t j = next[c]; j != a; j = next[j]) {
      if (q[j] == q[a] || q[j] == q[i] || q[j] == q[c]) continue;
      if (is_reflex(j) && in_triangle(q[j], q[a], q[i], q[c])) return false;
    }
    return true;
  };

  std::size_t remaining = n;
  std::size_t current = 0;
  std::size_t tried = 0;  // corners tested since the last cut
  while (remaining > 3) {
    // When no corner is an ear (a self-intersecting or degenerate
    // polygon), cut the current one anyway: the loop always ends.
    if (is_ear(current) || tried >= remaining) {
      triangles.push_back({static_cast<std::uint32_t>(prev[current]), static_cast<std::uint32_t>(current),
                           static_cast<std::uint32_t>(next[current])});
      next[prev[current]] = next[current];
      prev[next[current]] = prev[current];
      current = prev[current];  // the neighbours' ear status changed
      --remaining;
      tried = 0;
    } else {
      current = next[current];
      ++tried;
    }
  }
  triangles.push_back({static_cast<std::uint32_t>(prev[current]), static_cast<std::uint32_t>(current),
                       static_cast<std::uint32_t>(next[current])});
}

}  // namespace vakhum
