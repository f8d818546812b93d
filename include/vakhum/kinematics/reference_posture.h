#pragma once
// §6.2: the reference (upright) posture of the segments, Eq. 1.

#include <string_view>

#include "vakhum/kinematics/anatomical_segment.h"

namespace vakhum {

/// Eq. 1: A_segment,ref = R_URP A_segment + d_URP, for the segment's
/// landmarks (anatomical_segment). InputError if the segment has no URP.
LandmarkSet reference_posture(const Trial& trial, std::string_view segment, SegmentLandmarks option,
                              const LandmarkAssignment& overrides = {});

/// The URP of a segment as technical_to_global_reference; InputError naming
/// the segment if the trial has no URP record for it.
RigidTransform reference_pose(const Trial& trial, std::string_view segment);

}  // namespace vakhum
