#pragma once
// Meshes for the FE format tests: every solid type, with ids that jump,
// coordinates that need all 17 digits, materials with and without density.

#include "vakhum/fe/fe_mesh.h"

namespace vakhum::test {

/// 30 nodes (ids 101, 104, 107, ...), one element of each solid type
/// (hexa8, tetra4, wedge6, pyramid5, tetra10, hexa20, wedge15, pyramid13;
/// ids 7, 9, 11, ...), materials 3 (with density) and 5 (without).
/// `with_pyramid13`: Abaqus has no 13-node pyramid.
inline FeMesh solid_test_mesh(bool with_pyramid13 = true) {
  FeMesh mesh;
  mesh.title = "vakhum test mesh";
  for (int n = 0; n < 30; ++n) {
    mesh.node_ids.push_back(101 + 3 * n);
    mesh.nodes.emplace_back(n / 3.0 + 0.1, -n * 1.1e-3 - 1.0 / 7.0, 250.0 + n * 0.37);
  }
  const auto nodes = [](std::initializer_list<std::uint32_t> list) { return std::vector<std::uint32_t>(list); };
  std::int64_t id = 7;
  const auto add = [&](ElementType type, std::vector<std::uint32_t> corners, std::int64_t material, std::int64_t property) {
    mesh.elements.push_back({id, type, std::move(corners), material, property});
    id += 2;
  };
  add(ElementType::hexa8, nodes({0, 1, 2, 3, 4, 5, 6, 7}), 3, 1);
  add(ElementType::tetra4, nodes({0, 1, 2, 8}), 3, 1);
  add(ElementType::wedge6, nodes({0, 1, 2, 3, 4, 5}), 5, 2);
  add(ElementType::pyramid5, nodes({0, 1, 2, 3, 9}), 5, 2);
  add(ElementType::tetra10, nodes({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), 3, 1);
  std::vector<std::uint32_t> twenty;
  for (std::uint32_t k = 0; k < 20; ++k) twenty.push_back(k + 5);
  add(ElementType::hexa20, twenty, 3, 1);
  twenty.resize(15);
  add(ElementType::wedge15, twenty, 5, 2);
  if (with_pyramid13) {
    twenty.resize(13);
    add(ElementType::pyramid13, twenty, 5, 2);
  }
  mesh.materials.push_back({3, 17353.25, 0.3, 1.8125, ""});
  mesh.materials.push_back({5, 1234.5678901234567, 0.28, std::nullopt, ""});
  return mesh;
}

/// Adds an axis-aligned hexahedron [lo, hi] with its own 8 nodes (ids
/// following the mesh's count), element id `id` and `material`.
inline void add_box(FeMesh& mesh, std::int64_t id, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                    std::int64_t material) {
  const auto first = static_cast<std::uint32_t>(mesh.nodes.size());
  for (int k = 0; k < 8; ++k) {
    const bool x = k == 1 || k == 2 || k == 5 || k == 6, y = k == 2 || k == 3 || k == 6 || k == 7, z = k >= 4;
    mesh.nodes.emplace_back(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
    mesh.node_ids.push_back(static_cast<std::int64_t>(mesh.nodes.size()));
  }
  FeElement element{id, ElementType::hexa8, {}, material, 0};
  for (std::uint32_t k = 0; k < 8; ++k) element.nodes.push_back(first + k);
  mesh.elements.push_back(element);
}

/// 6 nodes and one line2, tri3, quad4, tri6, quad8 (ids 1..5), no material.
inline FeMesh surface_test_mesh() {
  FeMesh mesh;
  for (int n = 0; n < 8; ++n) {
    mesh.node_ids.push_back(n + 1);
    mesh.nodes.emplace_back(n * 0.1, n * n * 0.01, 1.0 / (n + 3));
  }
  mesh.elements.push_back({1, ElementType::line2, {0, 1}, 0, 1});
  mesh.elements.push_back({2, ElementType::tri3, {0, 1, 2}, 0, 1});
  mesh.elements.push_back({3, ElementType::quad4, {0, 1, 2, 3}, 0, 1});
  mesh.elements.push_back({4, ElementType::tri6, {0, 1, 2, 3, 4, 5}, 0, 1});
  mesh.elements.push_back({5, ElementType::quad8, {0, 1, 2, 3, 4, 5, 6, 7}, 0, 1});
  return mesh;
}

}  // namespace vakhum::test
