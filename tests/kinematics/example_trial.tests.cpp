#include "vakhum/kinematics/example_trial.h"

#include <gtest/gtest.h>

#include "../test_support/guide_data.h"

#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum {
namespace {

TEST(ExampleTrial, is_canonical_and_carries_the_guide_example) {
  const Trial trial = example_trial();
  EXPECT_EQ(format_pgd(trial), std::string(example_trial_text()));
  const RigidTransform pose = segment_motion(trial, "RTH", 173);
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();  // §6.3, ERRATA-corrected
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pose.translation[k], printed.vector("d_rthigh174")[k], printed.tolerance("d_rthigh174")) << k;
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(pose.rotation(k, j), printed.matrix("R_rthigh174")(k, j), printed.tolerance("R_rthigh174"));
    }
  }
}

TEST(ExampleTrial, has_all_seven_segments_with_their_landmarks) {
  const Trial trial = example_trial();
  ASSERT_EQ(trial_segments(trial).size(), 7u);
  for (const auto segment : segment_codes) {
    ASSERT_NE(find_dof(trial, segment), nullptr) << segment;
    EXPECT_EQ(find_dof(trial, segment)->frame_count(), 174u) << segment;
    // The 4-landmark subset and the full list both exist for every segment.
    EXPECT_EQ(landmarks_at_frame(trial, std::string(segment), 0, SegmentLandmarks::subset).names.size(), 4u);
    EXPECT_GE(landmarks_at_frame(trial, std::string(segment), 0, SegmentLandmarks::all).names.size(), 7u);
  }
}

}  // namespace
}  // namespace vakhum
