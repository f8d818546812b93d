#include "vakhum/kinematics/segment_motion.h"

#include <gtest/gtest.h>

#include "guide_example.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum {
namespace {

void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double tolerance) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(actual(i, j), expected(i, j), tolerance) << "entry " << i << "," << j;
}

class GuideExample : public ::testing::Test {
 protected:
  Trial trial = parse_pgd(testing::guide_example_pgd(), "guide_example.pgd");
};

TEST_F(GuideExample, r_urprth_of_section_6_2) {
  Eigen::Matrix3d printed;
  printed << 0.9701, -0.0436, -0.2386, 0.0392, 0.9990, -0.0233, 0.2394, 0.0133, 0.9708;
  expect_matrix_near(reference_pose(trial, "RTH").rotation, printed, 1e-4);
  EXPECT_EQ(reference_pose(trial, "RTH").translation, Eigen::Vector3d(-46.152181, -521.877798, 98.028080));
}

TEST_F(GuideExample, r_dofrth174_and_r_rthigh174_of_section_6_3) {
  const DofRecord* dof = find_dof(trial, "RTH");
  ASSERT_NE(dof, nullptr);
  ASSERT_EQ(dof->frame_count(), 174u);
  Eigen::Matrix3d printed_dof;  // ERRATA: [1][0] is -0.1080
  printed_dof << 0.9817, 0.0890, -0.1686, -0.1080, 0.9884, -0.1069, 0.1571, 0.1231, 0.9799;
  expect_matrix_near(technical_to_global(dof->rows.data() + 6 * 173).rotation, printed_dof, 1e-4);

  const RigidTransform pose = segment_motion(trial, "RTH", 173);  // frame #174
  Eigen::Matrix3d printed_rthigh;
  printed_rthigh << 0.9887, 0.1313, 0.0725, -0.1223, 0.9856, -0.1165, -0.0868, 0.1063, 0.9905;
  expect_matrix_near(pose.rotation, printed_rthigh, 1e-4);
  // ERRATA: (1821.202924, -0.063822, 25.479140) in double precision.
  EXPECT_NEAR(pose.translation.x(), 1821.202924, 1e-4);
  EXPECT_NEAR(pose.translation.y(), -0.063822, 1e-4);
  EXPECT_NEAR(pose.translation.z(), 25.479140, 1e-4);
}

TEST_F(GuideExample, every_frame_matches_the_single_frame_form) {
  const auto all = segment_motions(trial, "RTH");
  ASSERT_EQ(all.size(), 174u);
  for (std::size_t n : {0u, 1u, 100u, 173u}) {
    const RigidTransform one = segment_motion(trial, "RTH", n);
    EXPECT_EQ(all[n].rotation, one.rotation);
    EXPECT_EQ(all[n].translation, one.translation);
  }
}

TEST_F(GuideExample, missing_segment_and_frame_out_of_range_name_the_segment) {
  try {
    segment_motion(trial, "LTH", 0);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("LTH"), std::string::npos) << error.what();
  }
  try {
    segment_motion(trial, "RTH", 174);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("frame 175"), std::string::npos) << error.what();
  }
}

TEST(Simulation, landmarks_follow_eq4_and_equal_the_dof_pose) {
  const std::string text = testing::guide_example_pgd() + "!CALRLE\n10 20 30\n!CALRME\n-5 400 2\n";
  const Trial trial = parse_pgd(text, "with_landmarks.pgd");
  const LandmarkSet at174 = landmarks_at_frame(trial, "RTH", 173, SegmentLandmarks::all);
  ASSERT_EQ(at174.names, (std::vector<std::string>{"RLE", "RME"}));  // §6.1 order: LE before ME
  const RigidTransform dof174 = technical_to_global(find_dof(trial, "RTH")->rows.data() + 6 * 173);
  EXPECT_LE((at174.points.col(0) - dof174(Eigen::Vector3d(10, 20, 30))).norm(), 1e-9);
  EXPECT_LE((at174.points.col(1) - dof174(Eigen::Vector3d(-5, 400, 2))).norm(), 1e-9);
  // The 4-landmark subset needs RFH and RGT too.
  try {
    landmarks_at_frame(trial, "RTH", 0, SegmentLandmarks::subset);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("RTH"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("RFH"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace vakhum
