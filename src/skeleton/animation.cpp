// The animated humanoid of a trial (guide §6.2-6.4): joint hierarchy,
// joint centres from the reference posture (Eq. 1), poses from Eq. 5.
#include "vakhum/skeleton/animation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/skeleton/segment_mesh.h"

namespace vakhum {
namespace {

struct JointSpec {
  const char* name;
  const char* parent;
  const char* segment_code;
  const char* segment_name;
};

// The H-Anim 1.1 joints of the lower limb, parents first.
constexpr JointSpec joint_specs[] = {
    {"HumanoidRoot", "", "IPE", ""},          {"sacroiliac", "HumanoidRoot", "IPE", "pelvis"},
    {"r_hip", "sacroiliac", "RTH", "r_thigh"}, {"r_knee", "r_hip", "RSH", "r_calf"},
    {"r_ankle", "r_knee", "RFO", "r_hindfoot"}, {"l_hip", "sacroiliac", "LTH", "l_thigh"},
    {"l_knee", "l_hip", "LSH", "l_calf"},      {"l_ankle", "l_knee", "LFO", "l_hindfoot"},
};

bool has_motion(const Trial& trial, std::string_view segment) {
  return find_urp(trial, segment) != nullptr && find_dof(trial, segment) != nullptr;
}

std::optional<Eigen::Vector3d> landmark(const LandmarkSet& set, std::string_view name) {
  const auto it = std::find(set.names.begin(), set.names.end(), name);
  if (it == set.names.end()) return std::nullopt;
  return set.points.col(it - set.names.begin());
}

LandmarkSet reference_landmarks(const Trial& trial, std::string_view segment) {
  return reference_posture(trial, segment, SegmentLandmarks::all);
}

// The joint centre rules of animation.h.
Eigen::Vector3d joint_center(const Trial& trial, std::string_view joint, std::string_view segment) {
  const std::string side(1, segment[0]);
  const auto midpoint = [](const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b) {
    return a && b ? std::optional<Eigen::Vector3d>((*a + *b) / 2.0) : std::nullopt;
  };
  std::optional<Eigen::Vector3d> center;
  if (joint == "HumanoidRoot" || joint == "sacroiliac") {
    const LandmarkSet pelvis = reference_landmarks(trial, "IPE");
    if (pelvis.points.cols() > 0) center = pelvis.points.rowwise().mean();
  } else if (joint.ends_with("_hip")) {
    center = landmark(reference_landmarks(trial, segment), side + "FH");
    if (!center && has_motion(trial, "IPE")) center = landmark(reference_landmarks(trial, "IPE"), side + "AC");
  } else if (joint.ends_with("_knee") && has_motion(trial, side + "TH")) {
    const LandmarkSet thigh = reference_landmarks(trial, side + "TH");
    center = midpoint(landmark(thigh, side + "ME"), landmark(thigh, side + "LE"));
  } else if (joint.ends_with("_ankle") && has_motion(trial, side + "SH")) {
    const LandmarkSet shank = reference_landmarks(trial, side + "SH");
    center = midpoint(landmark(shank, side + "MM"), landmark(shank, side + "LM"));
  }
  return center ? *center : reference_pose(trial, segment).translation;
}

// Frame count and interval shared by every DOF record of the joints.
void check_frames(const Trial& trial, Animation& animation) {
  for (const JointSpec& spec : joint_specs) {
    const DofRecord* dof = has_motion(trial, spec.segment_code) ? find_dof(trial, spec.segment_code) : nullptr;
    if (dof == nullptr) continue;
    if (animation.frames == 0) {
      animation.frames = dof->frame_count();
      animation.interval = dof->interval;
      continue;
    }
    if (dof->frame_count() != animation.frames || dof->interval != animation.interval) {
      throw InputError("segment " + std::string(spec.segment_code) + ": DOF record has " +
                       std::to_string(dof->frame_count()) + " frames every " + std::to_string(dof->interval) +
                       " s, expected the " + std::to_string(animation.frames) + " frames every " +
                       std::to_string(animation.interval) + " s of the other segments");
    }
  }
  if (animation.frames == 0) {
    throw InputError("the trial has no segment with both a URP and a DOF record (IPE RTH RSH RFO LTH LSH LFO)");
  }
  if (!(animation.interval > 0.0)) {
    throw InputError("the DOF records' sampling interval is " + std::to_string(animation.interval) +
                     " s, expected a positive number");
  }
}

Animation skeleton(const Trial& trial, std::string name) {
  Animation animation;
  animation.name = std::move(name);
  check_frames(trial, animation);
  for (const JointSpec& spec : joint_specs) {
    const bool moving = has_motion(trial, spec.segment_code);
    const bool root = std::string_view(spec.name) == "HumanoidRoot";
    if (!moving && !root) continue;
    AnimationJoint joint;
    joint.name = spec.name;
    joint.segment_name = spec.segment_name;
    // The nearest kept ancestor.
    for (std::string_view parent = spec.parent; !parent.empty();) {
      const auto kept = std::find_if(animation.joints.begin(), animation.joints.end(),
                                     [&](const AnimationJoint& j) { return j.name == parent; });
      if (kept != animation.joints.end()) {
        joint.parent = static_cast<std::size_t>(kept - animation.joints.begin());
        break;
      }
      parent = std::find_if(std::begin(joint_specs), std::end(joint_specs),
                            [&](const JointSpec& s) { return s.name == parent; })->parent;
    }
    if (moving) {
      joint.segment_code = spec.segment_code;
      joint.center = joint_center(trial, spec.name, spec.segment_code);
      joint.global = segment_motions(trial, spec.segment_code);
      if (!joint.segment_name.empty()) joint.sites = reference_landmarks(trial, spec.segment_code);
    } else {
      joint.global.assign(animation.frames, RigidTransform{});
    }
    animation.joints.push_back(std::move(joint));
  }
  return animation;
}

}  // namespace

double Animation::duration() const { return frames > 1 ? static_cast<double>(frames - 1) * interval : interval; }

Animation segment_animation(const Trial& trial, std::string name) {
  Animation animation = skeleton(trial, std::move(name));
  for (AnimationJoint& joint : animation.joints) {
    if (joint.segment_name.empty() || joint.sites.names.empty()) continue;
    joint.shapes.push_back({joint.segment_code, segment_mesh(joint.sites, joint.segment_code)});
  }
  return animation;
}

Animation bone_animation(const Trial& trial, std::string name, const std::vector<PosedBone>& bones) {
  Animation animation = skeleton(trial, std::move(name));
  for (const PosedBone& bone : bones) {
    const auto carrier = std::find_if(animation.joints.begin(), animation.joints.end(), [&](const AnimationJoint& j) {
      return !j.segment_name.empty() && j.segment_code == bone.segment;
    });
    if (carrier == animation.joints.end()) {
      throw InputError("bone " + bone.name + " moves with segment " + bone.segment + " (" +
                       std::string(segment_name(bone.segment)) + "), but the trial has no URP and DOF records for it");
    }
    carrier->shapes.push_back({bone.name, bone.mesh});
  }
  return animation;
}

bool joint_moves(const Animation& animation, std::size_t joint) {
  const AnimationJoint& j = animation.joints[joint];
  if (j.segment_code.empty()) return false;
  return j.parent == AnimationJoint::no_parent || animation.joints[j.parent].segment_code != j.segment_code;
}

TransformFields transform_fields(const RigidTransform& local_motion, const Eigen::Vector3d& center) {
  TransformFields fields;
  const Eigen::Vector3d v = rotation_vector_from_matrix(local_motion.rotation);
  const double angle = v.norm();
  fields.rotation = angle > 0.0 ? Eigen::Vector4d(v.x() / angle, v.y() / angle, v.z() / angle, angle)
                                : Eigen::Vector4d(0, 0, 1, 0);
  fields.translation = (local_motion.translation - center + local_motion.rotation * center) * metres_per_mm;
  return fields;
}

Eigen::AlignedBox3d animation_bounds(const Animation& animation) {
  Eigen::AlignedBox3d bounds;
  for (const AnimationJoint& joint : animation.joints) {
    Eigen::AlignedBox3d reference;
    reference.extend(joint.center);
    for (const AnimationShape& shape : joint.shapes) {
      for (const Eigen::Vector3d& p : shape.mesh.vertices) reference.extend(p);
    }
    for (const RigidTransform& pose : joint.global) {
      for (int corner = 0; corner < 8; ++corner) {
        bounds.extend(pose(reference.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner))));
      }
    }
  }
  return bounds;
}

