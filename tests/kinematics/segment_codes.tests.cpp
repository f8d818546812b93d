#include "vakhum/kinematics/segment_codes.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

TEST(SegmentCodes, landmarks_go_to_their_table_4_body) {
  EXPECT_EQ(segment_of_landmark("IS2"), "IPE");
  EXPECT_EQ(segment_of_landmark("IPY"), "IPE");
  EXPECT_EQ(segment_of_landmark("RAC"), "IPE");
  EXPECT_EQ(segment_of_landmark("LAS"), "IPE");
  EXPECT_EQ(segment_of_landmark("RFH"), "RTH");
  EXPECT_EQ(segment_of_landmark("LME"), "LTH");
  EXPECT_EQ(segment_of_landmark("RHF"), "RSH");
  EXPECT_EQ(segment_of_landmark("LLM"), "LSH");
  EXPECT_EQ(segment_of_landmark("RCA"), "RFO");
  EXPECT_EQ(segment_of_landmark("LPT"), "LFO");
  EXPECT_EQ(segment_of_landmark("RP1"), "");  // patella: no PGD segment
  EXPECT_EQ(segment_of_landmark("XYZ"), "");
}

TEST(SegmentCodes, overrides_win_over_the_default_rule) {
  const LandmarkAssignment overrides = parse_landmark_assignment({" RAC=RTH", " RP1 = RTH ", ""});
  EXPECT_EQ(overrides.size(), 2u);
  EXPECT_EQ(segment_of_landmark("RAC", overrides), "RTH");
  EXPECT_EQ(segment_of_landmark("RP1", overrides), "RTH");
  EXPECT_EQ(segment_of_landmark("LAC", overrides), "IPE");
  EXPECT_THROW(parse_landmark_assignment({"RAC"}), InputError);
  EXPECT_THROW(parse_landmark_assignment({"=RTH"}), InputError);
}

TEST(AnatomicalSegment, all_option_keeps_the_guide_order_then_the_file_order) {
  const Trial trial = parse_pgd("!CALRXX\n0 0 0\n!CALRME\n1 0 0\n!CALRFH\n2 0 0\n!CALRGT\n3 0 0\n",
                                "order.pgd");
  const LandmarkAssignment overrides = {{"RXX", "RTH"}};
  const LandmarkSet set = anatomical_segment(trial, "RTH", SegmentLandmarks::all, overrides);
  EXPECT_EQ(set.names, (std::vector<std::string>{"RFH", "RGT", "RME", "RXX"}));
  EXPECT_EQ(set.points(0, 0), 2.0);
  EXPECT_EQ(set.points(0, 3), 0.0);
  EXPECT_TRUE(anatomical_segment(trial, "RTH", SegmentLandmarks::all).names.size() == 3u);
}

}  // namespace
}  // namespace vakhum
