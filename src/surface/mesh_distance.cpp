// Surface-to-surface distance by area sampling, as in Metro (Cignoni,
// Rocchini, Scopigno 1998): stratified samples on the facets of one
// surface, exact distances to the other through an AabbTree. Definitions
// of max, mean and RMS: mesh_distance.h.
//
// Stages: (1) the subdivision n_i of each facet, (2) the work cut into
// blocks of facets (and of vertices), shared by parallel_for's threads,
// (3) each block's sums kept apart and added in block order, so that the
// result does not depend on the number of threads.
#include "vakhum/surface/mesh_distance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr std::size_t facets_per_block = 2048;

// The sums of one block of samples.
struct Sums {
  double max = 0.0;
  Eigen::Vector3d max_at = Eigen::Vector3d::Zero();
  double weighted = 0.0;          // sum w d
  double weighted_squares = 0.0;  // sum w d^2
  std::size_t count = 0;
};

double facet_area(const TriMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
}

// Distances from successive points to a surface. The last closest point
// bounds the next distance (it lies on the surface), which prunes most of
// the tree for neighbouring samples.
class Prober {
 public:
  explicit Prober(const AabbTree& tree) : tree_(tree) {}
  void add(const Eigen::Vector3d& p, double weight, Sums& sums) {
    double d2 = std::numeric_limits<double>::infinity();
    if (have_last_) {
      d2 = (last_ - p).squaredNorm();
      const AabbTree::Closest found = tree_.closest_point(p, d2);
      if (found.triangle != AabbTree::no_triangle) {
        d2 = found.squared_distance;
        last_ = found.point;
      }
    } else {
      const AabbTree::Closest found = tree_.closest_point(p);
      d2 = found.squared_distance;
      last_ = found.point;
      have_last_ = true;
    }
    const double d = std::sqrt(d2);
    if (d > sums.max || sums.count == 0) {
      sums.max = d;
      sums.max_at = p;
    }
    sums.weighted += weight * d;
    sums.weighted_squares += weight * d2;
    ++sums.count;
  }

 private:
  const AabbTree& tree_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  bool have_last_ = false;
};

// The centroids of the n^2 congruent sub-triangles of facet abc (n - 1
// cuts parallel to each side): p = a + u (b - a) + v (c - a) with
// (u, v) = ((3i+1), (3j+1)) / 3n for the n(n+1)/2 upright ones, i + j <= n-1,
// and ((3i+2), (3j+2)) / 3n for the n(n-1)/2 inverted ones, i + j <= n-2.
void sample_facet(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, std::uint32_t n,
                  double weight, Prober& prober, Sums& sums) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const double scale = 1.0 / (3.0 * n);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = 0; i + j < n; ++j) {
      prober.add(a + ab * ((3 * i + 1) * scale) + ac * ((3 * j + 1) * scale), weight, sums);
      if (i + j + 2 <= n) prober.add(a + ab * ((3 * i + 2) * scale) + ac * ((3 * j + 2) * scale), weight, sums);
    }
  }
}

}  // namespace

