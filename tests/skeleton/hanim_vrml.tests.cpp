#include "vakhum/skeleton/hanim_vrml.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

#include "../../src/surface/vrml_scene.h"
#include "../test_support/scratch.h"
#include "../test_support/rotation_checks.h"
#include "animation_test_support.h"
#include "vakhum/io/input_file.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/surface/vrml.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::angle_between_degrees;

// A Joint as the file gives it: a VRML Transform with a centre (§6.52).
struct WrittenJoint {
  const VrmlNode* node = nullptr;
  std::string parent;
};

void collect_joints(const VrmlNode& node, const std::string& parent, std::map<std::string, WrittenJoint>& joints) {
  std::string name = parent;
  if (node.type == "Joint") {
    name = node.field("name")->strings.at(0);
    joints[name] = {&node, parent};
  }
  for (const VrmlField& field : node.fields) {
    if (field.name != "children" && field.name != "humanoidBody") continue;
    for (const VrmlNodePtr& child : field.nodes) collect_joints(*child, name, joints);
  }
}

Eigen::Vector3d vec3(const VrmlField* field, std::size_t index = 0) {
  return {field->numbers.at(3 * index), field->numbers.at(3 * index + 1), field->numbers.at(3 * index + 2)};
}

// T C R -C as a rigid transform, metres.
RigidTransform joint_transform(const Eigen::Vector4d& rotation, const Eigen::Vector3d& translation,
                               const Eigen::Vector3d& center) {
  RigidTransform m;
  m.rotation = Eigen::AngleAxisd(rotation[3], rotation.head<3>().normalized()).toRotationMatrix();
  m.translation = translation + center - m.rotation * center;
  return m;
}

class WrittenExample : public ::testing::Test {
 protected:
  void SetUp() override {
    write_hanim_vrml(animation, AnimationStyle::segments, path);
    text = read_file(path);
    roots = parse_vrml_scene(text, path.string());
    for (const VrmlNodePtr& root : roots) {
      if (!root->def_name.empty()) by_def[std::string(root->def_name)] = root.get();
      if (root->type == "Humanoid") collect_joints(*root, "", joints);
    }
  }

  Trial trial = example_trial();
  Animation animation = segment_animation(trial, "vakhum_example-walking");
  ScratchDirectory scratch;
  std::filesystem::path path = scratch / "walking_seg.wrl";
  std::string text;
  std::vector<VrmlNodePtr> roots;
  std::map<std::string, const VrmlNode*> by_def;
  std::map<std::string, WrittenJoint> joints;
};

TEST_F(WrittenExample, poses_re_extracted_from_the_interpolators_match_eq5_at_every_frame) {
  ASSERT_EQ(joints.size(), animation.joints.size());
  const VrmlNode* clock = by_def.at("hanim_clock");
  EXPECT_NEAR(clock->field("cycleInterval")->numbers.at(0), 1.73, 1e-12);
  EXPECT_EQ(clock->field("loop")->words.at(0), "TRUE");
  double worst_mm = 0.0;
  double worst_degrees = 0.0;
  for (std::size_t n = 0; n < animation.frames; ++n) {
    std::map<std::string, RigidTransform> global;  // metres
    for (const AnimationJoint& a : animation.joints) {  // parents first
      const WrittenJoint& joint = joints.at(a.name);
      const Eigen::Vector3d center = vec3(joint.node->field("center"));
      RigidTransform local;  // a Joint without interpolators keeps its fields' values (here: none)
      if (by_def.count(a.name + "_rotation") != 0) {
        const VrmlNode* rotation = by_def.at(a.name + "_rotation");
        const VrmlNode* translation = by_def.at(a.name + "_translation");
        ASSERT_EQ(rotation->field("key")->numbers.size(), animation.frames);
        EXPECT_NEAR(rotation->field("key")->numbers[n], static_cast<double>(n) / 173.0, 1e-8);
        const std::vector<double>& r = rotation->field("keyValue")->numbers;
        local = joint_transform({r.at(4 * n), r.at(4 * n + 1), r.at(4 * n + 2), r.at(4 * n + 3)},
                                vec3(translation->field("keyValue"), n), center);
        ASSERT_NE(text.find("ROUTE " + a.name + "_rotation.value_changed TO hanim_" + a.name + ".set_rotation"),
                  std::string::npos);
        ASSERT_NE(text.find("ROUTE hanim_clock.fraction_changed TO " + a.name + "_translation.set_fraction"),
                  std::string::npos);
      } else {
        EXPECT_EQ(joint.node->field("rotation"), nullptr) << a.name;
      }
      global[a.name] = joint.parent.empty() ? local : compose(global.at(joint.parent), local);
      const RigidTransform eq5 = segment_motion(trial, a.segment_code, n);
      worst_mm = std::max(worst_mm, (global[a.name].translation / metres_per_mm - eq5.translation).norm());
      worst_degrees = std::max(worst_degrees, angle_between_degrees(global[a.name].rotation, eq5.rotation));
    }
  }
  EXPECT_LT(worst_mm, 0.01);
  EXPECT_LT(worst_degrees, 0.01);
}

