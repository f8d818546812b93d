#pragma once
// Choosing the connected components of a closed surface: the bone, without
// the fragments, the table or the other bones an isosurface also finds.
//
// A component (mesh_topology.h, connected_components) is a shell when it
// encloses a positive volume (divergence theorem, as mesh_checks.h: its
// facets face outward), and a cavity when its volume is negative (it faces
// inward, as the wall of a marrow canal below the threshold does). Only
// shells are chosen; cavities are dropped, so that what is kept bounds
// solids.
//
// Enclosing. The generalised winding number of a closed oriented surface
// at p, w(p) = (1 / 4 pi) sum over facets of their solid angle seen from p
// (Van Oosterom & Strackee 1983, "The solid angle of a plane triangle",
// IEEE Trans. Biomed. Eng. 30(2)), is 1 inside a shell and 0 outside it.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct ComponentSelection {
  /// The kept components: their facets in input order, the vertices they use
  /// in order of first use; patches and labels kept.
  TriMesh mesh;
  std::size_t found = 0;                 ///< components of the input
  std::size_t shells = 0;                ///< of which shells (positive volume)
  std::vector<std::size_t> kept;         ///< labels (connected_components) of the kept ones, in the order chosen
  std::vector<double> kept_volumes;      ///< their enclosed volumes, mm^3
};

/// The `count` shells enclosing the largest volumes (fewer if there are
/// fewer). Throws InputError (io/parse_error.h) if count is 0 or the mesh has
/// no shell.
ComponentSelection largest_components(const TriMesh& mesh, std::size_t count);

/// The shell around `seed` (mm): of the shells whose winding number at the
/// seed is 1, the one of least volume (the innermost); if none encloses it,
/// the shell nearest to it. Throws InputError if the mesh has no shell.
ComponentSelection seeded_component(const TriMesh& mesh, const Eigen::Vector3d& seed);

}  // namespace vakhum
