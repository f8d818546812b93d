#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../surface/scratch_directory.h"
#include "../surface/test_meshes.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {
namespace {
using test::box;

// Table 3 as the seed prints it: from the line of subject names to the
// line before the caption; empty if the seed is absent.
std::string seed_table3() {
  std::ifstream in(std::filesystem::path(VAKHUM_SEED_DIR) / "000_94877b2e59114233.txt");
  std::string line;
  std::string block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line.find("Subject001") != std::string::npos && line.find("Subject006") != std::string::npos) {
      inside = true;
    }
    if (inside && line.rfind("Table 3.", 0) == 0) break;
    if (inside) block += line + "\n";
  }
  return block;
}

const std::string small_tsv =
    "# two segments of subject006\n"
    "subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\n"
    "subject006\tpelvis\t69.2822\t-69.2822\t69.2822\t184.717\t-1483\t-220.116\n"
    "Subject006\tRightShank\t-137.9453\t139.2437\t-135.8641\t195.047\t-1994.72\t-257.861\n";

TEST(RegistrationTable, seed_table3_reads_every_subject_and_segment) {
  const std::string text = seed_table3();
  if (text.empty()) GTEST_SKIP() << "seed absent: " << VAKHUM_SEED_DIR;
  const RegistrationTable table = parse_registration_table(text, "table3.txt");
  EXPECT_EQ(table_subjects(table), (std::vector<std::string>{"subject001", "subject003", "subject004", "subject006"}));
  EXPECT_EQ(table.entries.size(), 4u * table3_segments.size());
  for (const auto& subject : table_subjects(table)) {
    for (const auto segment : table3_segments) {
      EXPECT_NE(find_registration(table, subject, segment), nullptr) << subject << " " << segment;
    }
  }
  const SegmentRegistration* shank = find_registration(table, "Subject006", "Right Shank");
  ASSERT_NE(shank, nullptr);
  EXPECT_EQ(shank->theta, Eigen::Vector3d(-137.9453, 139.2437, -135.8641));
  EXPECT_EQ(shank->translation, Eigen::Vector3d(195.047, -1994.72, -257.861));
  const SegmentRegistration* foot = find_registration(table, "subject001", "left_foot");
  ASSERT_NE(foot, nullptr);
  EXPECT_EQ(foot->translation, Eigen::Vector3d(184.025, -426.889, -293.725));
}

// §6.4 example with ERRATA.md: Eq. 2 in double precision gives small
// entries of +-2.93e-6 where the guide prints +-2.26e-6.
TEST(RegistrationTable, subject006_pelvis_gives_the_guide_r_ct_and_d_ct) {
  const std::string text = seed_table3();
  if (text.empty()) GTEST_SKIP() << "seed absent: " << VAKHUM_SEED_DIR;
  const RegistrationTable table = parse_registration_table(text, "table3.txt");
  const RigidTransform eq9 = ct_to_kinematics(table, "subject006", "pelvis");
  Eigen::Matrix3d printed;
  printed << -0.00000226384129, -0.99999999999487, 0.00000226384642,  //
      -0.00000226384642, -0.00000226384129, -0.99999999999487,        //
      0.99999999999487, -0.00000226384642, -0.00000226384129;
  EXPECT_LT((eq9.rotation - printed).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(eq9.rotation(0, 0), -2.92686479e-6, 1e-13);  // ERRATA: +-2.93e-6
  EXPECT_NEAR(eq9.rotation(0, 2), 2.92687335e-6, 1e-13);
  EXPECT_EQ(eq9.translation, Eigen::Vector3d(184.717, -1483, -220.116));
}

TEST(RegistrationTable, tsv_reads_and_writes_back_the_same_table) {
  const RegistrationTable table = parse_registration_table(small_tsv, "s6.tsv");
  ASSERT_EQ(table.entries.size(), 2u);
  EXPECT_EQ(table.entries[1].subject, "subject006");
  EXPECT_EQ(table.entries[1].segment, "right_shank");
  const RegistrationTable again = parse_registration_table(format_registration_table_tsv(table), "again.tsv");
  ASSERT_EQ(again.entries.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.entries[i].theta, table.entries[i].theta);
    EXPECT_EQ(again.entries[i].translation, table.entries[i].translation);
  }
}

TEST(RegistrationTable, seed_table3_and_its_tsv_agree) {
  const std::string text = seed_table3();
  if (text.empty()) GTEST_SKIP() << "seed absent";
  const RegistrationTable printed = parse_registration_table(text, "table3.txt");
  const RegistrationTable tsv = parse_registration_table(format_registration_table_tsv(printed), "table3.tsv");
  ASSERT_EQ(tsv.entries.size(), printed.entries.size());
  for (std::size_t i = 0; i < tsv.entries.size(); ++i) {
    EXPECT_EQ(tsv.entries[i].theta, printed.entries[i].theta);
    EXPECT_EQ(tsv.entries[i].translation, printed.entries[i].translation);
  }
}

TEST(RegistrationTable, subject_and_segment_spellings_are_normalised) {
  EXPECT_EQ(subject_key("Subject006"), "subject006");
  EXPECT_EQ(subject_key("S6"), "subject006");
  EXPECT_EQ(subject_key("subj6"), "subject006");
  EXPECT_EQ(subject_key("25"), "subject025");
  EXPECT_EQ(subject_key("Anna"), "anna");
  EXPECT_EQ(table3_segment_key("Right Thigh"), "right_thigh");
  EXPECT_EQ(table3_segment_key("l_patella"), "left_patella");
  EXPECT_EQ(table3_segment_key("LeftFoot"), "left_foot");
  EXPECT_EQ(table3_segment_key("Pelvis"), "pelvis");
  EXPECT_EQ(table3_segment_key("thigh"), "");
  EXPECT_EQ(table3_segment_key("Right Arm"), "");
}