SideView side_view(const Animation& animation) {
  const Eigen::AlignedBox3d box = animation_bounds(animation);
  const Eigen::Vector3d centre = box.center();
  const Eigen::Vector3d size = box.sizes();
  constexpr double field_of_view = 0.7853981633974483;  // pi/4, the VRML and X3D default
  // The box's near face (z = its largest) fills the field of view, less the margin.
  const double distance = 0.5 * std::max(size.x(), size.y()) / std::tan(0.5 * field_of_view) * 1.15 + 0.5 * size.z();
  return {{centre.x(), centre.y(), centre.z() + distance}, field_of_view};
}

std::array<Eigen::Vector3d, 4> ground_corners(const Animation& animation) {
  const Eigen::AlignedBox3d box = animation_bounds(animation);
  constexpr double margin = 250.0;
  const double y = box.min().y() - 1.0;
  const double x0 = box.min().x() - margin, x1 = box.max().x() + margin;
  const double z0 = box.min().z() - margin, z1 = box.max().z() + margin;
  // Counter-clockwise seen from +y: x to z is clockwise from above, so z first.
  return {Eigen::Vector3d(x0, y, z0), Eigen::Vector3d(x0, y, z1), Eigen::Vector3d(x1, y, z1), Eigen::Vector3d(x1, y, z0)};
}

RigidTransform joint_local_motion(const Animation& animation, std::size_t joint, std::size_t frame) {
  const AnimationJoint& j = animation.joints[joint];
  if (j.parent == AnimationJoint::no_parent) return j.global[frame];
  return compose(inverse(animation.joints[j.parent].global[frame]), j.global[frame]);
}

void check_animation_meshes(const Animation& animation, const std::filesystem::path& output) {
  for (const AnimationJoint& joint : animation.joints) {
    for (const AnimationShape& shape : joint.shapes) check_tri_mesh(shape.mesh, output.string() + ": " + shape.name);
  }
}

}  // namespace vakhum
