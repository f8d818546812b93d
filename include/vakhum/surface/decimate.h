#pragma once
// Decimation of bone surface models to fewer facets, the process that made
// the guide's medium and small resolutions from the full one (§3.3,
// Table 2; model_resolution.h gives the counts).
//
// Quadric error metric edge collapse (Garland & Heckbert 1997, "Surface
// simplification using quadric error metrics"), with the topology and
// shape guards described at decimate() below.

#include <cstddef>
#include <functional>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct DecimateOptions {
  /// Facets wanted. A target >= the mesh's facet count returns the mesh
  /// unchanged. Each collapse removes 2 facets (1 on a boundary edge), so a
  /// closed mesh ends at the target or one below it when the parities differ.
  std::size_t target_facets = 0;
  /// Weight of the penalty planes that hold the boundary of an open mesh in
  /// place (planes through each boundary edge, perpendicular to its facet,
  /// Garland & Heckbert §6.1), relative to the facet planes; 0 lets the
  /// boundary move freely. Closed meshes have no boundary.
  double boundary_weight = 1000.0;
  /// A collapse is refused when any facet around it would turn its normal
  /// by more than this angle, in degrees (0 < angle <= 180); 90 refuses
  /// flips only. 60 measured best on the VAKHUM femur (bench/decimate_bench.py):
  /// a smaller Hausdorff distance at 3,000 facets than 90, the same at 85,000.
  double max_normal_turn_degrees = 60.0;
  /// A collapse is refused when it leaves a facet thinner than this
  /// (4 sqrt(3) area / sum of squared edge lengths: 1 for an equilateral
  /// facet, 0 for a degenerate one) and thinner than it was before. Higher
  /// values cost accuracy on segmented bones, whose facets are often thin.
  double min_facet_quality = 0.001;
  /// Threads of the first queue of edges and of the final check (0:
  /// default_thread_count(), io/parallel.h); the result does not depend on it.
  std::size_t threads = 0;
  /// Called now and then with the facets removed so far and the facets to
  /// remove in all; may be empty.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct DecimateResult {
  TriMesh mesh;                  ///< the decimated mesh (vertices renumbered, facet order kept)
  std::size_t input_facets = 0;  ///< facets of the input
  std::size_t target_facets = 0; ///< the facet count asked for
  /// False when the topology (genus, components: a closed surface keeps at
  /// least 4 facets per component) or the guards against flipped and thin
  /// facets stopped the collapses above the target; `mesh` is then the
  /// closest the algorithm reached.
  bool target_reached = true;
};

/// Decimates `mesh` to `options.target_facets` facets.
///
/// Each step collapses the edge (u,v) of least quadric error into one
/// vertex. Vertex quadrics are the area-weighted sums of the squared
/// distances to the planes of their facets; the new vertex is placed where
/// the summed quadric is least (its 3x3 system solved), or at the best of
/// the two endpoints and the midpoint when that system is ill-conditioned.
/// A collapse is made only when
///   - the link condition holds: link(u) ∩ link(v) = link(uv) (Dey et al.
///     1999), so a closed manifold stays closed and manifold and no
///     tetrahedron pinches off;
///   - no facet around it flips, turns by more than
///     `max_normal_turn_degrees`, becomes degenerate or too thin.
/// Vertices on non-manifold edges (more than two facets) or on degenerate
/// facets are never moved. Facets keep their patch labels and their winding.
/// The result is then searched for facets that cross or touch without being
/// neighbours (self_intersecting_pairs, mesh_checks.h); if there are any, the
/// input vertices merged into their corners and the vertices next to them
/// are frozen and the decimation is run again from the input, up to 4 times
/// (docs/surface-formats.md, decimation). A mesh whose input already crosses
/// itself may keep crossings.
///
/// Throws InputError (check_tri_mesh, tri_mesh.h) when a facet
/// refers to a vertex that does not exist, a coordinate is not finite or the
/// patch labels do not match the facets; InputError beyond 2^32 - 2 facets.
DecimateResult decimate(const TriMesh& mesh, const DecimateOptions& options);

}  // namespace vakhum
