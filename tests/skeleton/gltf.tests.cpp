// The .glb against the glTF 2.0 specification and against values computed
// here, never against the library that wrote it: the GLB container and the
// accessors as the specification lays them out (§4.4 GLB, §5 properties),
// node motions against Eq. 5 computed in the test from the PGD numbers
// (tests/test_support/reference_kinematics.h) and against the guide's
// printed R_rthigh174 and d_rthigh174 (tests/data), positions' bounds
// against Eq. 1 applied to the landmarks, and the file once more through
// Python's json and struct.
#include "vakhum/skeleton/gltf.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/glb_reader.h"
#include "../test_support/guide_data.h"
#include "../test_support/reference_kinematics.h"
#include "../test_support/skip.h"
#include "animation_test_support.h"
#include "guide_animation.h"
#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

using test::expect_valid_structure;
using test::Glb;

// Each node's local transform at each frame (§5.25: its TRS properties, or
// the values of its animation channels), composed down the node tree.
struct NodeMotion {
  std::vector<std::size_t> parent;                          // nodes.size() for a root
  std::vector<std::vector<float>> rotations, translations;  // per node, 4 or 3 floats per frame; empty: TRS
  std::vector<float> times;

  explicit NodeMotion(const Glb& glb) {
    const nlohmann::json& nodes = glb.json["nodes"];
    parent.assign(nodes.size(), nodes.size());
    rotations.resize(nodes.size());
    translations.resize(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      for (const std::size_t c : nodes[n].value("children", std::vector<std::size_t>{})) parent[c] = n;
    }
    const nlohmann::json& animation = glb.json["animations"][0];
    for (const nlohmann::json& channel : animation["channels"]) {
      const nlohmann::json& sampler = animation["samplers"][channel["sampler"].get<std::size_t>()];
      EXPECT_EQ(sampler["interpolation"], "LINEAR");
      times = glb.floats(sampler["input"]);
      const std::size_t node = channel["target"]["node"];
      (channel["target"]["path"] == "rotation" ? rotations : translations)[node] = glb.floats(sampler["output"]);
    }
  }

  test::ReferencePose local(const Glb& glb, std::size_t node, std::size_t frame) const {
    const nlohmann::json& n = glb.json["nodes"][node];
    const std::vector<float> rest_q = n.value("rotation", std::vector<float>{0, 0, 0, 1});
    const std::vector<float> rest_t = n.value("translation", std::vector<float>{0, 0, 0});
    const float* q = rotations[node].empty() ? rest_q.data() : &rotations[node][4 * frame];
    const float* t = translations[node].empty() ? rest_t.data() : &translations[node][3 * frame];
    EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-6) << "unit quaternion";
    test::ReferencePose pose;
    pose.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();  // x y z w
    pose.translation = Eigen::Vector3d(t[0], t[1], t[2]) * 1000.0;                               // m -> mm
    return pose;
  }

  test::ReferencePose global(const Glb& glb, std::size_t node, std::size_t frame) const {
    const test::ReferencePose mine = local(glb, node, frame);
    if (parent[node] == parent.size()) return mine;
    const test::ReferencePose up = global(glb, parent[node], frame);
    return {up.rotation * mine.rotation, up.rotation * mine.translation + up.translation};
  }
};

// float32 metres resolve 2^-24 of the 1.8 m of d_rthigh174: 1.1e-4 mm.
constexpr double float_mm = 2e-4;

