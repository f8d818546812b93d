// The X3D file against XML itself (Python's xml.etree must read it, every
// ROUTE and USE must name a DEF) and against values computed here, never
// against the library's other writers: each joint's motion, rebuilt from its
// interpolators and centre as X3D defines a Transform (ISO/IEC 19775-1
// §10.4.4: P' = T C R -C P), must be Eq. 5 computed in the test from the
// PGD numbers (tests/test_support/reference_kinematics.h), and at frame 174
// of the guide's example the printed R_rthigh174 and d_rthigh174
// (tests/data); the thigh's coordinates must have the box of its Eq. 1
// landmarks.
#include "vakhum/skeleton/x3d.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/guide_data.h"
#include "../test_support/reference_kinematics.h"
#include "../test_support/skip.h"
#include "animation_test_support.h"
#include "guide_animation.h"

namespace vakhum {
namespace {

// Reads the X3D with xml.etree (a parse error fails the check), checks that
// every ROUTE and USE names a DEF given before it, and prints what the tests
// compare as JSON: joints (name, parent, centre, rest rotation and
// translation, coordinates and coordIndex of their shapes), interpolators
// (key, keyValue), ROUTEs, the TimeSensor's cycleInterval.
const char* const x3d_reader = R"(import json, sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
def numbers(text):
    return [float(v) for v in (text or "").replace(",", " ").split()]
assert root.tag == "X3D", root.tag
out = {"profile": root.get("profile"), "version": root.get("version"),
       "components": [c.get("name") for c in root.iter("component")],
       "joints": {}, "interpolators": {}, "routes": [], "cycleInterval": None}
defs = set()
problems = []
def walk(node, joint):
    if node.get("USE") is not None and node.get("USE") not in defs:
        problems.append("USE of an undefined " + node.get("USE"))
    if node.get("DEF") is not None:
        defs.add(node.get("DEF"))
    if node.tag == "HAnimJoint" and node.get("DEF") is not None:
        out["joints"][node.get("name")] = {"parent": joint, "center": numbers(node.get("center")),
            "rotation": numbers(node.get("rotation") or "0 0 1 0"),
            "translation": numbers(node.get("translation") or "0 0 0"), "points": [], "coordIndex": []}
        joint = node.get("name")
    if node.tag == "Coordinate" and joint is not None:
        out["joints"][joint]["points"] += numbers(node.get("point"))
    if node.tag == "IndexedFaceSet" and joint is not None:
        out["joints"][joint]["coordIndex"] += [int(v) for v in numbers(node.get("coordIndex"))]
    if node.tag in ("OrientationInterpolator", "PositionInterpolator"):
        out["interpolators"][node.get("DEF")] = {"key": numbers(node.get("key")), "keyValue": numbers(node.get("keyValue"))}
    if node.tag == "TimeSensor":
        out["cycleInterval"] = float(node.get("cycleInterval"))
    if node.tag == "ROUTE":
        for end in ("fromNode", "toNode"):
            if node.get(end) not in defs:
                problems.append("ROUTE " + end + " " + str(node.get(end)) + " is not DEF'd before it")
        out["routes"].append([node.get("fromNode"), node.get("fromField"), node.get("toNode"), node.get("toField")])
    for child in node:
        walk(child, joint)
walk(root, None)
if problems:
    sys.exit("\n".join(problems))
print(json.dumps(out))
)";

// The file as the Python reader sees it; an empty object (and a failure or
// a skip) when it cannot be read.
nlohmann::json read_with_python(const std::string& x3d) {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.write("animation.x3d", x3d);
  std::string script = x3d_reader;
  script.replace(script.find("sys.argv[1]"), 11, "r\"" + file.string() + "\"");
  bool ok = false;
  const std::string out = test::run_python(file.parent_path(), script, ok);
  if (!ok) {
    ADD_FAILURE() << "Python could not read the X3D file: " << out;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(out);
}

bool python_reads_xml() { return test::python_has("xml.etree.ElementTree, json"); }

// X3D SFRotation (axis x y z, angle rad) as a matrix.
Eigen::Matrix3d axis_angle(const double* r) {
  const Eigen::Vector3d axis(r[0], r[1], r[2]);
  if (axis.norm() == 0.0 || r[3] == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(r[3], axis.normalized()).toRotationMatrix();
}

// The motion of each joint at each frame, rebuilt from the file: the local
// Transform p -> t + c + R (p - c) (metres), composed down the joint tree.
struct JointMotion {
  const nlohmann::json& file;

  test::ReferencePose local(const std::string& joint, std::size_t frame) const {
    const nlohmann::json& j = file["joints"][joint];
    std::vector<double> r = j["rotation"], t = j["translation"];
    const auto rotation = file["interpolators"].find(joint + "_rotation");
    const auto translation = file["interpolators"].find(joint + "_translation");
    if (rotation != file["interpolators"].end()) {
      const std::vector<double> values = (*rotation)["keyValue"];
      r.assign(values.begin() + static_cast<std::ptrdiff_t>(4 * frame),
               values.begin() + static_cast<std::ptrdiff_t>(4 * frame + 4));
    }
    if (translation != file["interpolators"].end()) {
      const std::vector<double> values = (*translation)["keyValue"];
      t.assign(values.begin() + static_cast<std::ptrdiff_t>(3 * frame),
               values.begin() + static_cast<std::ptrdiff_t>(3 * frame + 3));
    }
    const std::vector<double> c = j["center"];
    const Eigen::Vector3d centre(c[0], c[1], c[2]);
    test::ReferencePose pose;
    pose.rotation = axis_angle(r.data());
    pose.translation = (Eigen::Vector3d(t[0], t[1], t[2]) + centre - pose.rotation * centre) * 1000.0;  // mm
    return pose;
  }

  test::ReferencePose global(const std::string& joint, std::size_t frame) const {
    const test::ReferencePose mine = local(joint, frame);
    const nlohmann::json& parent = file["joints"][joint]["parent"];
    if (parent.is_null()) return mine;
    const test::ReferencePose up = global(parent.get<std::string>(), frame);
    return {up.rotation * mine.rotation, up.rotation * mine.translation + up.translation};
  }
};

// The file rounds metres, axes and angles to 8 decimals: 5e-9 m per number,
// about 3e-5 mm once the rotation has acted on a 0.5 m centre.
constexpr double x3d_mm = 1e-4;

TEST(X3d, the_guide_example_at_frame_174_holds_the_printed_r_rthigh174_and_d_rthigh174) {
  if (!python_reads_xml()) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 is not installed (Debian python3)");
  const nlohmann::json file = read_with_python(
      x3d_text(segment_animation(test::guide_trial_with_thigh_landmarks(), "guide"), AnimationStyle::segments));
  ASSERT_TRUE(file.contains("joints"));
  EXPECT_EQ(file["profile"], "Immersive");
  EXPECT_EQ(file["version"], "3.3");
  EXPECT_NE(std::find(file["components"].begin(), file["components"].end(), "H-Anim"), file["components"].end());
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();
  const double frames = printed.values("DOFRTH.frames", 1)[0];
  const double interval = printed.values("DOFRTH.interval_s", 1)[0];
  EXPECT_NEAR(file["cycleInterval"].get<double>(), (frames - 1) * interval, 1e-9);

  // The clock drives the hip's interpolators, which drive the hip.
  const auto has_route = [&](const std::vector<std::string>& route) {
    return std::find(file["routes"].begin(), file["routes"].end(), nlohmann::json(route)) != file["routes"].end();
  };
  EXPECT_TRUE(has_route({"hanim_clock", "fraction_changed", "r_hip_rotation", "set_fraction"}));
  EXPECT_TRUE(has_route({"r_hip_rotation", "value_changed", "hanim_r_hip", "set_rotation"}));
  EXPECT_TRUE(has_route({"r_hip_translation", "value_changed", "hanim_r_hip", "set_translation"}));
  const std::vector<double> keys = file["interpolators"]["r_hip_rotation"]["key"];
  ASSERT_EQ(keys.size(), static_cast<std::size_t>(frames));
  EXPECT_EQ(keys.front(), 0.0);
  EXPECT_EQ(keys.back(), 1.0);

  const test::ReferencePose at174 = JointMotion{file}.global("r_hip", 173);
  const Eigen::Matrix3d r = printed.matrix("R_rthigh174");
  const Eigen::Vector3d d = printed.vector("d_rthigh174");
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at174.rotation(i, k), r(i, k), printed.tolerance("R_rthigh174")) << i << k;
    EXPECT_NEAR(at174.translation[i], d[i], std::max(printed.tolerance("d_rthigh174"), x3d_mm)) << i;
  }

  // The thigh: the hull of octahedra of radius 6 mm round its landmarks in
  // the reference posture (Eq. 1), so its box is theirs grown by 6 mm; faces
  // are triangles closed by -1 with indices into the coordinates.
  const test::ReferencePose urp = test::pgd_pose(printed.values("URPRTH", 6).data());
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
  for (const Eigen::Vector3d& landmark : test::guide_thigh_landmarks()) {
    low = low.cwiseMin(urp(landmark));
    high = high.cwiseMax(urp(landmark));
  }
  const std::vector<double> points = file["joints"]["r_hip"]["points"];
  ASSERT_FALSE(points.empty());
  ASSERT_EQ(points.size() % 3, 0u);
  for (int k = 0; k < 3; ++k) {
    double file_low = INFINITY, file_high = -INFINITY;
    for (std::size_t i = static_cast<std::size_t>(k); i < points.size(); i += 3) {
      file_low = std::min(file_low, points[i]);
      file_high = std::max(file_high, points[i]);
    }
    EXPECT_NEAR(file_low, (low[k] - 6.0) / 1000.0, 1e-7) << k;
    EXPECT_NEAR(file_high, (high[k] + 6.0) / 1000.0, 1e-7) << k;
  }
  const std::vector<int> faces = file["joints"]["r_hip"]["coordIndex"];
  ASSERT_EQ(faces.size() % 4, 0u);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (i % 4 == 3) {
      EXPECT_EQ(faces[i], -1) << i;
    } else {
      EXPECT_TRUE(faces[i] >= 0 && static_cast<std::size_t>(faces[i]) < points.size() / 3) << i;
    }
  }
}