OneSidedDistance one_sided_distance(const TriMesh& from, const TriMesh& to, const DistanceOptions& options) {
  check_tri_mesh(from, "surface_distance: first mesh");
  check_tri_mesh(to, "surface_distance: second mesh");

  // 1. Subdivision of each facet, from its share of the area.
  std::vector<double> areas(from.triangles.size());
  double area = 0.0;
  for (std::size_t i = 0; i < areas.size(); ++i) area += (areas[i] = facet_area(from, from.triangles[i]));
  double to_area = 0.0;
  for (const auto& t : to.triangles) to_area += facet_area(to, t);
  if (!(area > 0.0) || !(to_area > 0.0)) {
    throw InputError("surface_distance: a mesh has no area (no facet, or only degenerate facets)");
  }
  const double wanted = options.spacing > 0.0 ? area / (options.spacing * options.spacing)
                                              : static_cast<double>(options.samples);
  // Bounded so that n^2 fits: at most ~1e9 samples on one facet.
  std::vector<std::uint32_t> subdivisions(areas.size());
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const double n = std::round(std::sqrt(wanted * areas[i] / area));
    subdivisions[i] = static_cast<std::uint32_t>(std::clamp(n, 1.0, 32768.0));
  }

  // 2. Blocks: facets first, then the vertices the facets use.
  std::vector<std::uint32_t> vertices;
  {
    std::vector<bool> used(from.vertices.size(), false);
    for (const auto& t : from.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
    for (std::uint32_t v = 0; v < used.size(); ++v) {
      if (used[v]) vertices.push_back(v);
    }
  }
  const std::size_t facet_blocks = (areas.size() + facets_per_block - 1) / facets_per_block;
  const std::size_t vertex_blocks = (vertices.size() + facets_per_block - 1) / facets_per_block;
  std::vector<Sums> block_sums(facet_blocks + vertex_blocks);
  std::vector<std::size_t> block_samples(block_sums.size(), 0);
  for (std::size_t i = 0; i < areas.size(); ++i) {
    block_samples[i / facets_per_block] += std::size_t{subdivisions[i]} * subdivisions[i];
  }
  for (std::size_t v = 0; v < vertices.size(); ++v) ++block_samples[facet_blocks + v / facets_per_block];
  std::size_t total_samples = 0;
  for (const std::size_t n : block_samples) total_samples += n;

  // 3. The blocks on parallel_for's threads. Each block starts a Prober of
  // its own, so that its sums do not depend on which blocks a thread did before.
  const AabbTree tree(to.vertices, to.triangles);
  std::atomic<std::size_t> samples_done{0};
  const auto work = [&](std::size_t block, std::size_t) {
    Prober prober(tree);
    Sums& sums = block_sums[block];
    if (block < facet_blocks) {
      const std::size_t end = std::min(areas.size(), (block + 1) * facets_per_block);
      for (std::size_t i = block * facets_per_block; i < end; ++i) {
        const auto& t = from.triangles[i];
        const std::uint32_t n = subdivisions[i];
        sample_facet(from.vertices[t[0]], from.vertices[t[1]], from.vertices[t[2]], n,
                     areas[i] / (static_cast<double>(n) * n), prober, sums);
      }
    } else {
      const std::size_t first = (block - facet_blocks) * facets_per_block;
      const std::size_t end = std::min(vertices.size(), first + facets_per_block);
      for (std::size_t v = first; v < end; ++v) prober.add(from.vertices[vertices[v]], 0.0, sums);
    }
    samples_done += block_samples[block];
  };
  std::function<void(std::size_t, std::size_t)> progress;  // parallel_for calls it one thread at a time
  if (options.progress) progress = [&](std::size_t, std::size_t) { options.progress(samples_done, total_samples); };
  parallel_for(block_sums.size(), options.threads, work, progress);
  if (options.progress) options.progress(total_samples, total_samples);

  OneSidedDistance result;
  result.area = area;
  double weighted = 0.0;
  double weighted_squares = 0.0;
  for (const Sums& sums : block_sums) {
    if (sums.count > 0 && (result.sample_count == 0 || sums.max > result.max)) {
      result.max = sums.max;
      result.max_at = sums.max_at;
    }
    result.sample_count += sums.count;
    weighted += sums.weighted;
    weighted_squares += sums.weighted_squares;
  }
  result.mean = weighted / area;
  result.rms = std::sqrt(weighted_squares / area);
  return result;
}

SurfaceDistance surface_distance(const TriMesh& a, const TriMesh& b, const DistanceOptions& options) {
  // Progress over both directions: the first counts for the first half.
  DistanceOptions first = options;
  DistanceOptions second = options;
  if (options.progress) {
    first.progress = [&](std::size_t done, std::size_t total) { options.progress(done, 2 * total); };
    second.progress = [&](std::size_t done, std::size_t total) { options.progress(total + done, 2 * total); };
  }
  SurfaceDistance result;
  result.a_to_b = one_sided_distance(a, b, first);
  result.b_to_a = one_sided_distance(b, a, second);
  const double area_a = result.a_to_b.area;
  const double area_b = result.b_to_a.area;
  result.hausdorff = std::max(result.a_to_b.max, result.b_to_a.max);
  result.mean = (area_a * result.a_to_b.mean + area_b * result.b_to_a.mean) / (area_a + area_b);
  result.rms = std::sqrt((area_a * result.a_to_b.rms * result.a_to_b.rms + area_b * result.b_to_a.rms * result.b_to_a.rms) /
                         (area_a + area_b));
  return result;
}

}  // namespace vakhum