TEST(Gltf, the_guide_example_at_frame_174_holds_the_printed_r_rthigh174_and_d_rthigh174) {
  const Trial trial = test::guide_trial_with_thigh_landmarks();
  const Glb glb(gltf_binary(segment_animation(trial, "guide"), AnimationStyle::segments));
  expect_valid_structure(glb);
  const NodeMotion motion(glb);
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();

  // The time accessor: frames (n - 1) * interval, 174 of them, 0 to 1.73 s.
  const double frames = printed.values("DOFRTH.frames", 1)[0];
  const double interval = printed.values("DOFRTH.interval_s", 1)[0];
  ASSERT_EQ(motion.times.size(), static_cast<std::size_t>(frames));
  for (std::size_t n = 0; n < motion.times.size(); ++n) {
    EXPECT_FLOAT_EQ(motion.times[n], static_cast<float>(static_cast<double>(n) * interval)) << "frame " << n + 1;
  }
  const nlohmann::json& time =
      glb.json["accessors"][glb.json["animations"][0]["samplers"][0]["input"].get<std::size_t>()];
  EXPECT_FLOAT_EQ(time["min"][0].get<float>(), 0.0f);
  EXPECT_FLOAT_EQ(time["max"][0].get<float>(), static_cast<float>((frames - 1) * interval));

  const std::size_t hip = glb.node("r_hip");
  const test::ReferencePose at174 = motion.global(glb, hip, 173);
  const Eigen::Matrix3d r = printed.matrix("R_rthigh174");
  const Eigen::Vector3d d = printed.vector("d_rthigh174");
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at174.rotation(i, k), r(i, k), printed.tolerance("R_rthigh174")) << i << k;
    EXPECT_NEAR(at174.translation[i], d[i], std::max(printed.tolerance("d_rthigh174"), float_mm)) << i;
  }
}

TEST(Gltf, the_guide_example_positions_are_eq1_landmarks_in_metres_with_their_exact_bounds) {
  const Trial trial = test::guide_trial_with_thigh_landmarks();
  const Glb glb(gltf_binary(segment_animation(trial, "guide"), AnimationStyle::segments));
  const nlohmann::json& hip = glb.json["nodes"][glb.node("r_hip")];
  ASSERT_TRUE(hip.contains("mesh"));
  const nlohmann::json& primitive = glb.json["meshes"][hip["mesh"].get<std::size_t>()]["primitives"][0];
  const std::size_t accessor = primitive["attributes"]["POSITION"];

  // The thigh is drawn as the hull of octahedra of radius 6 mm round its
  // landmarks in the reference posture (Eq. 1: R_URP A + d_URP), so its box
  // is theirs grown by 6 mm.
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();
  const test::ReferencePose urp = test::pgd_pose(printed.values("URPRTH", 6).data());
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
  for (const Eigen::Vector3d& landmark : test::guide_thigh_landmarks()) {
    low = low.cwiseMin(urp(landmark));
    high = high.cwiseMax(urp(landmark));
  }
  const std::vector<float> positions = glb.floats(accessor);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(glb.json["accessors"][accessor]["min"][k].get<double>(), (low[k] - 6.0) / 1000.0, 1e-6) << k;
    EXPECT_NEAR(glb.json["accessors"][accessor]["max"][k].get<double>(), (high[k] + 6.0) / 1000.0, 1e-6) << k;
    float data_low = INFINITY, data_high = -INFINITY;
    for (std::size_t i = static_cast<std::size_t>(k); i < positions.size(); i += 3) {
      data_low = std::min(data_low, positions[i]);
      data_high = std::max(data_high, positions[i]);
    }
    EXPECT_EQ(glb.json["accessors"][accessor]["min"][k].get<float>(), data_low) << "§5.1.1: min is the data's";
    EXPECT_EQ(glb.json["accessors"][accessor]["max"][k].get<float>(), data_high) << "§5.1.1: max is the data's";
  }
}

