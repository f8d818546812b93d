#pragma once
// mesh_summary: the measures of a bone surface model that need no topology
// (guide chapter III): counts, bounding box, area and the signed enclosed
// volume. `vakhum mesh info --quick` prints them; check_mesh (mesh_checks.h)
// adds the defects.
//
// Area: the sum of |(b - a) x (c - a)| / 2 over the facets. Volume by the
// divergence theorem: V = 1/6 sum of (a - o) . ((b - o) x (c - o)), o the
// centre of the bounding box (which changes nothing for a closed surface and
// keeps the sum well conditioned). The sums are taken over fixed blocks of
// facets, in parallel, and the block sums added in order: the same digits
// whatever the thread count.

#include <Eigen/Geometry>
#include <cstddef>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct MeshSummary {
  std::size_t vertex_count = 0;
  std::size_t triangle_count = 0;
  Eigen::AlignedBox3d bounding_box;  ///< of all vertices, mm; empty for an empty mesh
  double area = 0.0;                 ///< mm^2
  /// mm^3. Positive: the facets wind counter-clockwise seen from outside
  /// (outward normals); |signed_volume| is the enclosed volume of a closed surface.
  double signed_volume = 0.0;
};

/// Measures `mesh`. Throws InputError (check_tri_mesh, tri_mesh.h) if a
/// facet refers to a vertex out of range or a coordinate is not finite.
/// `threads`: as parallel_for's (0: one per core).
MeshSummary mesh_summary(const TriMesh& mesh, std::size_t threads = 0);

}  // namespace vakhum
