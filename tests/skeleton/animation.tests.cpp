#include "vakhum/skeleton/animation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>

#include "../test_support/rotation_checks.h"
#include "animation_test_support.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"
#include "vakhum/skeleton/gltf.h"
#include "vakhum/skeleton/hanim_vrml.h"
#include "vakhum/skeleton/segment_mesh.h"
#include "vakhum/skeleton/x3d.h"
#include "vakhum/surface/convex_hull.h"

namespace vakhum {
namespace {

using test::angle_between_degrees;

// The three numbers after `key` in `text` (a Viewpoint's position), NaN when absent.
Eigen::Vector3d numbers_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return Eigen::Vector3d::Constant(std::nan(""));
  std::istringstream in(text.substr(at + key.size(), 200));
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return in ? v : Eigen::Vector3d::Constant(std::nan(""));
}

std::size_t joint_index(const Animation& animation, std::string_view name) {
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    if (animation.joints[j].name == name) return j;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

double signed_volume(const TriMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return volume;
}

// Every directed edge once, and its reverse once: a closed, consistently oriented surface.
bool is_closed_and_oriented(const TriMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    if (count != 1) return false;
    const auto reverse = edges.find({edge.second, edge.first});
    if (reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

TEST(Animation, the_example_trial_gives_the_h_anim_lower_limb_hierarchy) {
  const Animation animation = segment_animation(example_trial(), "walking");
  EXPECT_EQ(animation.frames, 174u);
  EXPECT_DOUBLE_EQ(animation.interval, 0.01);
  EXPECT_NEAR(animation.duration(), 1.73, 1e-12);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"HumanoidRoot", ""},   {"sacroiliac", "HumanoidRoot"}, {"r_hip", "sacroiliac"}, {"r_knee", "r_hip"},
      {"r_ankle", "r_knee"},  {"l_hip", "sacroiliac"},        {"l_knee", "l_hip"},     {"l_ankle", "l_knee"}};
  ASSERT_EQ(animation.joints.size(), expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const AnimationJoint& joint = animation.joints[j];
    EXPECT_EQ(joint.name, expected[j].first);
    EXPECT_EQ(joint.parent == AnimationJoint::no_parent ? "" : animation.joints[joint.parent].name, expected[j].second);
  }
  EXPECT_EQ(animation.joints[joint_index(animation, "r_knee")].segment_name, "r_calf");
  EXPECT_EQ(animation.joints[joint_index(animation, "l_ankle")].segment_name, "l_hindfoot");
  EXPECT_TRUE(animation.joints[0].shapes.empty());
  EXPECT_TRUE(joint_moves(animation, 0));
  EXPECT_FALSE(joint_moves(animation, joint_index(animation, "sacroiliac")));  // the pelvis moves with the root
}

TEST(Animation, joint_centres_are_the_hip_knee_and_ankle_landmarks_in_the_reference_posture) {
  const Trial trial = example_trial();
  const Animation animation = segment_animation(trial, "walking");
  const auto at = [&](std::string_view segment, std::string_view name) {
    const LandmarkSet set = reference_posture(trial, segment, SegmentLandmarks::all);
    const auto it = std::find(set.names.begin(), set.names.end(), name);
    return Eigen::Vector3d(set.points.col(it - set.names.begin()));
  };
  EXPECT_LT((animation.joints[joint_index(animation, "r_hip")].center - at("RTH", "RFH")).norm(), 1e-12);
  EXPECT_LT((animation.joints[joint_index(animation, "l_knee")].center - (at("LTH", "LME") + at("LTH", "LLE")) / 2).norm(),
            1e-12);
  EXPECT_LT((animation.joints[joint_index(animation, "r_ankle")].center - (at("RSH", "RMM") + at("RSH", "RLM")) / 2).norm(),
            1e-12);
}

TEST(Animation, local_motions_composed_from_the_root_give_back_eq5_at_every_frame) {
  const Trial trial = example_trial();
  const Animation animation = segment_animation(trial, "walking");
  for (std::size_t n = 0; n < animation.frames; ++n) {
    std::vector<RigidTransform> global(animation.joints.size());
    for (std::size_t j = 0; j < animation.joints.size(); ++j) {
      const AnimationJoint& joint = animation.joints[j];
      const RigidTransform local = joint_local_motion(animation, j, n);
      global[j] = joint.parent == AnimationJoint::no_parent ? local : compose(global[joint.parent], local);
      const RigidTransform eq5 = segment_motion(trial, joint.segment_code, n);
      ASSERT_LT((global[j].translation - eq5.translation).norm(), 1e-9) << joint.name << " frame " << n + 1;
      ASSERT_LT(angle_between_degrees(global[j].rotation, eq5.rotation), 1e-9) << joint.name << " frame " << n + 1;
    }
  }
}

TEST(Animation, transform_fields_with_a_centre_give_the_same_motion) {
  const RigidTransform motion = rigid_transform_from_vector({0.3, -0.2, 0.5}, {10, 20, -30});
  const Eigen::Vector3d center(100, -50, 25);
  const TransformFields fields = transform_fields(motion, center);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(fields.rotation[3], fields.rotation.head<3>()).toRotationMatrix();
  const Eigen::Vector3d p(7, 8, 9);  // mm
  const Eigen::Vector3d c = center * metres_per_mm;
  const Eigen::Vector3d vrml = fields.translation + c + r * (p * metres_per_mm - c);  // T C R -C
  EXPECT_LT((vrml - motion(p) * metres_per_mm).norm(), 1e-15);
  EXPECT_EQ(transform_fields(RigidTransform{}, center).rotation, Eigen::Vector4d(0, 0, 1, 0));
}

TEST(Animation, a_missing_shank_hangs_the_ankle_from_the_hip) {
  const Animation animation = segment_animation(test::trial_without("RSH"), "walking");
  const AnimationJoint& ankle = animation.joints[joint_index(animation, "r_ankle")];
  EXPECT_EQ(animation.joints[ankle.parent].name, "r_hip");
  for (const AnimationJoint& joint : animation.joints) EXPECT_NE(joint.name, "r_knee");
}

TEST(MissingMotion, a_segment_without_its_dof_record_is_named_once_with_its_landmarks) {
  EXPECT_TRUE(segments_without_motion(example_trial()).empty());
  Trial trial = example_trial();
  std::erase_if(trial.records, [](const PgdRecord& record) {
    const auto* dof = std::get_if<DofRecord>(&record);
    return dof != nullptr && (dof->segment == "RSH" || dof->segment == "LFO");
  });
  const std::vector<MissingMotion> missing = segments_without_motion(trial);
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0].segment, "RSH");  // Eq. 6 order
  EXPECT_EQ(missing[1].segment, "LFO");
  EXPECT_TRUE(missing[0].has_urp);
  EXPECT_FALSE(missing[0].has_dof);
  EXPECT_GE(missing[0].landmarks.size(), 7u);
  const std::string text = describe_missing_motion(missing[0]);
  EXPECT_EQ(text.rfind("segment RSH (right shank) has no DOF record (its landmarks R", 0), 0u) << text;
  // Without its URP the segment cannot move either; a landmark names its segment too.
  const std::vector<MissingMotion> no_urp = segments_without_motion(test::trial_without("RSH"));
  ASSERT_EQ(no_urp.size(), 1u);
  EXPECT_FALSE(no_urp[0].has_urp || no_urp[0].has_dof);
  EXPECT_NE(describe_missing_motion(no_urp[0]).find("has no URP or DOF record"), std::string::npos);
}