struct MalformedTable {
  std::string text;
  std::size_t line;
  std::string message;
};

class MalformedRegistrationTable : public testing::TestWithParam<MalformedTable> {};

TEST_P(MalformedRegistrationTable, gets_an_error_with_file_line_and_expectation) {
  const MalformedTable& c = GetParam();
  try {
    parse_registration_table(c.text, "t3.txt");
    FAIL() << "no error for: " << c.text;
  } catch (const ParseError& error) {
    EXPECT_EQ(error.file(), "t3.txt");
    EXPECT_EQ(error.line(), c.line);
    EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedRegistrationTable,
    testing::Values(
        MalformedTable{"", 0, "empty file"},
        MalformedTable{"subject\tsegment\ttx\n", 1, "expected the TSV header"},
        MalformedTable{"subject segment tx ty tz dx dy dz\ns6 pelvis 1 2 3 4 5\n", 2, "expected 8 fields"},
        MalformedTable{"subject segment tx ty tz dx dy dz\ns6 arm 1 2 3 4 5 6\n", 2, "'arm' is not a Table 3 segment"},
        MalformedTable{"subject segment tx ty tz dx dy dz\ns6 pelvis 1 2 3 4 5 6\nS6 Pelvis 1 2 3 4 5 6\n", 3,
                       "second entry for subject subject006, segment pelvis (first at line 2)"},
        MalformedTable{"\tSubject006\nPelvis\t(mm)\t1 2 3\n\t(deg)\t1 2\n", 3, "expected 3 numbers for each of the 1"},
        MalformedTable{"\tSubject006\nPelvis\t(mm)\t1 2 3\nRight Thigh\t(mm)\t1 2 3\n", 2, "segment pelvis has no (deg) line"},
        MalformedTable{"\tSubject006\nPelvis\t(mm)\t1 2 3\n\t(deg)\t1 q 3\n", 3, "found 'q'"},
        MalformedTable{"\tSubject006\nPelvis 1 2 3\n", 2, "expected a '(mm)' or '(deg)' line"},
        MalformedTable{"\tSubject006\n\t(mm)\t1 2 3\n", 2, "expected the segment name before (mm)"},
        MalformedTable{"\tSubject006\n", 1, "no segment lines"}));

TEST(BoneRegistration, eq9_puts_a_bone_where_r_ct_and_d_ct_say) {
  ScratchDirectory dir;
  const RegistrationTable table = parse_registration_table(small_tsv, "s6.tsv");
  TriMesh tibia = box(Eigen::Vector3d(-20, -20, -400), Eigen::Vector3d(20, 20, -10));
  write_mesh(tibia, dir / "RightTibia.ply", {.ascii = true});
  tibia = read_mesh(dir / "RightTibia.ply");
  const std::vector<PosedBone> bones = register_bones(table, "S6", {dir / "RightTibia.ply"});
  ASSERT_EQ(bones.size(), 1u);
  EXPECT_EQ(bones[0].name, "RightTibia");
  EXPECT_EQ(bones[0].segment, "RSH");
  const Eigen::Matrix3d r = rotation_matrix_from_vector(
      Eigen::Vector3d(-137.9453, 139.2437, -135.8641) * degrees_to_radians(1.0));
  for (std::size_t i = 0; i < tibia.vertices.size(); ++i) {
    EXPECT_LT((bones[0].mesh.vertices[i] - (r * tibia.vertices[i] + Eigen::Vector3d(195.047, -1994.72, -257.861))).norm(),
              1e-9);
  }
}

TEST(BoneRegistration, a_patella_is_registered_with_its_own_row_and_moves_with_its_thigh) {
  const std::string text = seed_table3();
  if (text.empty()) GTEST_SKIP() << "seed absent";
  const RegistrationTable table = parse_registration_table(text, "table3.txt");
  const auto plans = plan_bone_registration(table, "subject001", {"patella_r.stl", "femur_r.stl"});
  EXPECT_EQ(plans[0].table3_segment, "right_patella");
  EXPECT_EQ(plans[0].pgd_segment, "RTH");
  EXPECT_EQ(plans[1].pgd_segment, "RTH");
  EXPECT_EQ(plans[0].ct_to_kinematics.translation, Eigen::Vector3d(189.617, 41.2839, -274.856));
  EXPECT_EQ(plans[1].ct_to_kinematics.translation, Eigen::Vector3d(183.807, 43.8118, -251.58));
}

TEST(BoneRegistration, a_table_without_the_segment_of_a_bone_is_an_error_before_any_mesh_is_read) {
  const RegistrationTable table = parse_registration_table(small_tsv, "s6.tsv");
  try {
    register_bones(table, "subject006", {"does/not/exist/tibia_r.stl", "does/not/exist/femur_l.stl"});
    FAIL();
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("femur_l.stl: the registration table has no row for subject subject006, segment left_thigh"),
              std::string::npos)
        << what;
  }
}

TEST(BoneRegistration, an_override_gives_the_segment_of_a_file_whose_name_says_nothing) {
  const RegistrationTable table = parse_registration_table(small_tsv, "s6.tsv");
  const auto plans = plan_bone_registration(table, "6", {"scan/bone07.stl"},
                                            parse_bone_assignment({"bone07.stl=Right Shank"}));
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].table3_segment, "right_shank");
  EXPECT_EQ(plans[0].pgd_segment, "RSH");
}

}  // namespace
}  // namespace vakhum
