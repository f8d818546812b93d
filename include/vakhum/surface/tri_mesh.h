#pragma once
// TriMesh: the indexed triangle mesh every surface format reads into and
// writes from (guide chapter III: STL, SURF, VRML; also OBJ and PLY).
//
// Vertices are kept at full (double) precision as read; float32 formats
// (binary STL, binary SURF, binary PLY) therefore round-trip bit for bit.
// Triangles keep the order the file has; their corners are counter-
// clockwise seen from outside (right-hand rule gives the outward normal).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vakhum {

/// A labelled group of triangles: an Amira HyperSurface patch, or a
/// material/solid/group of the other formats.
struct MeshPatch {
  std::string name;          ///< solid name (STL), group name (OBJ), or empty
  std::string inner_region;  ///< Amira InnerRegion (a material name), or empty
  std::string outer_region;  ///< Amira OuterRegion, or empty
  int boundary_id = 0;       ///< Amira BoundaryID
};

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;                 ///< #V positions, mm
  std::vector<std::array<std::uint32_t, 3>> triangles;   ///< #F corner indices into vertices, 0-based
  /// Empty, or #F entries: the index into `patches` of each triangle.
  std::vector<std::uint32_t> triangle_patch;
  std::vector<MeshPatch> patches;                        ///< the labels triangle_patch refers to
  /// Amira `Parameters { ... }` block (materials, colours), verbatim without
  /// the outer braces, so that it is written back; empty for other formats.
  std::string amira_parameters;
};

/// Throws InputError (io/parse_error.h), the message beginning with `context` (the
/// output's name), if a triangle corner is not an index into `vertices`, a
/// coordinate is NaN or infinite, or `triangle_patch` is neither empty nor
/// one index into `patches` per triangle. Every writer calls it before it
/// creates its output, so that a bad mesh writes nothing.
void check_tri_mesh(const TriMesh& mesh, const std::string& context);

}  // namespace vakhum