TEST(MissingMotion, the_landmark_simulation_leaves_such_a_segment_out_and_lists_it) {
  Trial trial = example_trial();
  std::erase_if(trial.records, [](const PgdRecord& record) {
    const auto* urp = std::get_if<UrpRecord>(&record);
    return urp != nullptr && urp->segment == "RSH";  // DOF kept: was an error, now left out
  });
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "vakhum_missing_motion_test.csv";
  const SimulationSummary summary = write_landmark_trajectories_csv(trial, SegmentLandmarks::all, {}, csv);
  std::filesystem::remove(csv);
  ASSERT_EQ(summary.without_motion.size(), 1u);
  EXPECT_EQ(summary.without_motion[0].segment, "RSH");
  EXPECT_TRUE(std::find(summary.segments.begin(), summary.segments.end(), "RSH") == summary.segments.end());
  EXPECT_EQ(summary.segments.size(), 6u);
}

// The .glb's JSON chunk (glTF 2.0 §4.4: it follows the 12-byte header and its 8-byte chunk header).
nlohmann::json glb_json(const std::string& glb) {
  std::uint32_t length = 0;
  for (int k = 3; k >= 0; --k) length = length << 8 | static_cast<unsigned char>(glb[12 + static_cast<std::size_t>(k)]);
  return nlohmann::json::parse(glb.substr(20, length));
}

