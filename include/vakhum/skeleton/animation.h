#pragma once
// The animated lower-limb humanoid of a PGD trial (guide chapter VI, §6.4):
// the joint hierarchy the simulation files share (H-Anim VRML97, X3D, glTF),
// each joint's centre in the reference posture, the geometry each joint
// carries (the §6.1 segments, or bone models), and every segment's pose at
// every frame (Eq. 4-5).
//
// Frames: the global frame of the trial (y up, x anterior, z right, mm).
// All geometry and joint centres are in the reference posture (Eq. 1, and
// Eq. 9 for bones); joint `j` moves it to frame n by global[n] = (R_n, d_n)
// of Eq. 5, so the geometry at frame n is R_n A_ref + d_n (Eq. 4).
//
// Hierarchy (H-Anim 1.1 names), each joint driven by a PGD segment:
//   HumanoidRoot (IPE, no segment)
//     sacroiliac (IPE, segment "pelvis")
//       r_hip (RTH, r_thigh) - r_knee (RSH, r_calf) - r_ankle (RFO, r_hindfoot)
//       l_hip (LTH, l_thigh) - l_knee (LSH, l_calf) - l_ankle (LFO, l_hindfoot)
// A segment without URP or DOF record drops its joint; its children hang
// from the nearest kept ancestor. Without a pelvis the root stands still.
//
// Joint centres (reference posture): root and sacroiliac at the centroid of
// the pelvic landmarks, hip at the thigh's FH (else the pelvis' AC of that
// side), knee at mid(ME, LE) of the thigh, ankle at mid(MM, LM) of the
// shank; a joint without those landmarks takes the origin of its
// segment's technical frame in the reference posture (d_URP).
//
// Time: frame n (from 1) is at t = (n - 1) * interval; the trial lasts
// (frames - 1) * interval.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/io/glb_writer.h"  // metres_per_mm: the simulation files are in metres
#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/trial.h"
#include "vakhum/skeleton/posed_bone.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// One shape a joint carries: a segment hull or a bone.
struct AnimationShape {
  std::string name;  ///< "RTH" for a segment, the bone's name ("femur_r") for a bone
  TriMesh mesh;      ///< mm, global frame, reference posture
};

struct AnimationJoint {
  static constexpr std::size_t no_parent = static_cast<std::size_t>(-1);

  std::string name;              ///< H-Anim joint name: "HumanoidRoot", "r_knee", ...
  std::size_t parent = no_parent; ///< index into Animation::joints (parents come first)
  std::string segment_code;      ///< PGD segment that moves it ("RSH"); empty: it stands still
  std::string segment_name;      ///< H-Anim segment it carries ("r_calf"); empty for HumanoidRoot
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< mm, reference posture
  std::vector<AnimationShape> shapes;                ///< empty for HumanoidRoot
  LandmarkSet sites;                                 ///< the segment's landmarks, reference posture (H-Anim Sites)
  std::vector<RigidTransform> global;                ///< Eq. 5 at each frame; identity when it stands still
};

struct Animation {
  std::string name;             ///< the trial's name, e.g. the PGD file's stem
  std::size_t frames = 0;       ///< frames of every DOF record
  double interval = 0.0;        ///< s between frames
  std::vector<AnimationJoint> joints;  ///< parents before children; joints[0] is HumanoidRoot

  /// (frames - 1) * interval, s; the interval itself for a one-frame trial.
  double duration() const;
  /// The time of 0-based frame n: n * interval, s.
  double time(std::size_t frame) const { return static_cast<double>(frame) * interval; }
};

/// The animation of a trial with the §6.1 segments as geometry ("seg"):
/// each segment drawn by segment_mesh from all its landmarks in the
/// reference posture. InputError if the trial has no segment with URP and
/// DOF records, or the DOF records differ in frame count or interval.
Animation segment_animation(const Trial& trial, std::string name);

/// The same with bone models as geometry ("bon"): each bone carried by the
/// joint of its PosedBone::segment. InputError naming the bone and the
/// segment if the trial has no URP or DOF record for it.
Animation bone_animation(const Trial& trial, std::string name, const std::vector<PosedBone>& bones);

/// Whether the joint moves relative to its parent (false for a joint driven
/// by the same segment as its parent, e.g. sacroiliac, and for a still root).
bool joint_moves(const Animation& animation, std::size_t joint);

/// The joint's motion relative to its parent at 0-based `frame`:
/// inverse(global_parent) o global_joint, so that composing the local
/// motions from the root down gives back Eq. 5.
RigidTransform joint_local_motion(const Animation& animation, std::size_t joint, std::size_t frame);

/// What the shapes are, for the writers' colours and shading: segments
/// (flat, red right and blue left) or bones (smooth, bone-white).
enum class AnimationStyle { segments, bones };


/// The fields of a VRML/X3D Transform or H-Anim Joint with centre c that
/// give the local motion p -> R p + t (ISO/IEC 14772-1 §6.52: P' = T C R -C P):
/// rotation = R as axis (x, y, z) and angle (rad), (0, 0, 1, 0) for none;
/// translation = t - c + R c; metres.
struct TransformFields {
  Eigen::Vector4d rotation;
  Eigen::Vector3d translation;
};
TransformFields transform_fields(const RigidTransform& local_motion, const Eigen::Vector3d& center);

/// Box holding every shape at every frame (each shape's reference box,
/// its 8 corners moved), mm: to place a viewpoint.
Eigen::AlignedBox3d animation_bounds(const Animation& animation);

/// What the writers add around the humanoid (docs/animation.md).
struct SceneOptions {
  /// A ground plane: the rectangle of ground_corners, drawn from both sides.
  bool ground = false;
};

/// The camera every writer puts in its file (an X3D/VRML Viewpoint, a glTF
/// camera node): seen from the subject's right side (the frame's +z, z to
/// the right), looking along -z with y up, x (the direction of progression)
/// to the right of the picture, far enough that animation_bounds, the box of
/// every frame, fits in the field of view with a 15 % margin, so that the
/// walker stays in the picture from the first frame to the last. With the
/// field of view on the smaller side of the picture (VRML's rule; glTF's
/// yfov on a picture wider than high) the box fits whatever the aspect.
struct SideView {
  Eigen::Vector3d position;  ///< mm; the view axis passes through the box's centre
  double field_of_view;      ///< rad, the VRML default pi/4
};
SideView side_view(const Animation& animation);

/// The ground: a rectangle in the plane y = 1 mm below the lowest point of
/// animation_bounds (the soles at their lowest), over the box's x and z
/// extents and 250 mm beyond each side; corners counter-clockwise seen from
/// above (+y), mm.
std::array<Eigen::Vector3d, 4> ground_corners(const Animation& animation);

/// check_tri_mesh on every shape, with the output's name in the message:
/// the writers call it before they create their file.
void check_animation_meshes(const Animation& animation, const std::filesystem::path& output);

}  // namespace vakhum
