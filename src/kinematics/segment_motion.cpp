#include "vakhum/kinematics/segment_motion.h"

#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_codes.h"

namespace vakhum {

const DofRecord& segment_dof(const Trial& trial, std::string_view segment) {
  const DofRecord* dof = find_dof(trial, segment);
  if (dof == nullptr) {
    throw InputError("segment " + std::string(segment) + " (" + std::string(segment_name(segment)) +
                     "): the trial has no DOF record (!DOF" + std::string(segment) + ")");
  }
  return *dof;
}

RigidTransform segment_motion(const Trial& trial, std::string_view segment, std::size_t frame) {
  const DofRecord& dof = segment_dof(trial, segment);
  if (frame >= dof.frame_count()) {
    throw InputError("segment " + std::string(segment) + ": frame " + std::to_string(frame + 1) +
                     " is out of range; the trial has frames 1 to " + std::to_string(dof.frame_count()));
  }
  return relative_motion(technical_to_global(dof.rows.data() + 6 * frame), reference_pose(trial, segment));
}

std::vector<RigidTransform> segment_motions(const Trial& trial, std::string_view segment) {
  const DofRecord& dof = segment_dof(trial, segment);
  const RigidTransform technical_to_global_reference = reference_pose(trial, segment);
  std::vector<RigidTransform> reference_to_frame(dof.frame_count());
  for (std::size_t n = 0; n < dof.frame_count(); ++n) {
    reference_to_frame[n] =
        relative_motion(technical_to_global(dof.rows.data() + 6 * n), technical_to_global_reference);  // Eq. 5
  }
  return reference_to_frame;
}

}  // namespace vakhum
