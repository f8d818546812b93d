#pragma once
// Small meshes built in code, for the tests of mesh checks, distances and
// anything else that needs a surface of known area, volume and topology.

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum::test {

/// An icosahedron subdivided `levels` times (each facet into 4), vertices
/// projected onto the sphere of `radius` about `centre`; outward winding.
/// 10 * 4^levels + 2 vertices, 20 * 4^levels facets.
inline TriMesh icosphere(int levels, double radius = 1.0, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh mesh;
  mesh.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : mesh.vertices) v.normalize();
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& [a, b, c] : mesh.triangles) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  for (auto& v : mesh.vertices) v = centre + radius * v;
  return mesh;
}

/// The axis-aligned box from `low` to `high`, two facets per side, outward.
inline TriMesh box(const Eigen::Vector3d& low = Eigen::Vector3d::Zero(),
                   const Eigen::Vector3d& high = Eigen::Vector3d::Ones()) {
  TriMesh mesh;
  for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
    mesh.vertices.emplace_back((i & 1) ? high.x() : low.x(), (i & 2) ? high.y() : low.y(),
                               (i & 4) ? high.z() : low.z());
  }
  mesh.triangles = {{0, 2, 1}, {1, 2, 3},   // z = low
                    {4, 5, 6}, {5, 7, 6},   // z = high
                    {0, 1, 4}, {1, 5, 4},   // y = low
                    {2, 6, 3}, {3, 6, 7},   // y = high
                    {0, 4, 2}, {2, 4, 6},   // x = low
                    {1, 3, 5}, {3, 7, 5}};  // x = high
  return mesh;
}

/// The unit cube without its two top facets (z = 1): a box open at the top.
inline TriMesh open_box() {
  TriMesh mesh = box();
  mesh.triangles.erase(mesh.triangles.begin() + 2, mesh.triangles.begin() + 4);
  return mesh;
}

/// `a` and `b` in one mesh, vertices of `b` renumbered after those of `a`
/// (no vertex is shared, even where positions coincide).
inline TriMesh combine(const TriMesh& a, const TriMesh& b) {
  TriMesh mesh = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& [x, y, z] : b.triangles) mesh.triangles.push_back({x + offset, y + offset, z + offset});
  return mesh;
}

/// Merges the vertices of equal position (exact comparison), as the STL
/// reader does; facets keep their order.
inline TriMesh weld(const TriMesh& mesh) {
  TriMesh welded;
  std::map<std::array<double, 3>, std::uint32_t> index_of;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const auto [it, added] = index_of.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                              static_cast<std::uint32_t>(welded.vertices.size()));
    if (added) welded.vertices.push_back(p);
    remap[i] = it->second;
  }
  for (const auto& [a, b, c] : mesh.triangles) welded.triangles.push_back({remap[a], remap[b], remap[c]});
  return welded;
}

/// A Möbius strip: `segments` quads (two facets each) around a circle of
/// radius 10, width 2, with half a turn; non-orientable, one boundary loop
/// of 2 * segments edges.
inline TriMesh moebius_strip(int segments = 24) {
  TriMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    const Eigen::Vector3d centre(10.0 * std::cos(angle), 10.0 * std::sin(angle), 0.0);
    const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d across = std::cos(angle / 2) * radial + std::sin(angle / 2) * Eigen::Vector3d::UnitZ();
    mesh.vertices.push_back(centre - across);  // 2i: a_i
    mesh.vertices.push_back(centre + across);  // 2i+1: b_i
  }
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1;
    // After the half turn, ring 0 comes back with a and b swapped.
    const std::uint32_t a_next = i + 1 < n ? 2 * (i + 1) : 1;
    const std::uint32_t b_next = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    mesh.triangles.push_back({a, a_next, b});
    mesh.triangles.push_back({b, a_next, b_next});
  }
  return mesh;
}

/// A flat square of side `size` in the plane z = 0, cut into cells x cells
/// squares of two facets each; normals +z.
inline TriMesh plate(double size, int cells) {
  TriMesh mesh;
  const auto n = static_cast<std::uint32_t>(cells);
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) mesh.vertices.emplace_back(size * i / n, size * j / n, 0.0);
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t v = j * (n + 1) + i;
      mesh.triangles.push_back({v, v + 1, v + n + 2});
      mesh.triangles.push_back({v, v + n + 2, v + n + 1});
    }
  }
  return mesh;
}

/// `mesh` moved by `offset`.
inline TriMesh translated(TriMesh mesh, const Eigen::Vector3d& offset) {
  for (auto& v : mesh.vertices) v += offset;
  return mesh;
}

/// The radius of the largest ball about `centre` inside a convex mesh: the
/// least distance from the centre to the plane of a facet.
inline double inradius(const TriMesh& mesh, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [a, b, c] : mesh.triangles) {
    const Eigen::Vector3d normal = (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]);
    least = std::min(least, std::abs(normal.normalized().dot(mesh.vertices[a] - centre)));
  }
  return least;
}

}  // namespace vakhum::test
