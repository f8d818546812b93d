// check_mesh: measures (guide chapter III, bone surface models) and the
// defects a solid's boundary must not have. Volume by the divergence
// theorem (the signed volumes of the tetrahedra from a fixed point to each
// facet); self-intersections as candidate pairs from an AabbTree, each
// tested exactly with Möller's triangle-triangle test (triangle_
// intersection.h).
#include "vakhum/surface/mesh_checks.h"

#include <algorithm>

#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/geometry/triangle_intersection.h"
#include "vakhum/surface/mesh_summary.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {
namespace {

bool is_degenerate(const TriMesh& mesh, const std::array<std::uint32_t, 3>& t, double ratio) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  const Eigen::Vector3d& b = mesh.vertices[t[1]];
  const Eigen::Vector3d& c = mesh.vertices[t[2]];
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  // |(b - a) x (c - a)| = 2 area = height * longest edge.
  return (b - a).cross(c - a).norm() <= ratio * longest2;
}

std::size_t duplicate_count(const TriMesh& mesh) {
  std::vector<std::array<std::uint32_t, 3>> sorted = mesh.triangles;
  for (auto& t : sorted) std::sort(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  return static_cast<std::size_t>(sorted.size() - static_cast<std::size_t>(std::distance(
                                                      sorted.begin(), std::unique(sorted.begin(), sorted.end()))));
}

// Facets i and j, neither degenerate nor sharing an edge, meet.
bool facets_intersect(const TriMesh& mesh, const std::array<std::uint32_t, 3>& ti,
                      const std::array<std::uint32_t, 3>& tj) {
  const auto& v = mesh.vertices;
  for (int k = 0; k < 3; ++k) {
    for (int m = 0; m < 3; ++m) {
      if (ti[k] != tj[m]) continue;
      // One shared corner p = ti[k] = tj[m]: the other two corners of each.
      return triangles_sharing_corner_intersect(v[ti[k]], v[ti[(k + 1) % 3]], v[ti[(k + 2) % 3]],
                                                v[tj[(m + 1) % 3]], v[tj[(m + 2) % 3]]);
    }
  }
  return triangles_intersect(v[ti[0]], v[ti[1]], v[ti[2]], v[tj[0]], v[tj[1]], v[tj[2]]);
}

std::size_t shared_corner_count(const std::array<std::uint32_t, 3>& a, const std::array<std::uint32_t, 3>& b) {
  std::size_t shared = 0;
  for (const std::uint32_t x : a) shared += static_cast<std::size_t>(std::count(b.begin(), b.end(), x));
  return shared;
}

// Candidate pairs whose boxes overlap, then the exact test; neighbours
// through an edge and degenerate facets are skipped.
std::vector<FacetPair> self_intersecting_pairs(const TriMesh& mesh, const std::vector<bool>& degenerate,
                                               const MeshCheckOptions& options) {
  const AabbTree tree(mesh.vertices, mesh.triangles);
  return tree.overlapping_pairs(
      [&](std::uint32_t i, std::uint32_t j) {
        if (degenerate[i] || degenerate[j]) return false;
        const auto& ti = mesh.triangles[i];
        const auto& tj = mesh.triangles[j];
        return shared_corner_count(ti, tj) < 2 && facets_intersect(mesh, ti, tj);
      },
      options.max_self_intersections, options.threads);
}

std::vector<bool> degenerate_facets(const TriMesh& mesh, double ratio) {
  std::vector<bool> degenerate(mesh.triangles.size(), false);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) degenerate[i] = is_degenerate(mesh, mesh.triangles[i], ratio);
  return degenerate;
}

}  // namespace

std::vector<FacetPair> self_intersecting_pairs(const TriMesh& mesh, const MeshCheckOptions& options) {
  check_tri_mesh(mesh, "self_intersecting_pairs");
  return self_intersecting_pairs(mesh, degenerate_facets(mesh, options.degenerate_ratio), options);
}

MeshReport check_mesh(const TriMesh& mesh, const MeshCheckOptions& options) {
  check_tri_mesh(mesh, "check_mesh");  // before mesh_summary, so that the message names check_mesh
  MeshReport report;
  // 1. Counts, box, area, volume (about the box centre).
  const MeshSummary summary = mesh_summary(mesh);
  report.vertex_count = summary.vertex_count;
  report.triangle_count = summary.triangle_count;
  report.bounding_box = summary.bounding_box;
  report.area = summary.area;
  report.signed_volume = summary.signed_volume;

  // 2. Unused vertices, degenerate facets.
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
  report.unused_vertex_count = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
  const std::vector<bool> degenerate = degenerate_facets(mesh, options.degenerate_ratio);
  report.degenerate_triangle_count = static_cast<std::size_t>(std::count(degenerate.begin(), degenerate.end(), true));
  report.duplicate_triangle_count = duplicate_count(mesh);

  // 3. Edges: boundary, non-manifold, orientation; vertex fans; components.
  const MeshEdges edges = mesh_edges(mesh);
  for (const MeshEdges::Edge& edge : edges.edges) {
    if (edge.count == 1) ++report.boundary_edge_count;
    if (edge.count > 2) ++report.non_manifold_edge_count;
    if (edge.count == 2 && edges.uses[edge.first].forward == edges.uses[edge.first + 1].forward) {
      ++report.misoriented_edge_count;
    }
  }
  report.non_manifold_vertex_count = non_manifold_vertex_count(mesh, edges);
  report.component_count = connected_components(mesh).count;

  // 4. Self-intersections.
  const std::vector<FacetPair> pairs = self_intersecting_pairs(mesh, degenerate, options);
  report.self_intersection_count = pairs.size();
  report.self_intersections_capped =
      options.max_self_intersections > 0 && pairs.size() >= options.max_self_intersections;
  return report;
}

}  // namespace vakhum
