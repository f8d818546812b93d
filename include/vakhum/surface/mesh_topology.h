#pragma once
// The combinatorial structure of a triangle mesh, from its indices only
// (positions play no part): the edges and the facets that use each,
// connected components, and the fans around each vertex.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// The undirected edges of a mesh, each with the facets that use it.
/// Built by sorting the 3 #F directed edges: O(F log F).
struct MeshEdges {
  struct Edge {
    std::uint32_t v0 = 0, v1 = 0;  ///< v0 < v1
    std::uint32_t first = 0;       ///< first entry in `uses`
    std::uint32_t count = 0;       ///< facets on this edge: 1 boundary, 2 manifold, > 2 non-manifold
  };
  struct Use {
    std::uint32_t triangle = 0;
    bool forward = false;  ///< the triangle goes v0 -> v1 (counter-clockwise order of its corners)
  };
  std::vector<Edge> edges;  ///< sorted by (v0, v1)
  std::vector<Use> uses;    ///< grouped by edge
};

/// The edges of `mesh`. A facet corner pair with equal indices (a facet that
/// repeats a vertex) makes no edge. Indices must be valid (check_tri_mesh).
MeshEdges mesh_edges(const TriMesh& mesh);

struct MeshComponents {
  std::size_t count = 0;                        ///< components with at least one facet
  std::vector<std::uint32_t> triangle_component;  ///< #F labels 0 .. count-1, in order of first facet
};

/// Facets connected through shared vertices (union-find over vertices).
/// Indices must be valid (check_tri_mesh).
MeshComponents connected_components(const TriMesh& mesh);

/// The number of vertices whose facets form more than one fan, a fan being
/// the facets around the vertex that are joined through edges containing it
/// (two cones tip to tip share a vertex, not an edge). Indices must be valid (check_tri_mesh).
std::size_t non_manifold_vertex_count(const TriMesh& mesh, const MeshEdges& edges);

}  // namespace vakhum