TEST(Gltf, every_joint_of_the_example_trial_composes_to_eq5_computed_from_the_pgd_numbers) {
  const Trial trial = example_trial();
  const Glb glb(gltf_binary(segment_animation(trial, "walking"), AnimationStyle::segments));
  expect_valid_structure(glb);
  EXPECT_NE(
      std::find(glb.json["scenes"][0]["nodes"].begin(), glb.json["scenes"][0]["nodes"].end(), glb.node("HumanoidRoot")),
      glb.json["scenes"][0]["nodes"].end());
  const NodeMotion motion(glb);
  double worst_mm = 0.0;
  double worst_degrees = 0.0;
  for (const auto& [joint, segment] : test::joint_segments()) {
    const std::size_t node = glb.node(joint);
    ASSERT_NE(find_dof(trial, segment), nullptr) << segment;
    ASSERT_EQ(motion.times.size(), find_dof(trial, segment)->frame_count());
    for (std::size_t n = 0; n < motion.times.size(); ++n) {
      const test::ReferencePose eq5 = test::trial_eq5_pose(trial, segment, n);
      const test::ReferencePose file = motion.global(glb, node, n);
      worst_mm = std::max(worst_mm, (file.translation - eq5.translation).norm());
      worst_degrees = std::max(worst_degrees, test::angle_degrees(file.rotation, eq5.rotation));
    }
  }
  EXPECT_LT(worst_mm, 0.01);  // float32 metres, composed down 4 joints
  EXPECT_LT(worst_degrees, 0.001);
}

TEST(Gltf, the_nodes_rest_trs_without_the_animation_compose_to_eq5_at_frame_1) {
  // What a viewer that does not play the animation shows (§5.25: the node's
  // own rotation and translation).
  const Trial trial = example_trial();
  const Glb glb(gltf_binary(segment_animation(trial, "walking"), AnimationStyle::segments));
  NodeMotion rest(glb);
  for (auto& values : rest.rotations) values.clear();
  for (auto& values : rest.translations) values.clear();
  for (const auto& [joint, segment] : test::joint_segments()) {
    const test::ReferencePose eq5 = test::trial_eq5_pose(trial, segment, 0);
    const test::ReferencePose file = rest.global(glb, glb.node(joint), 0);
    EXPECT_LT((file.translation - eq5.translation).norm(), 0.01) << joint;
    EXPECT_LT(test::angle_degrees(file.rotation, eq5.rotation), 0.001) << joint;
  }
}

TEST(Gltf, the_written_file_reads_in_pythons_json_and_struct_and_nothing_else_is_left) {
  const Animation animation = segment_animation(example_trial(), "walking");
  ScratchDirectory scratch;
  const std::filesystem::path folder = (scratch / "walking_seg.glb").parent_path();
  write_gltf_binary(animation, AnimationStyle::segments, scratch / "walking_seg.glb");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary file left";
  expect_valid_structure(Glb(read_file(scratch / "walking_seg.glb")));

  if (!test::python_has("json, struct")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 is not installed (Debian python3)");
  const std::string script = R"(import json, struct, sys
data = open(")" + (scratch / "walking_seg.glb").string() +
                             R"(", "rb").read()
magic, version, length = struct.unpack_from("<4sII", data, 0)
assert magic == b"glTF" and version == 2 and length == len(data), (magic, version, length)
json_length, json_type = struct.unpack_from("<II", data, 12)
assert json_type == 0x4E4F534A and json_length % 4 == 0
doc = json.loads(data[20:20 + json_length].decode("utf-8"))
bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
assert bin_type == 0x004E4942 and 28 + json_length + bin_length == len(data)
assert doc["asset"]["version"] == "2.0"
names = [n.get("name") for n in doc["nodes"]]
channels = doc["animations"][0]["channels"]
print(len(channels), ",".join(sorted(set(names[c["target"]["node"]] for c in channels))))
)";
  bool ok = false;
  const std::string out = test::run_python(folder, script, ok);
  ASSERT_TRUE(ok) << out;
  // Every joint that moves relative to its parent has a rotation and a translation channel.
  EXPECT_EQ(out, "14 HumanoidRoot,l_ankle,l_hip,l_knee,r_ankle,r_hip,r_knee\n");
}

}  // namespace
}  // namespace vakhum
