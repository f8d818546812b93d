// The scene walk the three simulation writers share (src/skeleton/
// scene_walk.h), against the H-Anim 1.1 lower-limb hierarchy written out
// here by hand (HumanoidRoot > sacroiliac > hips > knees > ankles, the
// hierarchy of skeleton/animation.h) and against the trial's own records:
// every joint opened and closed at its depth, each segment with its shapes
// and every landmark as a site, each moving joint's motion at every frame.
#include "../../src/skeleton/scene_walk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "animation_test_support.h"
#include "vakhum/kinematics/reference_posture.h"

namespace vakhum {
namespace {

// Writes each call as a line: "<depth>joint r_hip moving", ...
class RecordingEmitter final : public SceneEmitter {
 public:
  explicit RecordingEmitter(const Animation& animation) : a_(animation) {}
  std::vector<std::string> calls;
  std::vector<std::optional<RigidTransform>> rests;

  void begin_scene() override { calls.push_back("scene"); }
  void begin_joint(std::size_t j, std::size_t depth, const std::optional<RigidTransform>& rest) override {
    calls.push_back(std::to_string(depth) + " joint " + a_.joints[j].name + (rest ? " moving" : " still"));
    rests.resize(a_.joints.size());
    rests[j] = rest;
  }
  void begin_segment(std::size_t j, std::size_t depth) override {
    calls.push_back(std::to_string(depth) + " segment " + a_.joints[j].segment_name);
  }
  void shape(std::size_t, const AnimationShape& shape, std::size_t depth) override {
    calls.push_back(std::to_string(depth) + " shape " + shape.name);
  }
  void site(std::size_t j, std::size_t i, std::size_t) override { sites[a_.joints[j].segment_code].push_back(a_.joints[j].sites.names[i]); }
  void end_segment(std::size_t j, std::size_t depth) override {
    calls.push_back(std::to_string(depth) + " end segment " + a_.joints[j].segment_name);
  }
  void end_joint(std::size_t j, std::size_t depth) override {
    calls.push_back(std::to_string(depth) + " end joint " + a_.joints[j].name);
  }
  void end_skeleton() override { calls.push_back("skeleton"); }
  void motion(std::size_t j, const std::vector<RigidTransform>& local) override {
    calls.push_back("motion " + a_.joints[j].name + " " + std::to_string(local.size()));
    motions.emplace_back(j, local);
  }
  void end_scene() override { calls.push_back("end"); }

  std::map<std::string, std::vector<std::string>> sites;
  std::vector<std::pair<std::size_t, std::vector<RigidTransform>>> motions;

 private:
  const Animation& a_;
};

TEST(SceneWalk, the_example_trial_is_walked_depth_first_in_the_h_anim_hierarchy) {
  const Trial trial = example_trial();
  const Animation animation = segment_animation(trial, "walking");
  RecordingEmitter emitter(animation);
  walk_scene(animation, emitter);
  const std::vector<std::string> expected = {
      "scene",
      "0 joint HumanoidRoot moving",
      "1 joint sacroiliac still",  // moves with the root: the pelvis drives both
      "1 segment pelvis", "1 shape IPE", "1 end segment pelvis",
      "2 joint r_hip moving", "2 segment r_thigh", "2 shape RTH", "2 end segment r_thigh",
      "3 joint r_knee moving", "3 segment r_calf", "3 shape RSH", "3 end segment r_calf",
      "4 joint r_ankle moving", "4 segment r_hindfoot", "4 shape RFO", "4 end segment r_hindfoot",
      "4 end joint r_ankle", "3 end joint r_knee", "2 end joint r_hip",
      "2 joint l_hip moving", "2 segment l_thigh", "2 shape LTH", "2 end segment l_thigh",
      "3 joint l_knee moving", "3 segment l_calf", "3 shape LSH", "3 end segment l_calf",
      "4 joint l_ankle moving", "4 segment l_hindfoot", "4 shape LFO", "4 end segment l_hindfoot",
      "4 end joint l_ankle", "3 end joint l_knee", "2 end joint l_hip",
      "1 end joint sacroiliac", "0 end joint HumanoidRoot",
      "skeleton",
      "motion HumanoidRoot 174", "motion r_hip 174", "motion r_knee 174", "motion r_ankle 174",
      "motion l_hip 174", "motion l_knee 174", "motion l_ankle 174",
      "end"};
  EXPECT_EQ(emitter.calls, expected);

  // Every landmark of each segment's PGD records is a site, in their order.
  for (const char* segment : {"IPE", "RTH", "RSH", "RFO", "LTH", "LSH", "LFO"}) {
    EXPECT_EQ(emitter.sites[segment], reference_posture(trial, segment, SegmentLandmarks::all).names) << segment;
  }
  // The motions are the joints' local motions, frame 1 also the rest.
  for (const auto& [joint, local] : emitter.motions) {
    ASSERT_TRUE(emitter.rests[joint].has_value()) << animation.joints[joint].name;
    EXPECT_EQ(emitter.rests[joint]->rotation, local[0].rotation);
    EXPECT_EQ(emitter.rests[joint]->translation, local[0].translation);
    for (const std::size_t n : {std::size_t{0}, std::size_t{99}, std::size_t{173}}) {
      const RigidTransform expected_motion = joint_local_motion(animation, joint, n);
      EXPECT_EQ(local[n].rotation, expected_motion.rotation) << n;
      EXPECT_EQ(local[n].translation, expected_motion.translation) << n;
    }
  }
}

TEST(SceneWalk, without_the_shank_the_ankle_is_walked_inside_the_hip) {
  const Animation animation = segment_animation(test::trial_without("RSH"), "walking");
  RecordingEmitter emitter(animation);
  walk_scene(animation, emitter);
  const auto at = [&](const std::string& call) {
    return std::find(emitter.calls.begin(), emitter.calls.end(), call) - emitter.calls.begin();
  };
  EXPECT_LT(at("2 joint r_hip moving"), at("3 joint r_ankle moving"));
  EXPECT_LT(at("3 end joint r_ankle"), at("2 end joint r_hip"));
  EXPECT_EQ(at("3 joint r_knee moving"), static_cast<std::ptrdiff_t>(emitter.calls.size()));  // not there
}

TEST(SceneWalk, bones_are_the_shapes_of_their_segment_a_segment_without_bones_is_still_walked) {
  const Trial trial = example_trial();
  const Animation animation = bone_animation(
      trial, "walking", {test::tetrahedron_bone("femur_r", "RTH", {0, 0, 0}), test::tetrahedron_bone("patella_r", "RTH", {50, 0, 0})});
  RecordingEmitter emitter(animation);
  walk_scene(animation, emitter);
  const auto at = [&](const std::string& call) {
    return std::find(emitter.calls.begin(), emitter.calls.end(), call) - emitter.calls.begin();
  };
  EXPECT_EQ(at("2 shape femur_r") + 1, at("2 shape patella_r"));
  EXPECT_EQ(at("2 segment r_thigh") + 1, at("2 shape femur_r"));
  EXPECT_EQ(at("3 segment r_calf") + 1, at("3 end segment r_calf"));  // no bone, its sites only
}

}  // namespace
}  // namespace vakhum
