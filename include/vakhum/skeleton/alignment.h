#pragma once
// Alignment of two CT datasets of one subject (guide chapter V, §5.2).
//
// The CT installation scans at most 1000 mm, so some subjects were scanned
// in two stages: the upper dataset D_up (iliac bones, femora, patellae) and
// the lower dataset D_low (tibiae, fibulae, feet), each in its own CT frame.
// The alignment C_low->up maps points of the lower CT frame into the upper
// one, so that the lower dataset in the upper frame is
//   D_low->up = C . D_low                                        (§5.2)
// C is a 4x4 homogeneous matrix, mm; normally rigid (a rotation and a
// translation). File format: docs/alignment-format.md.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/landmarks/landmark_table.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct Alignment {
  std::string from_frame = "low";  ///< the frame C maps from (the lower dataset)
  std::string to_frame = "up";     ///< the frame C maps to (the upper dataset)
  /// C_low->up, homogeneous, last row 0 0 0 1; translation in mm.
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  /// The file it was read from, for messages (parse_alignment's `name`);
  /// empty for an alignment made in code.
  std::string source;
};

/// Reads an alignment file; ParseError "file:line: ..." for bad content.
Alignment read_alignment(const std::filesystem::path& path);
/// The same from text; `name` is the file name used in messages.
Alignment parse_alignment(std::string_view text, const std::string& name);
/// The canonical text: a comment, the `from LOW to UP` line, 4 rows of 4
/// numbers, each the shortest text that reads back as exactly the value.
std::string format_alignment(const Alignment& alignment);
/// Writes format_alignment() atomically.
void write_alignment(const Alignment& alignment, const std::filesystem::path& path);

/// How far the linear part L of an alignment is from a rotation.
struct Rigidity {
  double orthogonality_error = 0.0;  ///< ||L^T L - I|| (Frobenius norm)
  double determinant = 1.0;          ///< det L, +1 for a rotation
};
Rigidity rigidity(const Eigen::Matrix4d& matrix);

/// The largest orthogonality error and |det - 1| accepted as rigid: a
/// rotation printed with 5 or more decimals passes.
inline constexpr double rigidity_tolerance = 1e-4;
bool is_rigid(const Rigidity& r);

/// C as a rigid transform: the rotation is the nearest rotation of L (the
/// orthogonal factor of its polar decomposition), the translation as read.
/// Throws InputError naming `context`, with the orthogonality error and the
/// determinant, when C is not rigid within rigidity_tolerance.
RigidTransform rigid_alignment(const Eigen::Matrix4d& matrix, const std::string& context);

/// C^-1, the alignment up -> low (frames swapped). A general inverse, so
/// that a non-rigid alignment inverts too; throws InputError if singular.
Alignment inverse_alignment(const Alignment& alignment);

/// The mesh with every vertex mapped by the matrix (p -> L p + t). A matrix
/// with a negative determinant mirrors the mesh, so the triangles are
/// reversed to keep their corners counter-clockwise seen from outside.
TriMesh align_mesh(const TriMesh& mesh, const Eigen::Matrix4d& matrix);

/// The table with every row's position mapped by the matrix. Only for a
/// table in a CT frame (virtual palpation, Table 6), not in segment frames.
LandmarkTable align_landmarks(const LandmarkTable& table, const Eigen::Matrix4d& matrix);

}  // namespace vakhum
