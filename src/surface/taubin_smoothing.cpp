#include "vakhum/surface/taubin_smoothing.h"

#include <algorithm>
#include <vector>

#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {

TriMesh taubin_smoothing(const TriMesh& mesh, const TaubinOptions& options) {
  check_tri_mesh(mesh, "taubin_smoothing");
  if (!(options.lambda > 0.0 && options.lambda < -options.mu)) {
    throw InputError("taubin_smoothing: lambda and mu must satisfy 0 < lambda < -mu (Taubin 1995)");
  }
  // Neighbours of each vertex, compressed rows, from the undirected edges.
  const MeshEdges edges = mesh_edges(mesh);
  const std::size_t n = mesh.vertices.size();
  std::vector<std::uint32_t> begin(n + 1, 0);
  for (const auto& e : edges.edges) {
    ++begin[e.v0 + 1];
    ++begin[e.v1 + 1];
  }
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  std::vector<std::uint32_t> neighbour(begin.back());
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const auto& e : edges.edges) {
    neighbour[fill[e.v0]++] = e.v1;
    neighbour[fill[e.v1]++] = e.v0;
  }

  TriMesh out = mesh;
  std::vector<Eigen::Vector3d> next(n);
  constexpr std::size_t block = 1 << 15;
  const std::size_t blocks = (n + block - 1) / block;
  const auto step = [&](double factor) {
    const std::vector<Eigen::Vector3d>& p = out.vertices;
    parallel_for(blocks, options.threads, [&](std::size_t b, std::size_t) {
      for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) {
        const std::uint32_t first = begin[i], last = begin[i + 1];
        if (first == last) {
          next[i] = p[i];
          continue;
        }
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::uint32_t k = first; k < last; ++k) sum += p[neighbour[k]];
        next[i] = p[i] + factor * (sum / double(last - first) - p[i]);
      }
    });
    out.vertices.swap(next);
  };
  for (std::size_t it = 0; it < options.iterations; ++it) {
    step(options.lambda);
    step(options.mu);
  }
  return out;
}

}  // namespace vakhum
