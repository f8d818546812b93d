// Incremental 3-D convex hull (K. L. Clarkson and P. W. Shor, "Applications
// of random sampling in computational geometry, II", Discrete Comput. Geom.
// 4, 387-421, 1989): start from a tetrahedron, then add the points one by
// one; the faces a point sees are removed and their horizon (the edges
// shared with faces it does not see) is joined to the point. O(n^2) for n
// points, meant for the tens of points of a landmark set.
#include "vakhum/surface/convex_hull.h"
#include "vakhum/io/parse_error.h"

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <utility>

namespace vakhum {
namespace {

struct Face {
  std::array<std::size_t, 3> corners;
  Eigen::Vector3d normal;  // unit, outward
  double offset = 0.0;     // normal . x on the plane
};

Face make_face(const std::vector<Eigen::Vector3d>& p, std::size_t a, std::size_t b, std::size_t c) {
  Face face{{a, b, c}, (p[b] - p[a]).cross(p[c] - p[a]).normalized(), 0.0};
  face.offset = face.normal.dot(p[a]);
  return face;
}

// Indices of four points spanning a volume: the two farthest apart along
// some axis, the farthest from their line, the farthest from their plane.
std::array<std::size_t, 4> initial_tetrahedron(const std::vector<Eigen::Vector3d>& p, double tolerance) {
  std::size_t a = 0;
  std::size_t b = 0;
  double longest = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t low = 0;
    std::size_t high = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (p[i][axis] < p[low][axis]) low = i;
      if (p[i][axis] > p[high][axis]) high = i;
    }
    if (p[high][axis] - p[low][axis] > longest) {
      longest = p[high][axis] - p[low][axis];
      a = low;
      b = high;
    }
  }
  const Eigen::Vector3d direction = (p[b] - p[a]).normalized();
  std::size_t c = a;
  double farthest = tolerance;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d v = p[i] - p[a];
    const double distance = (v - v.dot(direction) * direction).norm();
    if (distance > farthest) {
      farthest = distance;
      c = i;
    }
  }
  if (c == a) throw InputError("convex hull: the points lie on one line");
  const Eigen::Vector3d normal = (p[b] - p[a]).cross(p[c] - p[a]).normalized();
  std::size_t d = a;
  farthest = tolerance;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double distance = std::abs(normal.dot(p[i] - p[a]));
    if (distance > farthest) {
      farthest = distance;
      d = i;
    }
  }
  if (d == a) throw InputError("convex hull: the points lie on one plane");
  return {a, b, c, d};
}

}  // namespace

TriMesh convex_hull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw InputError("convex hull: needs 4 points spanning a volume, got " + std::to_string(points.size()));
  }
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  const double tolerance = 1e-9 * std::max(box.diagonal().norm(), 1e-300);

  // 1. The starting tetrahedron, its faces turned outward.
  const std::array<std::size_t, 4> t = initial_tetrahedron(points, tolerance);
  std::vector<Face> faces;
  const auto add_outward = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t opposite) {
    Face face = make_face(points, a, b, c);
    if (face.normal.dot(points[opposite]) > face.offset) face = make_face(points, a, c, b);
    faces.push_back(face);
  };
  add_outward(t[0], t[1], t[2], t[3]);
  add_outward(t[0], t[1], t[3], t[2]);
  add_outward(t[0], t[2], t[3], t[1]);
  add_outward(t[1], t[2], t[3], t[0]);

  // 2. Each other point: remove the faces it sees, join their horizon to it.
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == t[0] || i == t[1] || i == t[2] || i == t[3]) continue;
    std::set<std::pair<std::size_t, std::size_t>> seen_edges;
    std::vector<Face> kept;
    for (const Face& face : faces) {
      if (face.normal.dot(points[i]) - face.offset > tolerance) {
        for (int k = 0; k < 3; ++k) seen_edges.emplace(face.corners[k], face.corners[(k + 1) % 3]);
      } else {
        kept.push_back(face);
      }
    }
    if (seen_edges.empty()) continue;  // inside the hull so far
    // A directed edge of a seen face whose reverse is not one: the horizon.
    for (const auto& [u, v] : seen_edges) {
      if (seen_edges.count({v, u}) == 0) kept.push_back(make_face(points, u, v, i));
    }
    faces = std::move(kept);
  }

  // 3. The mesh, with only the points that are corners, in input order.
  std::vector<std::uint32_t> index(points.size(), UINT32_MAX);
  for (const Face& face : faces) {
    for (const std::size_t c : face.corners) index[c] = 0;
  }
  TriMesh mesh;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (index[i] == 0) {
      index[i] = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back(points[i]);
    }
  }
  for (const Face& face : faces) {
    mesh.triangles.push_back({index[face.corners[0]], index[face.corners[1]], index[face.corners[2]]});
  }
  return mesh;
}

}  // namespace vakhum
