#pragma once
// Segments that a PGD trial names but cannot move (guide §6.2-6.3): Eq. 4-5
// need both the segment's URP record (its reference posture) and its DOF
// record (its pose at each frame). A trial without a segment's DOF record
// would leave that segment's landmarks unmoved, and an animation would
// draw its neighbours around a gap (a foot floating below a missing shank).

#include <string>
#include <vector>

#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

struct MissingMotion {
  std::string segment;                 ///< segment code, e.g. "RSH"
  bool has_urp = false;                ///< the trial has its URP record
  bool has_dof = false;                ///< the trial has its DOF record
  std::vector<std::string> landmarks;  ///< its CAL landmarks (segment_of_landmark), file order
};

/// Every segment named by a URP or DOF record, or by a CAL landmark under
/// the landmark rule and `overrides` (segment_codes.h), that lacks its URP or
/// its DOF record; in the order of Eq. 6, then the other codes in file order.
/// Empty when every named segment can move.
std::vector<MissingMotion> segments_without_motion(const Trial& trial, const LandmarkAssignment& overrides = {});

/// "segment RSH (right shank) has no DOF record (its landmarks RTT RHF RMR)":
/// what is missing, once per segment.
std::string describe_missing_motion(const MissingMotion& missing);

}  // namespace vakhum
