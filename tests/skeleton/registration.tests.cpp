#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "../surface/test_meshes.h"
#include "../test_support/guide_data.h"
#include "../test_support/skip.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {
namespace {
using test::box;

// Table 3 as typed into tests/data (guide §6.4; tests/data/README.md).
RegistrationTable typed_table3() { return read_registration_table(test::test_data_dir() / "table3.tsv"); }

// Table 3 as the seed prints it: from the line of subject names to the
// line before the caption; empty if the seed is absent. Read only to check
// the printed-layout reader against the typed-in table.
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

TEST(RegistrationTable, table3_has_every_subject_and_segment) {
  const RegistrationTable table = typed_table3();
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

// §6.4 example (tests/data/guide_example_6_4.tsv) with ERRATA.md: Eq. 2 in
// double precision gives small entries of +-2.93e-6 where the guide prints
// +-2.26e-6; the printed matrix still agrees to 1e-5.
TEST(RegistrationTable, subject006_pelvis_gives_the_guide_r_ct_and_d_ct) {
  const test::GuideQuantities& example = test::guide_example_6_4();
  const RegistrationTable table = typed_table3();  // find_registration points into it
  const SegmentRegistration* pelvis = find_registration(table, "subject006", "pelvis");
  ASSERT_NE(pelvis, nullptr);
  EXPECT_EQ(pelvis->theta, example.vector("theta_CT_deg"));
  EXPECT_EQ(pelvis->translation, example.vector("d_CT"));
  const RigidTransform eq9 = ct_to_kinematics(typed_table3(), "subject006", "pelvis");
  EXPECT_LT((eq9.rotation - example.matrix("R_CT")).cwiseAbs().maxCoeff(), example.tolerance("R_CT"));
  EXPECT_LT((eq9.rotation - example.matrix("R_CT.printed")).cwiseAbs().maxCoeff(), example.tolerance("R_CT.printed"));
  EXPECT_EQ(eq9.translation, example.vector("d_CT"));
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

TEST(RegistrationTable, table3_written_as_tsv_reads_back_the_same) {
  const RegistrationTable typed = typed_table3();
  const RegistrationTable tsv = parse_registration_table(format_registration_table_tsv(typed), "table3.tsv");
  ASSERT_EQ(tsv.entries.size(), typed.entries.size());
  for (std::size_t i = 0; i < tsv.entries.size(); ++i) {
    EXPECT_EQ(tsv.entries[i].theta, typed.entries[i].theta);
    EXPECT_EQ(tsv.entries[i].translation, typed.entries[i].translation);
  }
}

// Conformance: the seed's Table 3, in the printed layout (the subjects side
// by side, a (mm) and a (deg) line per segment), reads as the typed-in table.
TEST(RegistrationTableConformance, the_seeds_printed_table3_reads_as_the_table_typed_into_tests_data) {
  const std::string text = seed_table3();
  if (text.empty()) VAKHUM_SKIP_OR_FAIL("the seed is absent: " << VAKHUM_SEED_DIR);
  const RegistrationTable printed = parse_registration_table(text, "table3.txt");
  const RegistrationTable typed = typed_table3();
  ASSERT_EQ(printed.entries.size(), typed.entries.size());
  for (const SegmentRegistration& entry : typed.entries) {
    const SegmentRegistration* found = find_registration(printed, entry.subject, entry.segment);
    ASSERT_NE(found, nullptr) << entry.subject << " " << entry.segment;
    EXPECT_EQ(found->theta, entry.theta) << entry.subject << " " << entry.segment;
    EXPECT_EQ(found->translation, entry.translation) << entry.subject << " " << entry.segment;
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

TEST(RegistrationTable, choose_subject_takes_the_only_subject_and_refuses_an_unknown_one_listing_the_subjects) {
  const RegistrationTable one = parse_registration_table(small_tsv, "s6.tsv");
  EXPECT_EQ(choose_subject(one, "", "s6.tsv"), "subject006");
  EXPECT_EQ(choose_subject(one, "S6", "s6.tsv"), "subject006");
  try {
    choose_subject(one, "subject002", "s6.tsv");
    ADD_FAILURE() << "subject002 is not in the table";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("s6.tsv: no subject subject002"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("its subjects: subject006"), std::string::npos) << error.what();
  }
  const RegistrationTable two = parse_registration_table(
      small_tsv + "subject001\tpelvis\t0\t0\t0\t1\t2\t3\n", "two.tsv");
  try {
    choose_subject(two, "", "two.tsv");
    ADD_FAILURE() << "two subjects, none chosen";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("two.tsv holds several subjects (subject006 subject001)"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(choose_subject(two, "1", "two.tsv"), "subject001");
}

TEST_P(MalformedRegistrationTable, gets_an_error_with_file_line_and_expectation) {
  const MalformedTable& c = GetParam();
  test::expect_parse_error([&] { parse_registration_table(c.text, "t3.txt"); }, "t3.txt", c.line, c.message);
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
  const RegistrationTable table = typed_table3();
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
