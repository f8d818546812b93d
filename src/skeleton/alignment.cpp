// Alignment of the two CT datasets of a subject (guide chapter V, §5.2):
// the C_low->up file (docs/alignment-format.md) and its application.
#include "vakhum/skeleton/alignment.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <array>
#include <cmath>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

// A projective last row is not an alignment; the tolerance lets a printed
// "0.000000" or "1.0000000001" through.
constexpr double last_row_tolerance = 1e-9;

}  // namespace

Alignment parse_alignment(std::string_view text, const std::string& name) {
  Alignment alignment;
  alignment.source = name;
  LineScanner scanner(text);
  std::string_view line;
  std::size_t rows = 0;
  bool has_frames = false;
  std::size_t last_line = 0;
  while (scanner.next(line)) {
    const std::string_view content = without_comment(line);
    if (content.empty()) continue;
    std::array<std::string_view, 5> fields;
    const std::size_t count = split_fields(content, fields.data(), fields.size());
    if (fields[0] == "from") {
      if (count != 4 || fields[2] != "to") {
        throw ParseError(name, scanner.line_number(), "expected 'from LOW_FRAME to UP_FRAME', found '" +
                                                          std::string(content) + "'");
      }
      if (has_frames || rows > 0) {
        throw ParseError(name, scanner.line_number(), "the 'from ... to ...' line must come once, before the matrix");
      }
      alignment.from_frame = fields[1];
      alignment.to_frame = fields[3];
      has_frames = true;
      continue;
    }
    if (rows == 4) throw ParseError(name, scanner.line_number(), "expected at most 4 matrix rows, found a fifth");
    if (count != 4) {
      throw ParseError(name, scanner.line_number(),
                       "expected a matrix row of 4 numbers, found " + std::to_string(count) + " fields");
    }
    for (std::size_t c = 0; c < 4; ++c) {
      double value = 0.0;
      if (!parse_number(fields[c], value)) {
        throw ParseError(name, scanner.line_number(),
                         "expected a number in column " + std::to_string(c + 1) + ", found '" + std::string(fields[c]) + "'");
      }
      alignment.matrix(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(c)) = value;
    }
    ++rows;
    last_line = scanner.line_number();
  }
  if (rows < 3) {
    throw ParseError(name, rows == 0 ? 0 : last_line,
                     "expected 3 or 4 matrix rows of 4 numbers (C_low->up, mm), found " + std::to_string(rows));
  }
  if (rows == 4) {
    const Eigen::RowVector4d expected(0, 0, 0, 1);
    if ((alignment.matrix.row(3) - expected).cwiseAbs().maxCoeff() > last_row_tolerance) {
      throw ParseError(name, last_line, "the fourth row of a homogeneous alignment must be 0 0 0 1");
    }
  }
  alignment.matrix.row(3) << 0, 0, 0, 1;
  return alignment;
}

Alignment read_alignment(const std::filesystem::path& path) { return parse_alignment(read_file(path), path.string()); }

std::string format_alignment(const Alignment& alignment) {
  std::string out = "# C_low->up: points of the lower CT dataset into the upper CT frame, mm\n"
                    "# (guide chapter V; format: vakhum docs/alignment-format.md)\n";
  out += "from " + alignment.from_frame + " to " + alignment.to_frame + "\n";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out += format_shortest(alignment.matrix(r, c));
      out += c < 3 ? ' ' : '\n';
    }
  }
  return out;
}

void write_alignment(const Alignment& alignment, const std::filesystem::path& path) {
  write_file_atomically(path, format_alignment(alignment));
}

Rigidity rigidity(const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix3d l = matrix.topLeftCorner<3, 3>();
  return {(l.transpose() * l - Eigen::Matrix3d::Identity()).norm(), l.determinant()};
}

bool is_rigid(const Rigidity& r) {
  return r.orthogonality_error <= rigidity_tolerance && std::abs(r.determinant - 1.0) <= rigidity_tolerance;
}

RigidTransform rigid_alignment(const Eigen::Matrix4d& matrix, const std::string& context) {
  const Rigidity r = rigidity(matrix);
  if (!is_rigid(r)) {
    throw InputError(context + ": the alignment is not rigid: orthogonality error ||R^T R - I|| = " +
                     format_rounded(r.orthogonality_error, 9) + ", det R = " + format_rounded(r.determinant, 9) +
                     " (a rotation has 0 and 1, tolerance " + format_shortest(rigidity_tolerance) + ")");
  }
  // Polar decomposition L = Q P through the SVD L = U S V^T: Q = U V^T.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  RigidTransform transform;
  transform.rotation = svd.matrixU() * svd.matrixV().transpose();
  transform.translation = matrix.topRightCorner<3, 1>();
  return transform;
}

Alignment inverse_alignment(const Alignment& alignment) {
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(alignment.matrix);
  if (!lu.isInvertible()) throw InputError("the alignment " + alignment.from_frame + " -> " + alignment.to_frame + " is singular");
  Alignment inverse;
  inverse.from_frame = alignment.to_frame;
  inverse.to_frame = alignment.from_frame;
  inverse.matrix = lu.inverse();
  inverse.matrix.row(3) << 0, 0, 0, 1;
  inverse.source = alignment.source;
  return inverse;
}

TriMesh align_mesh(const TriMesh& mesh, const Eigen::Matrix4d& matrix) {
  TriMesh result = mesh;
  const Eigen::Matrix3d l = matrix.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = matrix.topRightCorner<3, 1>();
  for (Eigen::Vector3d& p : result.vertices) p = l * p + t;
  if (l.determinant() < 0.0) {
    for (auto& triangle : result.triangles) std::swap(triangle[1], triangle[2]);
  }
  return result;
}

LandmarkTable align_landmarks(const LandmarkTable& table, const Eigen::Matrix4d& matrix) {
  LandmarkTable result = table;
  const Eigen::Matrix3d l = matrix.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = matrix.topRightCorner<3, 1>();
  for (LandmarkRow& row : result.rows) row.position = l * row.position + t;
  return result;
}

}  // namespace vakhum
