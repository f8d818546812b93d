#include "vakhum/kinematics/segment_motion.h"

#include <gtest/gtest.h>

#include "../test_support/rotation_checks.h"
#include "../test_support/guide_data.h"
#include "guide_example.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum {
namespace {

class GuideExample : public ::testing::Test {
 protected:
  Trial trial = parse_pgd(test::guide_example_pgd(), "guide_example.pgd");
};

// The printed values of §6.2-6.3 come from tests/data/guide_example_6_2_6_3.tsv
// (with the ERRATA corrections), each checked to the precision the guide prints it.

TEST_F(GuideExample, theta_and_r_urprth_of_section_6_2) {
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();
  const UrpRecord* urp = find_urp(trial, "RTH");
  ASSERT_NE(urp, nullptr);
  // ERRATA: the third component is +0.0418 (printed -0.0418).
  const Eigen::Vector3d theta_rad = urp->rotation_vector * degrees_to_radians(1.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(theta_rad[k], printed.vector("theta_URPRTH_rad")[k], printed.tolerance("theta_URPRTH_rad")) << k;
  }
  test::expect_matrix_near(reference_pose(trial, "RTH").rotation, printed.matrix("R_URPRTH"), printed.tolerance("R_URPRTH"));
  EXPECT_EQ(reference_pose(trial, "RTH").translation, printed.vector("d_URPRTH"));
}

TEST_F(GuideExample, r_dofrth174_and_r_rthigh174_d_rthigh174_of_section_6_3) {
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();
  const DofRecord* dof = find_dof(trial, "RTH");
  ASSERT_NE(dof, nullptr);
  ASSERT_EQ(dof->frame_count(), 174u);
  const RigidTransform dof174 = technical_to_global(dof->rows.data() + 6 * 173);
  // ERRATA: [1][0] is -0.1080 (printed -0.0180 and -0.01080).
  test::expect_matrix_near(dof174.rotation, printed.matrix("R_DOFRTH174"), printed.tolerance("R_DOFRTH174"));
  EXPECT_EQ(dof174.translation, printed.vector("d_DOFRTH174"));
  const double* row174 = dof->rows.data() + 6 * 173;
  const Eigen::Vector3d theta_rad = Eigen::Vector3d(row174[0], row174[1], row174[2]) * degrees_to_radians(1.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(theta_rad[k], printed.vector("theta_DOFRTH174_rad")[k], printed.tolerance("theta_DOFRTH174_rad")) << k;
  }

  const RigidTransform pose = segment_motion(trial, "RTH", 173);  // frame #174
  test::expect_matrix_near(pose.rotation, printed.matrix("R_rthigh174"), printed.tolerance("R_rthigh174"));
  // ERRATA: (1821.202924, -0.063822, 25.479140) in double precision (printed 1821.202923, -0.063823, 25.479136).
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pose.translation[k], printed.vector("d_rthigh174")[k], printed.tolerance("d_rthigh174")) << k;
  }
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
  const std::string text = test::guide_example_pgd() + "!CALRLE\n10 20 30\n!CALRME\n-5 400 2\n";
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
