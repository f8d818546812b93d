#pragma once
// §6.1: anatomical segments from the CAL landmarks of a PGD trial.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// The guide's two options for building a segment.
enum class SegmentLandmarks {
  all,    ///< every CAL landmark of the segment (first option of §6.1)
  subset  ///< the four landmarks of the second option (Figures 7 and 8)
};

/// A named point set, one point per column: the guide's A_segment.
struct LandmarkSet {
  std::vector<std::string> names;
  Eigen::Matrix3Xd points;  ///< 3 by names.size(), mm
};

/// The landmarks §6.1 lists for a segment, in the guide's order:
/// the full list of the first option or the 4 of the second.
const std::vector<std::string>& guide_landmarks(std::string_view segment, SegmentLandmarks option);

/// §6.1: A_segment, in the segment's technical frame.
///  - all: every CAL landmark assigned to the segment (segment_of_landmark),
///    in the guide's order, then the others in file order.
///  - subset: the 4 landmarks of the second option; InputError naming the
///    segment and the landmark when one is missing.
LandmarkSet anatomical_segment(const Trial& trial, std::string_view segment, SegmentLandmarks option,
                               const LandmarkAssignment& overrides = {});

}  // namespace vakhum
