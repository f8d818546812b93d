#include "vakhum/skeleton/alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "../surface/test_meshes.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/skeleton_vrml.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {
using test::box;
using test::icosphere;

// A rigid C_low->up of the size a two-stage scan has: a few degrees, ~0.5 m.
Alignment example_alignment() {
  Alignment a;
  a.from_frame = "subject006_low";
  a.to_frame = "subject006_up";
  a.matrix.topLeftCorner<3, 3>() = rotation_matrix_from_vector(Eigen::Vector3d(0.02, -0.05, 0.3));
  a.matrix.topRightCorner<3, 1>() = Eigen::Vector3d(12.5, -3.25, 512.0);
  return a;
}

Eigen::Vector3d apply4(const Eigen::Matrix4d& m, const Eigen::Vector3d& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

TEST(Alignment, file_with_comments_and_three_rows_reads_as_homogeneous_matrix) {
  const Alignment a = parse_alignment(
      "# C_low->up of subject006\n"
      "from low to up   # frames\n"
      "\n"
      "1 0 0 10\t# row 1\n"
      "0 1 0 -20\n"
      "0 0 1 500.5\n",
      "c.txt");
  EXPECT_EQ(a.from_frame, "low");
  EXPECT_EQ(a.to_frame, "up");
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.topRightCorner<3, 1>() = Eigen::Vector3d(10, -20, 500.5);
  EXPECT_EQ(a.matrix, expected);
}

TEST(Alignment, written_file_reads_back_bit_for_bit) {
  ScratchDirectory dir;
  const Alignment a = example_alignment();
  write_alignment(a, dir / "c.txt");
  const Alignment b = read_alignment(dir / "c.txt");
  EXPECT_EQ(b.matrix, a.matrix);
  EXPECT_EQ(b.from_frame, a.from_frame);
  EXPECT_EQ(b.to_frame, a.to_frame);
}

struct MalformedAlignment {
  std::string text;
  std::size_t line;
  std::string message;
};

class MalformedAlignmentFile : public testing::TestWithParam<MalformedAlignment> {};

TEST_P(MalformedAlignmentFile, gets_an_error_with_file_line_and_expectation) {
  const MalformedAlignment& c = GetParam();
  test::expect_parse_error([&] { parse_alignment(c.text, "c.txt"); }, "c.txt", c.line, c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedAlignmentFile,
    testing::Values(MalformedAlignment{"", 0, "expected 3 or 4 matrix rows"},
                    MalformedAlignment{"# only a comment\n", 0, "found 0"},
                    MalformedAlignment{"1 0 0 0\n0 1 0 0\n", 2, "found 2"},
                    MalformedAlignment{"1 0 0 0\n0 1 0\n0 0 1 0\n", 2, "expected a matrix row of 4 numbers, found 3"},
                    MalformedAlignment{"1 0 0 0\n0 1 x 0\n0 0 1 0\n", 2, "column 3, found 'x'"},
                    MalformedAlignment{"1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n", 4, "must be 0 0 0 1"},
                    MalformedAlignment{"1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n0 0 0 1\n", 5, "at most 4"},
                    MalformedAlignment{"from low\n1 0 0 0\n", 1, "expected 'from LOW_FRAME to UP_FRAME'"},
                    MalformedAlignment{"1 0 0 0\nfrom a to b\n", 2, "before the matrix"},
                    MalformedAlignment{"1 0 0 nan\n0 1 0 0\n0 0 1 0\n", 1, "column 4"}));

TEST(Alignment, non_rigid_matrix_is_refused_with_its_orthogonality_error_and_determinant) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.1;  // a 10 % stretch
  const Rigidity r = rigidity(m);
  EXPECT_NEAR(r.orthogonality_error, 0.21, 1e-12);
  EXPECT_NEAR(r.determinant, 1.1, 1e-12);
  EXPECT_FALSE(is_rigid(r));
  try {
    rigid_alignment(m, "c.txt");
    FAIL();
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("c.txt: the alignment is not rigid"), std::string::npos) << what;
    EXPECT_NE(what.find("||R^T R - I|| = 0.21"), std::string::npos) << what;
    EXPECT_NE(what.find("det R = 1.1"), std::string::npos) << what;
  }
}

