// Mesh topology from the indices: edges by sorting the directed edges
// (one per facet side) on their unordered vertex pair; components and
// vertex fans by union-find with path halving (Tarjan 1975).
#include "vakhum/surface/mesh_topology.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace vakhum {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t size) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

MeshEdges mesh_edges(const TriMesh& mesh) {
  struct Directed {
    std::uint64_t key;  // (min vertex << 32) | max vertex
    MeshEdges::Use use;
  };
  std::vector<Directed> directed;
  directed.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& corners = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = corners[k];
      const std::uint32_t to = corners[(k + 1) % 3];
      if (from == to) continue;
      const std::uint64_t key = (std::uint64_t{std::min(from, to)} << 32) | std::max(from, to);
      directed.push_back({key, {static_cast<std::uint32_t>(t), from < to}});
    }
  }
  std::sort(directed.begin(), directed.end(), [](const Directed& x, const Directed& y) {
    return x.key != y.key ? x.key < y.key : x.use.triangle < y.use.triangle;
  });

  MeshEdges result;
  result.uses.reserve(directed.size());
  for (std::size_t i = 0; i < directed.size(); ++i) {
    if (i == 0 || directed[i].key != directed[i - 1].key) {
      MeshEdges::Edge edge;
      edge.v0 = static_cast<std::uint32_t>(directed[i].key >> 32);
      edge.v1 = static_cast<std::uint32_t>(directed[i].key & 0xffffffffu);
      edge.first = static_cast<std::uint32_t>(i);
      result.edges.push_back(edge);
    }
    ++result.edges.back().count;
    result.uses.push_back(directed[i].use);
  }
  return result;
}

MeshComponents connected_components(const TriMesh& mesh) {
  UnionFind sets(mesh.vertices.size());
  for (const auto& [a, b, c] : mesh.triangles) {
    sets.unite(a, b);
    sets.unite(a, c);
  }
  MeshComponents result;
  result.triangle_component.resize(mesh.triangles.size());
  constexpr std::uint32_t unlabelled = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> label_of_root(mesh.vertices.size(), unlabelled);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::uint32_t& label = label_of_root[sets.find(mesh.triangles[t][0])];
    if (label == unlabelled) label = static_cast<std::uint32_t>(result.count++);
    result.triangle_component[t] = label;
  }
  return result;
}

std::size_t non_manifold_vertex_count(const TriMesh& mesh, const MeshEdges& edges) {
  // One node per facet corner (3 t + k). An edge joins, at each of its two
  // vertices, the corners of the facets that use it; the fans of a vertex
  // are then the sets its corners fall into.
  UnionFind corners(3 * mesh.triangles.size());
  const auto corner_of = [&](std::uint32_t triangle, std::uint32_t vertex) {
    const auto& t = mesh.triangles[triangle];
    const std::uint32_t k = t[0] == vertex ? 0u : t[1] == vertex ? 1u : 2u;
    return 3 * triangle + k;
  };
  for (const MeshEdges::Edge& edge : edges.edges) {
    const std::uint32_t first = edges.uses[edge.first].triangle;
    for (std::uint32_t i = 1; i < edge.count; ++i) {
      const std::uint32_t other = edges.uses[edge.first + i].triangle;
      corners.unite(corner_of(first, edge.v0), corner_of(other, edge.v0));
      corners.unite(corner_of(first, edge.v1), corner_of(other, edge.v1));
    }
  }
  // A facet that repeats a vertex has two corners on it: one fan.
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& c = mesh.triangles[t];
    if (c[0] == c[1]) corners.unite(3 * t, 3 * t + 1);
    if (c[1] == c[2]) corners.unite(3 * t + 1, 3 * t + 2);
    if (c[0] == c[2]) corners.unite(3 * t, 3 * t + 2);
  }
  std::vector<std::uint32_t> fans(mesh.vertices.size(), 0);
  for (std::uint32_t corner = 0; corner < 3 * mesh.triangles.size(); ++corner) {
    if (corners.find(corner) == corner) ++fans[mesh.triangles[corner / 3][corner % 3]];
  }
  return static_cast<std::size_t>(std::count_if(fans.begin(), fans.end(), [](std::uint32_t n) { return n > 1; }));
}

}  // namespace vakhum
