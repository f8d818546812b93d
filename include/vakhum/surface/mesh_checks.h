#pragma once
// check_mesh: the measures and defects of a bone surface model (guide
// chapter III): size, area, enclosed volume, components, and the defects
// that stop a surface from bounding a solid (holes, non-manifold edges and
// vertices, degenerate facets, flipped facets, self-intersections).
//
// Volume by the divergence theorem: V = 1/6 sum over facets of
// (a - o) . ((b - o) x (c - o)), o the centre of the bounding box (which
// changes nothing for a closed surface and keeps the sum well conditioned).

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct MeshCheckOptions {
  /// A facet is degenerate when it repeats a corner index or when its height
  /// over its longest edge is below this ratio (2 area / longest^2 <= ratio),
  /// which includes three coincident corners.
  double degenerate_ratio = 1e-6;
  /// The self-intersection search stops after this many pairs; the report
  /// then says "at least N" (self_intersections_capped). 0: no limit.
  std::size_t max_self_intersections = 1000;
  /// Threads of the self-intersection search (0: default_thread_count(),
  /// io/parallel.h); the pairs found do not depend on it.
  std::size_t threads = 0;
};

struct MeshReport {
  std::size_t vertex_count = 0;
  std::size_t triangle_count = 0;
  std::size_t unused_vertex_count = 0;  ///< vertices no facet refers to
  Eigen::AlignedBox3d bounding_box;     ///< of all vertices, mm; empty for an empty mesh
  double area = 0.0;                    ///< mm^2
  /// mm^3, divergence theorem (see top of file). Positive: the facets wind
  /// counter-clockwise seen from outside (outward normals); negative: they
  /// face inward. |signed_volume| is the enclosed volume of a closed surface.
  double signed_volume = 0.0;
  /// Components connected through shared vertices (a shared edge shares its
  /// two vertices); isolated unused vertices do not count.
  std::size_t component_count = 0;
  std::size_t boundary_edge_count = 0;      ///< edges of exactly one facet
  std::size_t non_manifold_edge_count = 0;  ///< edges of more than two facets
  /// Vertices whose facets form more than one fan, facets of a fan being
  /// joined through edges at the vertex (two cones touching at their tips).
  std::size_t non_manifold_vertex_count = 0;
  std::size_t degenerate_triangle_count = 0;  ///< see MeshCheckOptions::degenerate_ratio
  std::size_t duplicate_triangle_count = 0;   ///< facets with the same three vertices as an earlier one
  /// Edges of exactly two facets that both traverse it in the same
  /// direction: one of the two is flipped (or the surface is non-orientable).
  std::size_t misoriented_edge_count = 0;
  /// Pairs of facets that intersect and are not neighbours: facets that share
  /// no vertex and touch or cross, and facets that share one vertex and meet
  /// elsewhere too. Facets sharing an edge, and degenerate facets, are left
  /// out. A lower bound when self_intersections_capped.
  std::size_t self_intersection_count = 0;
  bool self_intersections_capped = false;

  /// No boundary edge: the surface can bound a solid.
  bool closed() const { return triangle_count > 0 && boundary_edge_count == 0; }
  /// Every edge has one or two facets and every vertex one fan.
  bool manifold() const { return non_manifold_edge_count == 0 && non_manifold_vertex_count == 0; }
  /// Neighbouring facets wind the same way.
  bool consistently_oriented() const { return misoriented_edge_count == 0; }
  /// Closed, manifold, consistently oriented, free of degenerate, duplicate
  /// and self-intersecting facets: a valid solid boundary.
  bool watertight() const {
    return closed() && manifold() && consistently_oriented() && degenerate_triangle_count == 0 &&
           duplicate_triangle_count == 0 && self_intersection_count == 0;
  }
};

/// Measures and checks a mesh. O(F log F): edges by sorting, self-
/// intersections through an AabbTree (candidate pairs whose boxes overlap).
/// Throws InputError (check_tri_mesh, tri_mesh.h) if a facet
/// refers to a vertex out of range or a coordinate is not finite.
MeshReport check_mesh(const TriMesh& mesh, const MeshCheckOptions& options = {});

/// Two facet indices, the smaller first.
using FacetPair = std::pair<std::uint32_t, std::uint32_t>;

/// The self-intersecting pairs of facets that check_mesh counts
/// (MeshReport::self_intersection_count), in the order the AabbTree finds
/// them; at most options.max_self_intersections of them (0: all). Throws as
/// check_mesh does.
std::vector<FacetPair> self_intersecting_pairs(const TriMesh& mesh, const MeshCheckOptions& options = {});

}  // namespace vakhum
