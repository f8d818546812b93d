// mesh_summary: counts, box, area and volume (mesh_summary.h), in parallel
// over fixed blocks of vertices and facets.
#include "vakhum/surface/mesh_summary.h"

#include <algorithm>
#include <vector>

#include "vakhum/io/parallel.h"

namespace vakhum {
namespace {

constexpr std::size_t summary_block = std::size_t{1} << 16;

std::size_t block_count(std::size_t n) { return (n + summary_block - 1) / summary_block; }

}  // namespace

MeshSummary mesh_summary(const TriMesh& mesh, std::size_t threads) {
  check_tri_mesh(mesh, "mesh_summary");
  MeshSummary summary;
  summary.vertex_count = mesh.vertices.size();
  summary.triangle_count = mesh.triangles.size();

  const std::size_t vertex_blocks = block_count(mesh.vertices.size());
  std::vector<Eigen::AlignedBox3d> boxes(vertex_blocks);
  parallel_for(vertex_blocks, threads, [&](std::size_t b, std::size_t) {
    const std::size_t last = std::min(mesh.vertices.size(), (b + 1) * summary_block);
    for (std::size_t v = b * summary_block; v < last; ++v) boxes[b].extend(mesh.vertices[v]);
  });
  for (const Eigen::AlignedBox3d& box : boxes) summary.bounding_box.extend(box);

  const Eigen::Vector3d origin = mesh.vertices.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                                       : Eigen::Vector3d(summary.bounding_box.center());
  const std::size_t facet_blocks = block_count(mesh.triangles.size());
  std::vector<double> areas(facet_blocks, 0.0), volumes(facet_blocks, 0.0);
  parallel_for(facet_blocks, threads, [&](std::size_t b, std::size_t) {
    const std::size_t last = std::min(mesh.triangles.size(), (b + 1) * summary_block);
    double area = 0.0, volume = 0.0;
    for (std::size_t f = b * summary_block; f < last; ++f) {
      const auto& t = mesh.triangles[f];
      const Eigen::Vector3d a = mesh.vertices[t[0]] - origin;
      const Eigen::Vector3d p = mesh.vertices[t[1]] - origin;
      const Eigen::Vector3d c = mesh.vertices[t[2]] - origin;
      area += 0.5 * (p - a).cross(c - a).norm();
      volume += a.dot(p.cross(c)) / 6.0;
    }
    areas[b] = area;
    volumes[b] = volume;
  });
  for (std::size_t b = 0; b < facet_blocks; ++b) {
    summary.area += areas[b];
    summary.signed_volume += volumes[b];
  }
  return summary;
}

}  // namespace vakhum