TEST(Alignment, rotation_printed_with_six_decimals_counts_as_rigid) {
  Eigen::Matrix4d m = example_alignment().matrix;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = std::round(m(i, j) * 1e6) / 1e6;
  }
  EXPECT_TRUE(is_rigid(rigidity(m)));
  const RigidTransform c = rigid_alignment(m, "c.txt");
  EXPECT_LT((c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(Alignment, aligned_lower_bones_move_by_exactly_c_and_the_inverse_brings_them_back) {
  const Alignment c = example_alignment();
  const TriMesh low = icosphere(2, 30.0, Eigen::Vector3d(100, -400, 50));
  const TriMesh moved = align_mesh(low, c.matrix);
  ASSERT_EQ(moved.vertices.size(), low.vertices.size());
  EXPECT_EQ(moved.triangles, low.triangles);
  for (std::size_t i = 0; i < low.vertices.size(); ++i) {
    EXPECT_EQ(moved.vertices[i], apply4(c.matrix, low.vertices[i]));
  }
  const Alignment back = inverse_alignment(c);
  EXPECT_EQ(back.from_frame, c.to_frame);
  EXPECT_EQ(back.to_frame, c.from_frame);
  const TriMesh restored = align_mesh(moved, back.matrix);
  for (std::size_t i = 0; i < low.vertices.size(); ++i) {
    EXPECT_LT((restored.vertices[i] - low.vertices[i]).norm(), 1e-9);
  }
}

TEST(Alignment, a_mirroring_matrix_reverses_the_triangles_to_keep_them_outward) {
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(2, 2) = -1.0;
  const TriMesh mesh = box();
  const TriMesh mirrored = align_mesh(mesh, mirror);
  EXPECT_EQ(mirrored.triangles[0][0], mesh.triangles[0][0]);
  EXPECT_EQ(mirrored.triangles[0][1], mesh.triangles[0][2]);
}

TEST(Alignment, landmark_tables_move_by_c_and_back) {
  LandmarkTable table;
  table.rows.push_back({1, "RME", 3, no_status, Eigen::Vector3d(10, 20, -700)});
  table.rows.push_back({2, "RLE", 3, no_status, Eigen::Vector3d(-60, 25, -710)});
  const Alignment c = example_alignment();
  const LandmarkTable moved = align_landmarks(table, c.matrix);
  const LandmarkTable back = align_landmarks(moved, inverse_alignment(c).matrix);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    EXPECT_EQ(moved.rows[i].name, table.rows[i].name);
    EXPECT_EQ(moved.rows[i].position, apply4(c.matrix, table.rows[i].position));
    EXPECT_LT((back.rows[i].position - table.rows[i].position).norm(), 1e-9);
  }
}

// §5.1: full.wrl Inlines the bone files; our VRML reader resolves the
// Inlines and applies the Transform.
TEST(SkeletonVrml, reading_full_wrl_gives_the_upper_bones_unchanged_and_the_lower_ones_moved_by_c) {
  ScratchDirectory dir;
  std::filesystem::create_directories(dir / "up");
  const TriMesh femur = icosphere(2, 20.0, Eigen::Vector3d(0, 0, -200));
  const TriMesh tibia = box(Eigen::Vector3d(-20, -20, -400), Eigen::Vector3d(20, 20, -10));
  write_vrml(femur, dir / "up/femur_r.wrl");
  write_mesh(tibia, dir / "tibia_r.stl");  // not VRML: converted next to the output
  const TriMesh femur_read = read_vrml(dir / "up/femur_r.wrl");
  const TriMesh tibia_read = read_mesh(dir / "tibia_r.stl");  // float32 STL
  const Alignment c = example_alignment();
  std::filesystem::create_directories(dir / "out");  // outputs create no folders but their own (full_bones/)
  const auto written = write_skeleton_vrml({dir / "up/femur_r.wrl"}, {dir / "tibia_r.stl"}, c, dir / "out/full.wrl");
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], dir / "out/full_bones/tibia_r.wrl");

  const TriMesh full = read_vrml(dir / "out/full.wrl");
  ASSERT_EQ(full.vertices.size(), femur_read.vertices.size() + tibia_read.vertices.size());
  ASSERT_EQ(full.triangles.size(), femur_read.triangles.size() + tibia_read.triangles.size());
  for (std::size_t i = 0; i < femur_read.vertices.size(); ++i) EXPECT_EQ(full.vertices[i], femur_read.vertices[i]);
  double worst = 0.0;
  for (std::size_t i = 0; i < tibia_read.vertices.size(); ++i) {
    const Eigen::Vector3d expected = apply4(c.matrix, tibia_read.vertices[i]);
    worst = std::max(worst, (full.vertices[femur_read.vertices.size() + i] - expected).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(SkeletonVrml, non_rigid_c_is_refused_and_nothing_is_written) {
  ScratchDirectory dir;
  write_vrml(box(), dir / "tibia_r.wrl");
  Alignment c = example_alignment();
  c.matrix(1, 1) *= 1.05;
  EXPECT_THROW(write_skeleton_vrml({}, {dir / "tibia_r.wrl"}, c, dir / "full.wrl"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "full.wrl"));
}

TEST(SkeletonVrml, a_non_rigid_c_is_refused_naming_the_alignment_file_not_the_output) {
  ScratchDirectory dir;
  write_vrml(box(), dir / "tibia_r.wrl");
  Alignment c = example_alignment();
  c.matrix(1, 1) *= 1.05;
  write_alignment(c, dir / "stretched_c.txt");
  const Alignment read = read_alignment(dir / "stretched_c.txt");
  EXPECT_EQ(read.source, (dir / "stretched_c.txt").string());
  try {
    write_skeleton_vrml({}, {dir / "tibia_r.wrl"}, read, dir / "full.wrl");
    ADD_FAILURE() << "a non-rigid C was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind((dir / "stretched_c.txt").string() + ": the alignment is not rigid", 0), 0u) << message;
    EXPECT_EQ(message.find("full.wrl"), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "full.wrl"));
}

// The numbers after "position" and "orientation" of the scene's Viewpoint.
std::pair<Eigen::Vector3d, Eigen::Vector4d> viewpoint_of(const std::string& text) {
  const std::size_t at = text.find("Viewpoint {");
  EXPECT_NE(at, std::string::npos) << text;
  std::istringstream position(text.substr(text.find("position", at) + 8));
  std::istringstream orientation(text.substr(text.find("orientation", at) + 11));
  Eigen::Vector3d p;
  Eigen::Vector4d r;
  position >> p.x() >> p.y() >> p.z();
  orientation >> r[0] >> r[1] >> r[2] >> r[3];
  return {p, r};
}

TEST(SkeletonVrml, a_viewpoint_frames_every_bone_from_the_subjects_right_with_the_upper_dataset_up) {
  ScratchDirectory dir;
  // Upper dataset at z 0..400 (DICOM: +z superior), lower at z -450..-50: up is +z, the right -x.
  write_vrml(box({-50, -30, 0}, {50, 30, 400}), dir / "femur_r.wrl");
  write_vrml(box({-40, -30, -450}, {40, 30, -50}), dir / "tibia_r.wrl");
  Alignment identity;
  write_skeleton_vrml({dir / "femur_r.wrl"}, {dir / "tibia_r.wrl"}, identity, dir / "full.wrl");
  const auto [p, r] = viewpoint_of(read_file(dir / "full.wrl"));
  const Eigen::Matrix3d camera = Eigen::AngleAxisd(r[3], r.head<3>().normalized()).toRotationMatrix();
  EXPECT_LT((camera * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9) << "the picture's up is +z";
  EXPECT_LT((camera * Eigen::Vector3d(0, 0, -1) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-9) << "looking from -x to +x";
  EXPECT_LT((camera * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9) << "the front (-y) to the right";
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.z(), -25.0, 1e-9);  // the centre of z -450..400
  // Every corner in the field of view (pi/4 on the picture's smaller side).
  for (const double y : {-30.0, 30.0}) {
    for (const double z : {-450.0, 400.0}) {
      const double depth = -50.0 - p.x();  // to the nearer face x = -50
      ASSERT_GT(depth, 0.0);
      EXPECT_LE(std::abs(z - p.z()) / depth, std::tan(std::numbers::pi / 8));
      EXPECT_LE(std::abs(y - p.y()) / depth, std::tan(std::numbers::pi / 8));
    }
  }
  // A scan whose z points to the feet (the upper dataset at lower z): up is -z, the right +x.
  write_vrml(box({-50, -30, -400}, {50, 30, 0}), dir / "femur_r.wrl");
  write_vrml(box({-40, -30, 50}, {40, 30, 450}), dir / "tibia_r.wrl");
  write_skeleton_vrml({dir / "femur_r.wrl"}, {dir / "tibia_r.wrl"}, identity, dir / "full.wrl");
  const auto [q, s] = viewpoint_of(read_file(dir / "full.wrl"));
  const Eigen::Matrix3d flipped = Eigen::AngleAxisd(s[3], s.head<3>().normalized()).toRotationMatrix();
  EXPECT_LT((flipped * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_GT(q.x(), 50.0);
  // The bones still read back through the scene, the Viewpoint aside.
  EXPECT_EQ(read_vrml(dir / "full.wrl").triangles.size(), 24u);
}

TEST(SkeletonVrml, allowed_non_rigid_c_is_carried_exactly_by_scale_and_scale_orientation) {
  ScratchDirectory dir;
  const TriMesh tibia = icosphere(1, 25.0, Eigen::Vector3d(5, 10, -300));
  write_vrml(tibia, dir / "tibia_r.wrl");
  Alignment c = example_alignment();
  Eigen::Matrix3d stretch_and_shear;
  stretch_and_shear << 1.02, 0.03, 0.0, 0.0, 0.97, 0.01, 0.0, 0.0, 1.05;
  c.matrix.topLeftCorner<3, 3>() = c.matrix.topLeftCorner<3, 3>() * stretch_and_shear;
  write_skeleton_vrml({}, {dir / "tibia_r.wrl"}, c, dir / "full.wrl", {.allow_nonrigid = true});
  const TriMesh original = read_vrml(dir / "tibia_r.wrl");
  const TriMesh full = read_vrml(dir / "full.wrl");
  ASSERT_EQ(full.vertices.size(), original.vertices.size());
  for (std::size_t i = 0; i < original.vertices.size(); ++i) {
    EXPECT_LT((full.vertices[i] - apply4(c.matrix, original.vertices[i])).norm(), 1e-9);
  }
}

TEST(SkeletonVrml, mirroring_c_cannot_be_a_transform_even_when_non_rigid_is_allowed) {
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(0, 0) = -1.0;
  EXPECT_THROW(vrml_transform_fields(mirror, false), InputError);
}

}  // namespace
}  // namespace vakhum