TEST(SceneView, the_side_view_sees_every_vertex_of_every_frame_from_the_right) {
  const Animation animation = segment_animation(example_trial(), "walking");
  const SideView view = side_view(animation);
  EXPECT_DOUBLE_EQ(view.field_of_view, std::numbers::pi / 4);
  const double limit = std::tan(view.field_of_view / 2);
  double widest = 0.0;
  std::size_t seen = 0;
  for (const AnimationJoint& joint : animation.joints) {
    for (const AnimationShape& shape : joint.shapes) {
      for (const RigidTransform& pose : joint.global) {
        for (const Eigen::Vector3d& reference : shape.mesh.vertices) {
          const Eigen::Vector3d d = pose(reference) - view.position;  // Eq. 4, then seen from the camera
          ASSERT_LT(d.z(), 0.0) << "behind the camera: the camera is on the right (+z) of everything";
          widest = std::max({widest, std::abs(d.x() / d.z()), std::abs(d.y() / d.z())});
          ++seen;
        }
      }
    }
  }
  EXPECT_GT(seen, 174u * 7u);
  EXPECT_LE(widest, limit) << "a vertex falls outside the field of view";
  EXPECT_GT(widest, 0.7 * limit) << "the motion fills the picture, not a corner of it";
  // The first frame alone would fit in a much narrower view: the camera frames the whole walk.
  EXPECT_GT(animation_bounds(animation).sizes().x(), 1000.0);
}

TEST(SceneView, the_ground_lies_under_every_frame_and_faces_up) {
  const Animation animation = segment_animation(example_trial(), "walking");
  const Eigen::AlignedBox3d box = animation_bounds(animation);
  const std::array<Eigen::Vector3d, 4> ground = ground_corners(animation);
  for (const Eigen::Vector3d& corner : ground) EXPECT_DOUBLE_EQ(corner.y(), box.min().y() - 1.0);
  EXPECT_GT((ground[1] - ground[0]).cross(ground[2] - ground[0]).y(), 0.0) << "counter-clockwise seen from above";
  EXPECT_LE(ground[0].x(), box.min().x() - 250.0);
  EXPECT_GE(ground[2].x(), box.max().x() + 250.0);
  EXPECT_LE(ground[0].z(), box.min().z() - 250.0);
  EXPECT_GE(ground[2].z(), box.max().z() + 250.0);
}

TEST(SceneView, every_writer_puts_the_side_camera_in_its_file_and_the_ground_when_asked) {
  const Animation animation = segment_animation(example_trial(), "walking");
  const Eigen::Vector3d eye = side_view(animation).position * metres_per_mm;
  // glTF: a perspective camera on a root node at the eye, looking along its -z (no rotation).
  for (const bool ground : {false, true}) {
    const nlohmann::json j = glb_json(gltf_binary(animation, AnimationStyle::segments, {.ground = ground}));
    ASSERT_EQ(j["cameras"].size(), 1u);
    EXPECT_EQ(j["cameras"][0]["type"], "perspective");
    EXPECT_NEAR(j["cameras"][0]["perspective"]["yfov"].get<double>(), std::numbers::pi / 4, 1e-6);
    std::size_t camera_node = 0, ground_node = 0, cameras = 0, grounds = 0;
    for (std::size_t n = 0; n < j["nodes"].size(); ++n) {
      if (j["nodes"][n].contains("camera")) {
        camera_node = n;
        ++cameras;
      }
      if (j["nodes"][n].value("name", "") == "ground") {
        ground_node = n;
        ++grounds;
      }
    }
    ASSERT_EQ(cameras, 1u);
    EXPECT_FALSE(j["nodes"][camera_node].contains("rotation"));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["nodes"][camera_node]["translation"][k].get<double>(), eye[k], 1e-6);
    const auto& roots = j["scenes"][0]["nodes"];
    EXPECT_NE(std::find(roots.begin(), roots.end(), camera_node), roots.end()) << "the camera is in the scene";
    EXPECT_EQ(grounds, ground ? 1u : 0u);
    if (ground) {
      EXPECT_NE(std::find(roots.begin(), roots.end(), ground_node), roots.end());
    }
  }
  // VRML and X3D: the Viewpoint at the eye, the ground Shape only when asked.
  for (const bool ground : {false, true}) {
    const std::string vrml = hanim_vrml_text(animation, AnimationStyle::segments, {.ground = ground});
    EXPECT_LT((numbers_after(vrml, "Viewpoint { description \"right side, the whole motion\" position ") - eye).norm(), 1e-7);
    EXPECT_NE(vrml.find(" orientation 0 0 1 0 fieldOfView 0.78539816 }"), std::string::npos);
    EXPECT_EQ(vrml.find("DEF vakhum_ground Shape") != std::string::npos, ground);
    std::string x3d = x3d_text(animation, AnimationStyle::segments, {.ground = ground});
    std::replace(x3d.begin(), x3d.end(), '"', ' ');
    EXPECT_LT((numbers_after(x3d, "<Viewpoint description= right side, the whole motion  position= ") - eye).norm(), 1e-7);
    EXPECT_EQ(x3d.find("<Shape DEF= vakhum_ground >") != std::string::npos, ground);
  }
}

