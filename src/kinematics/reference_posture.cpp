#include "vakhum/kinematics/reference_posture.h"

#include "vakhum/io/parse_error.h"

namespace vakhum {

RigidTransform reference_pose(const Trial& trial, std::string_view segment) {
  const UrpRecord* urp = find_urp(trial, segment);
  if (urp == nullptr) {
    throw InputError("segment " + std::string(segment) + " (" + std::string(segment_name(segment)) +
                     "): the trial has no URP record (!URP" + std::string(segment) + ")");
  }
  return technical_to_global(*urp);
}

LandmarkSet reference_posture(const Trial& trial, std::string_view segment, SegmentLandmarks option,
                              const LandmarkAssignment& overrides) {
  LandmarkSet set = anatomical_segment(trial, segment, option, overrides);
  const RigidTransform technical_to_global_reference = reference_pose(trial, segment);
  set.points = apply(technical_to_global_reference, set.points);  // Eq. 1
  return set;
}

}  // namespace vakhum
