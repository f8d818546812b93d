#pragma once
// taubin_smoothing: the low-pass filter of Taubin 1995 ("A signal processing
// approach to fair surface design", SIGGRAPH '95), which smooths the
// staircase of an isosurface without the shrinking of plain Laplacian
// smoothing. Each iteration is two steps with the umbrella operator
//   L(p_i) = (1 / n_i) sum over the n_i neighbours j of (p_j - p_i)
// (the vertices sharing an edge with i, equal weights, the paper's §4):
//   p <- p + lambda L(p), then p <- p + mu L(p), with mu < -lambda < 0.
// The pass band ends at k_PB = 1 / lambda + 1 / mu (0.113 for the defaults,
// within the paper's 0.01 .. 0.1 or so); curvature below it, the shape,
// passes unchanged, above it (the voxel steps) it is damped. The volume is
// kept to within a fraction of a percent on an isosurface of a few
// voxels' curvature radius (tests/surface/taubin_smoothing.tests.cpp).
// The connectivity and the facets are not changed.

#include <cstddef>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct TaubinOptions {
  std::size_t iterations = 10;  ///< lambda|mu pairs
  double lambda = 0.5;          ///< > 0
  double mu = -0.53;            ///< < -lambda
  std::size_t threads = 0;      ///< parallel_for threads; 0: all cores
};

/// `mesh` with every vertex moved as above (vertices used by no facet stay).
/// Throws InputError (io/parse_error.h) unless 0 < lambda < -mu, and
/// check_tri_mesh's errors.
TriMesh taubin_smoothing(const TriMesh& mesh, const TaubinOptions& options = {});

}  // namespace vakhum