TEST_F(WrittenExample, is_standalone_with_the_four_h_anim_protos) {
  for (const char* proto : {"PROTO Humanoid [", "PROTO Joint [", "PROTO Segment [", "PROTO Site ["}) {
    EXPECT_NE(text.find(proto), std::string::npos) << proto;
  }
  EXPECT_EQ(text.find("EXTERNPROTO"), std::string::npos);
  EXPECT_EQ(text.find("Inline"), std::string::npos);
  const VrmlNode* humanoid = by_def.at("hanim_humanoid");
  EXPECT_EQ(humanoid->field("version")->strings.at(0), "1.1");
  EXPECT_EQ(humanoid->field("joints")->nodes.size(), 8u);
  EXPECT_EQ(humanoid->field("segments")->nodes.size(), 7u);
  EXPECT_GT(humanoid->field("sites")->nodes.size(), 50u);  // every CAL landmark
  EXPECT_EQ(joints.at("r_knee").parent, "r_hip");
  EXPECT_EQ(joints.at("sacroiliac").parent, "HumanoidRoot");
}

TEST_F(WrittenExample, read_vrml_reads_back_every_shape_at_frame_1) {
  const TriMesh read = read_vrml(path);
  // The writer's order: joints depth first, each joint's shapes.
  std::vector<Eigen::Vector3d> expected;
  std::size_t triangles = 0;
  const std::function<void(std::size_t)> visit = [&](std::size_t j) {
    for (const AnimationShape& shape : animation.joints[j].shapes) {
      for (const Eigen::Vector3d& p : shape.mesh.vertices) expected.push_back(animation.joints[j].global[0](p) * metres_per_mm);
      triangles += shape.mesh.triangles.size();
    }
    for (std::size_t c = j + 1; c < animation.joints.size(); ++c) {
      if (animation.joints[c].parent == j) visit(c);
    }
  };
  visit(0);
  ASSERT_EQ(read.vertices.size(), expected.size());
  EXPECT_EQ(read.triangles.size(), triangles);
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) worst = std::max(worst, (read.vertices[i] - expected[i]).norm());
  EXPECT_LT(worst, 1e-6);  // 1e-3 mm
}

TEST(HanimVrml, a_bone_animation_reads_back_with_every_bone) {
  const Animation animation = bone_animation(example_trial(), "walking",
                                             {test::tetrahedron_bone("femur_r", "RTH", {0, -300, 100}),
                                              test::tetrahedron_bone("tibia_l", "LSH", {0, -700, -100})});
  ScratchDirectory scratch;
  write_hanim_vrml(animation, AnimationStyle::bones, scratch / "walking_bon.wrl");
  const TriMesh read = read_vrml(scratch / "walking_bon.wrl");
  EXPECT_EQ(read.vertices.size(), 8u);
  EXPECT_EQ(read.triangles.size(), 8u);
  EXPECT_NE(read_file(scratch / "walking_bon.wrl").find("# femur_r"), std::string::npos);
}

TEST(HanimVrml, a_bad_mesh_writes_nothing) {
  Animation animation = segment_animation(example_trial(), "walking");
  animation.joints[1].shapes[0].mesh.triangles.push_back({{0, 1, 100000}});
  ScratchDirectory scratch;
  EXPECT_THROW(write_hanim_vrml(animation, AnimationStyle::segments, scratch / "bad.wrl"), InputError);
  EXPECT_FALSE(std::filesystem::exists(scratch / "bad.wrl"));
}

}  // namespace
}  // namespace vakhum
