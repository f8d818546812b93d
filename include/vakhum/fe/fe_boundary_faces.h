#pragma once
// fe_boundary_faces: the outer faces of a solid mesh, the faces that only
// one element has (face matching: each face keyed by its sorted node
// indices). The renderer draws them and fe_quality measures them against
// the bone's surface.
//
// Faces are the element's own, in an order that makes them counter-
// clockwise seen from outside (the right-hand rule gives the outward
// normal of a positive element):
//   hexa8:  0-3-2-1, 4-5-6-7, 0-1-5-4, 1-2-6-5, 2-3-7-6, 3-0-4-7 (quads);
//   tetra4: 0-2-1, 0-1-3, 1-2-3, 0-3-2 (triangles).
// Elements of other types take no part (they are neither faces nor
// neighbours).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

struct FeFace {
  std::size_t element = 0;           ///< index into FeMesh::elements
  int local = 0;                     ///< the face's number in the element's list above
  std::vector<std::uint32_t> nodes;  ///< 4 (quad) or 3 (triangle) indices into FeMesh::nodes
};

/// The faces of the hexa8 and tetra4 elements that no other element shares,
/// in element order. O(F log F) in the number of faces. Indices must be
/// valid (check_fe_mesh).
std::vector<FeFace> fe_boundary_faces(const FeMesh& mesh);

}  // namespace vakhum
