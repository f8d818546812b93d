#include "vakhum/skeleton/gltf.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <nlohmann/json.hpp>

#include "../surface/scratch_directory.h"
#include "animation_test_support.h"
#include "vakhum/io/input_file.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

using testing::angle_between_degrees;

std::uint32_t u32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = value << 8 | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(k)]);
  return value;
}

// A .glb split into its JSON document and binary chunk.
struct Glb {
  nlohmann::json json;
  std::string bin;

  explicit Glb(const std::string& bytes) {
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(u32(bytes, 4), 2u);
    EXPECT_EQ(u32(bytes, 8), bytes.size());
    const std::uint32_t json_length = u32(bytes, 12);
    EXPECT_EQ(bytes.substr(16, 4), "JSON");
    EXPECT_EQ(json_length % 4, 0u);
    json = nlohmann::json::parse(bytes.substr(20, json_length));
    const std::size_t bin_header = 20 + json_length;
    EXPECT_EQ(bytes.substr(bin_header + 4, 4), std::string("BIN\0", 4));
    bin = bytes.substr(bin_header + 8, u32(bytes, bin_header));
  }

  std::vector<float> floats(std::size_t accessor) const {
    const nlohmann::json& a = json["accessors"][accessor];
    const nlohmann::json& view = json["bufferViews"][a["bufferView"].get<std::size_t>()];
    EXPECT_EQ(a["componentType"], 5126);
    std::vector<float> values(view["byteLength"].get<std::size_t>() / 4);
    std::memcpy(values.data(), bin.data() + view["byteOffset"].get<std::size_t>(), values.size() * 4);
    return values;
  }
};

TEST(Gltf, node_animation_of_the_example_composes_to_eq5_at_every_frame) {
  const Trial trial = example_trial();
  const Animation animation = segment_animation(trial, "walking");
  const Glb glb(gltf_binary(animation, AnimationStyle::segments));
  const nlohmann::json& nodes = glb.json["nodes"];
  ASSERT_EQ(nodes.size(), animation.joints.size());
  EXPECT_EQ(glb.json["scenes"][0]["nodes"], nlohmann::json::array({0}));

  // Each node's rotation (xyzw) and translation at each frame, from its channels.
  std::vector<std::vector<float>> rotations(nodes.size());
  std::vector<std::vector<float>> translations(nodes.size());
  const nlohmann::json& gltf_animation = glb.json["animations"][0];
  for (const nlohmann::json& channel : gltf_animation["channels"]) {
    const nlohmann::json& sampler = gltf_animation["samplers"][channel["sampler"].get<std::size_t>()];
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    const std::vector<float> times = glb.floats(sampler["input"]);
    ASSERT_EQ(times.size(), 174u);
    EXPECT_FLOAT_EQ(times[173], 1.73f);
    const std::size_t node = channel["target"]["node"];
    (channel["target"]["path"] == "rotation" ? rotations : translations)[node] = glb.floats(sampler["output"]);
  }
  std::vector<std::size_t> parent(nodes.size(), AnimationJoint::no_parent);
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    EXPECT_EQ(nodes[j]["name"], animation.joints[j].name);
    if (nodes[j].contains("children")) {
      for (const std::size_t c : nodes[j]["children"]) parent[c] = j;
    }
  }
  double worst_mm = 0.0;
  double worst_degrees = 0.0;
  for (std::size_t n = 0; n < animation.frames; ++n) {
    std::vector<RigidTransform> global(nodes.size());
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      RigidTransform local;
      if (!rotations[j].empty()) {
        const float* q = &rotations[j][4 * n];
        local.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
        local.translation = Eigen::Vector3d(translations[j][3 * n], translations[j][3 * n + 1], translations[j][3 * n + 2]);
      }
      global[j] = parent[j] == AnimationJoint::no_parent ? local : compose(global[parent[j]], local);
      const RigidTransform eq5 = segment_motion(trial, animation.joints[j].segment_code, n);
      worst_mm = std::max(worst_mm, (global[j].translation / metres_per_mm - eq5.translation).norm());
      worst_degrees = std::max(worst_degrees, angle_between_degrees(global[j].rotation, eq5.rotation));
    }
  }
  EXPECT_LT(worst_mm, 0.01);
  EXPECT_LT(worst_degrees, 0.01);
}

TEST(Gltf, positions_are_metres_with_exact_bounds_and_indices_fit) {
  const Animation animation = segment_animation(example_trial(), "walking");
  const Glb glb(gltf_binary(animation, AnimationStyle::segments));
  const nlohmann::json& primitive = glb.json["meshes"][0]["primitives"][0];
  const std::size_t accessor = primitive["attributes"]["POSITION"];
  const std::vector<float> positions = glb.floats(accessor);
  const TriMesh& pelvis = animation.joints[1].shapes[0].mesh;
  ASSERT_EQ(positions.size(), 3 * pelvis.vertices.size());
  EXPECT_FLOAT_EQ(positions[0], static_cast<float>(pelvis.vertices[0].x() * 0.001));
  for (int k = 0; k < 3; ++k) {
    float low = positions[static_cast<std::size_t>(k)];
    float high = low;
    for (std::size_t i = static_cast<std::size_t>(k); i < positions.size(); i += 3) {
      low = std::min(low, positions[i]);
      high = std::max(high, positions[i]);
    }
    EXPECT_EQ(glb.json["accessors"][accessor]["min"][k].get<float>(), low);
    EXPECT_EQ(glb.json["accessors"][accessor]["max"][k].get<float>(), high);
  }
  EXPECT_EQ(glb.json["accessors"][primitive["indices"].get<std::size_t>()]["count"], 3 * pelvis.triangles.size());
  EXPECT_EQ(glb.json["buffers"][0]["byteLength"], glb.bin.size());
}

TEST(Gltf, write_is_atomic_and_matches_the_bytes) {
  const Animation animation = segment_animation(example_trial(), "walking");
  ScratchDirectory scratch;
  write_gltf_binary(animation, AnimationStyle::segments, scratch / "walking_seg.glb");
  EXPECT_EQ(read_file(scratch / "walking_seg.glb"), gltf_binary(animation, AnimationStyle::segments));
}

}  // namespace
}  // namespace vakhum