TEST(Animation, without_a_pelvis_the_root_stands_still) {
  const Animation animation = segment_animation(test::trial_without("IPE"), "walking");
  EXPECT_EQ(animation.joints[0].name, "HumanoidRoot");
  EXPECT_FALSE(joint_moves(animation, 0));
  EXPECT_EQ(animation.joints[joint_index(animation, "r_hip")].parent, 0u);
}

TEST(Animation, a_bone_whose_segment_the_trial_lacks_is_refused_naming_both) {
  const Trial trial = test::trial_without("RSH");
  try {
    bone_animation(trial, "walking", {test::tetrahedron_bone("tibia_r", "RSH", {0, -600, 100})});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("tibia_r"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("RSH"), std::string::npos) << error.what();
  }
}

TEST(Animation, bones_are_carried_by_the_joint_of_their_segment_a_patella_by_its_thigh) {
  const Animation animation = bone_animation(example_trial(), "walking",
                                             {test::tetrahedron_bone("femur_r", "RTH", {0, -300, 100}),
                                              test::tetrahedron_bone("patella_r", "RTH", {50, -450, 100}),
                                              test::tetrahedron_bone("talus_l", "LFO", {0, -900, -100})});
  const AnimationJoint& hip = animation.joints[joint_index(animation, "r_hip")];
  ASSERT_EQ(hip.shapes.size(), 2u);
  EXPECT_EQ(hip.shapes[1].name, "patella_r");
  EXPECT_EQ(animation.joints[joint_index(animation, "l_ankle")].shapes.size(), 1u);
  EXPECT_TRUE(animation.joints[joint_index(animation, "r_knee")].shapes.empty());
}

TEST(Animation, dof_records_of_different_lengths_are_refused) {
  Trial trial = example_trial();
  for (PgdRecord& record : trial.records) {
    if (auto* dof = std::get_if<DofRecord>(&record); dof && dof->segment == "LFO") dof->rows.resize(6 * 100);
  }
  try {
    segment_animation(trial, "walking");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("LFO"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("100 frames"), std::string::npos) << error.what();
  }
}

TEST(Animation, a_trial_with_no_moving_segment_is_refused) {
  Trial trial = example_trial();
  std::erase_if(trial.records, [](const PgdRecord& r) { return std::holds_alternative<DofRecord>(r); });
  EXPECT_THROW(segment_animation(trial, "walking"), InputError);
}

TEST(SegmentMesh, every_segment_of_the_example_is_a_closed_outward_solid_round_its_landmarks) {
  const Trial trial = example_trial();
  for (const std::string_view code : segment_codes) {
    const LandmarkSet landmarks = reference_posture(trial, code, SegmentLandmarks::all);
    const TriMesh mesh = segment_mesh(landmarks, code);
    EXPECT_TRUE(is_closed_and_oriented(mesh)) << code;
    EXPECT_GT(signed_volume(mesh), 0.0) << code;
    // Each landmark is inside: on the inner side of every face.
    for (Eigen::Index i = 0; i < landmarks.points.cols(); ++i) {
      for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        const Eigen::Vector3d normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
        ASSERT_LT(normal.dot(Eigen::Vector3d(landmarks.points.col(i)) - a), 0.0) << code << " " << landmarks.names[i];
      }
    }
  }
}

TEST(SegmentMesh, one_landmark_still_gives_a_solid_and_none_is_refused) {
  LandmarkSet one{{"RFH"}, Eigen::Matrix3Xd::Zero(3, 1)};
  const TriMesh octahedron = segment_mesh(one, "RTH", 1.0);
  EXPECT_EQ(octahedron.vertices.size(), 6u);
  EXPECT_EQ(octahedron.triangles.size(), 8u);
  EXPECT_NEAR(signed_volume(octahedron), 4.0 / 3.0, 1e-12);
  EXPECT_THROW(segment_mesh(LandmarkSet{}, "RTH"), InputError);
}

TEST(ConvexHull, a_cube_with_inner_points_gives_its_8_corners_and_12_triangles) {
  std::vector<Eigen::Vector3d> points = {{0.5, 0.5, 0.5}, {0.2, 0.7, 0.1}};
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 1.0);  // on a face
  const TriMesh hull = convex_hull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(hull), 1.0, 1e-12);
  EXPECT_TRUE(is_closed_and_oriented(hull));
}

TEST(ConvexHull, flat_or_too_few_points_are_refused) {
  EXPECT_THROW(convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), InputError);
  EXPECT_THROW(convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), InputError);
  EXPECT_THROW(convex_hull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}), InputError);
}

}  // namespace
}  // namespace vakhum
