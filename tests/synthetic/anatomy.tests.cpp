// The synthetic subject's anatomy against what the issue asks of it: adult
// dimensions, every Table 6 landmark on its bone, anatomical frames along
// the frame annex's axes, bones apart by a joint space.
#include "vakhum/synthetic/anatomy.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/synthetic/subject_tables.h"

namespace vakhum::synthetic {
namespace {

using V = Eigen::Vector3d;

/// The distance along `direction` from `from` to where the bone ends (ray
/// march in 0.05 mm steps, independent of the library's bisection).
double extent(Bone bone, Side side, const V& from, const V& direction) {
  const V u = direction.normalized();
  double t = 0;
  while (bone_distance(bone, side, from + (t + 0.05) * u) < 0 && t < 1000) t += 0.05;
  return t;
}

// The file names of the models (the FE set's --fe-bones): the guide's bone
// words with _r or _l, and nothing else.
TEST(SyntheticAnatomy, bone_model_names_read_back_to_their_bone_and_side) {
  EXPECT_EQ(bone_model_name(Bone::hemipelvis, Side::left), "iliac_l");
  EXPECT_EQ(bone_model_name(Bone::forefoot, Side::right), "forefoot_r");
  std::size_t names = 0;
  for (Bone bone : all_bones) {
    for (Side side : {Side::right, Side::left}) {
      const auto model = bone_model_of(bone_model_name(bone, side));
      ASSERT_TRUE(model.has_value());
      EXPECT_EQ(model->bone, bone);
      EXPECT_EQ(model->side, side);
      ++names;
    }
  }
  EXPECT_EQ(names, 16u);
  for (const char* other : {"femur", "femur_x", "right_femur", "Femur_r", "femur_r ", "", "all"}) {
    EXPECT_FALSE(bone_model_of(other).has_value()) << other;
  }
}

TEST(SyntheticAnatomy, has_adult_dimensions) {
  const auto lm = standing_landmarks();
  // The femoral head: 23 mm radius around RFH.
  EXPECT_NEAR(bone_distance(Bone::femur, Side::right, lm.at("RFH")), -23.0, 0.01);
  // Femur length, head top to the lowest condyle: about 430 mm.
  const double top = lm.at("RFH").y() + extent(Bone::femur, Side::right, lm.at("RFH"), V::UnitY());
  const double bottom = std::min(lm.at("RMC").y(), lm.at("RLC").y());
  EXPECT_NEAR(top - bottom, 430.0, 10.0);
  // Tibia: plateau to the medial malleolus tip, about 370-390 mm.
  const double plateau = lm.at("RYT").y();
  EXPECT_GT(plateau - lm.at("RMM").y(), 360.0);
  EXPECT_LT(plateau - lm.at("RMM").y(), 410.0);
  // Inter-ASIS distance of an adult: 220-260 mm.
  EXPECT_NEAR((lm.at("RAS") - lm.at("LAS")).norm(), 240.0, 20.0);
}

TEST(SyntheticAnatomy, every_table6_landmark_lies_on_its_bone) {
  const auto lm = standing_landmarks();
  for (const std::string_view acronym : table6_acronyms()) {
    for (Side side : {Side::right, Side::left}) {
      const std::string name = side_letter(side) + std::string(acronym);
      ASSERT_TRUE(lm.count(name)) << name;
      double nearest = 1e9;
      for (Bone bone : all_bones) nearest = std::min(nearest, std::abs(bone_distance(bone, side, lm.at(name))));
      if (acronym == "AC" || acronym == "FH") {
        EXPECT_NEAR(bone_distance(Bone::femur, side, lm.at(name)), -23.0, 0.01) << name;  // the head's centre
      } else {
        EXPECT_LT(nearest, 0.01) << name;
      }
    }
  }
}

TEST(SyntheticAnatomy, the_left_side_mirrors_the_right) {
  const auto lm = standing_landmarks();
  const V p(5, 500, 80);
  EXPECT_DOUBLE_EQ(bone_distance(Bone::femur, Side::left, V(p.x(), p.y(), -p.z())),
                   bone_distance(Bone::femur, Side::right, p));
  EXPECT_EQ(lm.at("LME"), V(lm.at("RME").x(), lm.at("RME").y(), -lm.at("RME").z()));
}

TEST(SyntheticAnatomy, anatomical_frames_follow_the_frame_annex_axes) {
  // ERRATA "Reference frames": x anterior, y up, z right, on both sides; in
  // an upright posture every AF is close to these axes, the pelvis's tilted
  // forward by the anatomical 10 deg (PSIS 29 mm above ASIS).
  const auto lm = standing_landmarks();
  const LandmarkTable table = table6_layout(lm);
  const auto frames = anatomical_frames(table, Protocol::virtual_palpation);
  ASSERT_EQ(frames.size(), 9u);
  for (const AnatomicalFrame& f : frames) {
    const double angle = Eigen::AngleAxisd(f.anatomical_to_table.rotation).angle() * 180 / M_PI;
    EXPECT_LT(angle, f.segment == "IPELVI" ? 11.0 : 10.0) << f.segment;
  }
  // The knee AF origin is the midpoint of the epicondyles.
  EXPECT_TRUE(frames[1].anatomical_to_table.translation.isApprox(0.5 * (lm.at("RLE") + lm.at("RME")), 1e-12));
}

TEST(SyntheticAnatomy, neighbouring_bones_are_apart_by_a_joint_space) {
  // No point lies within 1.5 mm of two bones: each bone is its own component
  // on a CT of 1.6 mm pixels (the threshold passes through the joint space).
  const std::vector<std::pair<Bone, Bone>> pairs = {
      {Bone::hemipelvis, Bone::femur}, {Bone::femur, Bone::patella},   {Bone::femur, Bone::tibia},
      {Bone::femur, Bone::fibula},     {Bone::tibia, Bone::fibula},    {Bone::tibia, Bone::talus},
      {Bone::fibula, Bone::talus},     {Bone::talus, Bone::calcaneus}, {Bone::talus, Bone::forefoot},
      {Bone::calcaneus, Bone::forefoot}};
  for (const auto& [a, b] : pairs) {
    const Eigen::AlignedBox3d both = bone_box(a, Side::right).intersection(bone_box(b, Side::right));
    if (both.isEmpty()) continue;
    double closest = 1e9;
    for (double x = both.min().x(); x <= both.max().x(); x += 1.0) {
      for (double y = both.min().y(); y <= both.max().y(); y += 1.0) {
        for (double z = both.min().z(); z <= both.max().z(); z += 1.0) {
          const V p(x, y, z);
          closest = std::min(closest, std::max(bone_distance(a, Side::right, p), bone_distance(b, Side::right, p)));
        }
      }
    }
    EXPECT_GT(closest, 1.5) << bone_word(a) << " and " << bone_word(b);
  }
  // The two hemi-pelves meet at the symphysis with a gap.
  EXPECT_GT(bone_distance(Bone::hemipelvis, Side::right, V(45, 858, 0)), 3.0);
}

TEST(SyntheticAnatomy, fiducial_balls_sit_outside_the_bones_on_pins) {
  int knee = 0;
  for (const FiducialBall& f : fiducials()) {
    EXPECT_GT(bone_distance(f.bone, f.side, f.centre), f.radius + 5.0) << f.name;
    EXPECT_NEAR(std::abs(bone_distance(f.bone, f.side, f.pin_base)), 0.0, 3.0) << f.name;
    if (f.centre.y() > 400 && f.centre.y() < 560) ++knee;
  }
  EXPECT_GE(knee, 8);  // four or more per knee, where both datasets overlap
}

}  // namespace
}  // namespace vakhum::synthetic