TEST(X3d, every_joint_of_the_example_trial_composes_to_eq5_computed_from_the_pgd_numbers) {
  if (!python_reads_xml()) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 is not installed (Debian python3)");
  const Trial trial = example_trial();
  const nlohmann::json file = read_with_python(x3d_text(segment_animation(trial, "walking"), AnimationStyle::segments));
  ASSERT_TRUE(file.contains("joints"));
  EXPECT_EQ(file["joints"].size(), test::joint_segments().size());
  EXPECT_TRUE(file["joints"]["HumanoidRoot"]["parent"].is_null());
  EXPECT_EQ(file["joints"]["r_knee"]["parent"], "r_hip");
  EXPECT_EQ(file["joints"]["l_ankle"]["parent"], "l_knee");
  const JointMotion motion{file};
  double worst_mm = 0.0;
  double worst_degrees = 0.0;
  for (const auto& [joint, segment] : test::joint_segments()) {
    ASSERT_TRUE(file["joints"].contains(joint)) << joint;
    ASSERT_NE(find_dof(trial, segment), nullptr) << segment;
    for (std::size_t n = 0; n < find_dof(trial, segment)->frame_count(); ++n) {
      const test::ReferencePose eq5 = test::trial_eq5_pose(trial, segment, n);
      const test::ReferencePose x3d = motion.global(joint, n);
      worst_mm = std::max(worst_mm, (x3d.translation - eq5.translation).norm());
      worst_degrees = std::max(worst_degrees, test::angle_degrees(x3d.rotation, eq5.rotation));
    }
  }
  std::printf("  X3D vs Eq. 5: %.2e mm, %.2e degrees\n", worst_mm, worst_degrees);
  EXPECT_LT(worst_mm, 4 * x3d_mm);  // 4 joints composed
  EXPECT_LT(worst_degrees, 1e-5);
}

TEST(X3d, the_joints_rest_fields_without_the_interpolators_compose_to_eq5_at_frame_1) {
  // What a viewer shows before the clock runs: each HAnimJoint's own
  // rotation and translation fields.
  if (!python_reads_xml()) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 is not installed (Debian python3)");
  const Trial trial = example_trial();
  nlohmann::json file = read_with_python(x3d_text(segment_animation(trial, "walking"), AnimationStyle::segments));
  ASSERT_TRUE(file.contains("joints"));
  file["interpolators"] = nlohmann::json::object();
  const JointMotion rest{file};
  for (const auto& [joint, segment] : test::joint_segments()) {
    const test::ReferencePose eq5 = test::trial_eq5_pose(trial, segment, 0);
    const test::ReferencePose x3d = rest.global(joint, 0);
    EXPECT_LT((x3d.translation - eq5.translation).norm(), 4 * x3d_mm) << joint;
    EXPECT_LT(test::angle_degrees(x3d.rotation, eq5.rotation), 1e-5) << joint;
  }
}

}  // namespace
}  // namespace vakhum
