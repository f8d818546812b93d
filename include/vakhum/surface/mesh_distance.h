#pragma once
// surface_distance: how far apart two surfaces are, sampled over their
// areas as Metro does (Cignoni, Rocchini, Scopigno 1998, "Metro: measuring
// error on simplified surfaces", Computer Graphics Forum 17(2)).
//
// Sampling. Each surface gets about `samples` points spread in proportion
// to area: facet i of area A_i is cut into n_i^2 congruent sub-triangles
// (n_i - 1 cuts parallel to each side), n_i = max(1, round(sqrt(samples A_i
// / A))), A the total area, and samples the centroid of each, with weight
// w = A_i / n_i^2 (the area it stands for). The mesh vertices are added as
// samples of weight 0: they count for the maximum, not for the mean.
//
// Distances. d(p, B) = min over the facets of B of the exact point-to-
// triangle distance (closest_point_on_triangle), found through an AabbTree.
// For the samples p_k of A with weights w_k:
//   max  = max_k d(p_k, B)                       (one-sided Hausdorff A -> B)
//   mean = sum_k w_k d(p_k, B) / sum_k w_k       (area-weighted mean, mm)
//   rms  = sqrt(sum_k w_k d(p_k, B)^2 / sum_k w_k)
// mean and rms approximate the surface integrals (1/|A|) int_A d dA and
// sqrt((1/|A|) int_A d^2 dA). The symmetric values pool both directions:
//   hausdorff = max(max_AB, max_BA),
//   mean = (|A| mean_AB + |B| mean_BA) / (|A| + |B|), rms likewise on d^2.

#include <Eigen/Core>
#include <cstddef>
#include <functional>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct DistanceOptions {
  /// Area samples per surface (about: each facet gets at least one, and n_i
  /// is rounded). Used when spacing is 0.
  std::size_t samples = 800000;
  /// If > 0: one sample per spacing^2 mm^2 of area, instead of `samples`.
  double spacing = 0.0;
  /// Worker threads over the samples (parallel_for); 0: the default,
  /// default_thread_count() (io/parallel.h: --threads, VAKHUM_THREADS, cores).
  std::size_t threads = 0;
  /// Called now and then with (samples done, samples in all), both
  /// directions together; from one thread at a time.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// From the samples of one surface to the other surface.
struct OneSidedDistance {
  double max = 0.0;                                  ///< mm
  double mean = 0.0;                                 ///< mm, area-weighted
  double rms = 0.0;                                  ///< mm, area-weighted
  Eigen::Vector3d max_at = Eigen::Vector3d::Zero();  ///< the sample that is farthest, mm
  std::size_t sample_count = 0;                      ///< area samples + vertices
  double area = 0.0;                                 ///< mm^2, the sum of the weights
};

struct SurfaceDistance {
  OneSidedDistance a_to_b;  ///< samples of a, distances to b
  OneSidedDistance b_to_a;  ///< samples of b, distances to a
  double hausdorff = 0.0;   ///< symmetric Hausdorff distance, mm
  double mean = 0.0;        ///< symmetric mean, mm (see top of file)
  double rms = 0.0;         ///< symmetric RMS, mm
};

/// Distances between two surfaces, both directions. Throws InputError
/// (io/parse_error.h) if either mesh has no area, InputError
/// (check_tri_mesh, tri_mesh.h) if a facet refers to a vertex out of range
/// or a coordinate is not finite.
SurfaceDistance surface_distance(const TriMesh& a, const TriMesh& b, const DistanceOptions& options = {});

/// One direction only: the samples of `from` against the surface `to`.
OneSidedDistance one_sided_distance(const TriMesh& from, const TriMesh& to, const DistanceOptions& options = {});

}  // namespace vakhum
