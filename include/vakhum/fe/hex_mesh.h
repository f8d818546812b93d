#pragma once
// hex_mesh: a linear hexahedral mesh of the solid a closed surface bounds,
// grid-based as HEXAR made the VAKHUM meshes (guide chapter IV: "linear
// hexahedral elements ... generated using the HEXAR (Cray Research, USA)
// automatic mesh generator that implements a grid-based meshing
// algorithm"; six levels of refinement, 1 the coarsest). The algorithm,
// what is known and what is guessed about HEXAR: docs/fe-meshing.md.
//
// Stages (each is a numbered block in hex_mesh.cpp):
//   1. a Cartesian grid of cubes of side h over the surface's box; a cube
//      is in when its centre is inside (inside_grid.h: ray parity along the
//      rows, robust at vertices and edges);
//   2. cubes added until every grid vertex has a manifold neighbourhood
//      (the in-cubes around it, and the out-cubes, each face-connected) and
//      none is a saddle (boundary quads at it facing both ways along one
//      axis), so that the boundary is a manifold quadrilateral surface with
//      an outward direction at every vertex;
//   3. a boundary layer ("pillowing", Mitchell & Tautges 1995, "Pillowing
//      doublets: refining a mesh to ensure that faces share at most one
//      edge", 4th Int. Meshing Roundtable): each boundary quad is extruded
//      outward into one more hexahedron, so that no element has two faces
//      on the surface (an element with two or three would flatten when its
//      nodes reach a smooth surface);
//   4. relaxation: the outer nodes go to the surface (closest point on an
//      AabbTree after smoothing in the surface), the other nodes are
//      smoothed (Laplacian); a move is kept only if every element around
//      the node keeps a scaled Jacobian of at least min_scaled_jacobian (or
//      no worse than before, for an element already below it), tried at
//      full, half and a quarter of the step. Every element therefore stays
//      valid at its 8 corners, and thin walls cannot collapse.

#include <cstddef>
#include <functional>
#include <string>

#include "vakhum/fe/fe_mesh.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct HexMeshOptions {
  /// Refinement level 1 (coarsest) to 6, used when element_size is 0; the
  /// size it gives: hex_mesh_element_size.
  int level = 3;
  /// The grid's cube side in mm; > 0 overrides level.
  double element_size = 0;
  /// The scaled Jacobian (element_quality.h) that the relaxation does not
  /// let an element fall below.
  double min_scaled_jacobian = 0.3;
  /// Relaxation passes over all nodes.
  int passes = 24;
  /// Worker threads (parallel_for); 0: all cores.
  std::size_t threads = 0;
  /// The surface's name for error messages (a file name).
  std::string name = "surface";
  /// Called now and then with (steps done, steps in all), from the calling
  /// thread.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// The element size of a level, mm: h = V^(1/3) / 10 * 2^(-(level - 1) / 2),
/// V the solid's volume (mm^3). Each level halves the element volume, so
/// the element count grows about 2.83 times a level, from about 1000 at
/// level 1 to 181,000 at level 6, whatever the bone's size. The S6 femur
/// (V = 428,665 mm^3) gets 7.5, 5.3, 3.8, 2.7, 1.9 and 1.3 mm. Throws
/// InputError unless 1 <= level <= 6 and volume > 0.
double hex_mesh_element_size(double volume, int level);

/// Meshes the solid bounded by `surface` with hexa8 elements: node and
/// element ids 1..N, material 0, title naming the level and size.
/// Throws InputError (io/parse_error.h), the message beginning with
/// options.name, if the surface is not closed and consistently oriented
/// (every edge in exactly two facets, traversed once each way), encloses no
/// volume, the level or size is out of range, or the grid would exceed 50
/// million cubes.
FeMesh hex_mesh(const TriMesh& surface, const HexMeshOptions& options = {});

}  // namespace vakhum
