#pragma once
// Hip, knee and ankle angles of a PGD trial at every frame (issue 9,
// `vakhum pgd angles`), in the JCS convention of kinematics/jcs_angles.h.
//
// For each segment: its AF in its technical frame from the CAL landmarks
// (kinematics/segment_anatomical_frame.h), then at frame n the AF in the
// global frame through the DOF row, R_AF,n = R_DOF,n R_AF,technical
// (trial.h technical_to_global), then R_rel = R_proximal^T R_distal of
// hip = pelvis -> thigh, knee = thigh -> shank, ankle = shank -> foot.
// The angles are those between the segments at each frame, not the motion
// from the upright posture: the URP records are used only to carry the
// pelvis's AC into the thighs when asked (HipCentre::acetabulum).

#include <cstddef>
#include <vector>

#include "vakhum/kinematics/jcs_angles.h"
#include "vakhum/kinematics/segment_anatomical_frame.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// One joint of one side over the trial: one value per frame, degrees.
struct JointAngleSeries {
  Side side = Side::right;
  Joint joint = Joint::hip;
  std::vector<double> flexion;    ///< flexion + / extension -  (ankle: dorsiflexion +)
  std::vector<double> adduction;  ///< adduction + / abduction - (knee varus +, ankle inversion +)
  std::vector<double> rotation;   ///< internal + / external -
};

struct JointAngles {
  std::size_t frames = 0;   ///< frames of the trial (every DOF record used has this many)
  double interval = 0.0;    ///< s between frames (the pelvis's DOF record)
  /// For each side asked for, in the order given: hip, knee, ankle.
  std::vector<JointAngleSeries> series;
};

/// The joint angles of `sides` (right, left, or both in that order). Throws
/// InputError naming the segment and landmark when a CAL record a frame
/// needs is missing, naming the segment when its DOF record is missing or
/// its frame count differs from the pelvis's, and naming the frame, side and
/// joint at gimbal lock. `hip_centre`: the thighs' hip centre
/// (segment_anatomical_frame.h).
JointAngles joint_angles(const Trial& trial, const std::vector<Side>& sides,
                         const LandmarkAssignment& overrides = {},
                         HipCentre hip_centre = HipCentre::femoral_head);

}  // namespace vakhum
