#pragma once
// §6.3: motion of the anatomical segments, Eq. 4 to Eq. 8.

#include <cstddef>
#include <string_view>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// Eq. 5 (Eq. 7-8 for every segment): R_n = R_DOF,n R_URP^T and
/// d_n = -R_n d_URP + d_DOF,n of one segment at 0-based `frame`; the
/// reference-posture-to-frame-n transform of Eq. 4. InputError naming the
/// segment if it lacks URP or DOF, or the frame is out of range.
RigidTransform segment_motion(const Trial& trial, std::string_view segment, std::size_t frame);

/// The DOF record of a segment; InputError naming the segment if it has none.
const DofRecord& segment_dof(const Trial& trial, std::string_view segment);

/// Eq. 5 at every frame of the segment's DOF record.
std::vector<RigidTransform> segment_motions(const Trial& trial, std::string_view segment);

}  // namespace vakhum
