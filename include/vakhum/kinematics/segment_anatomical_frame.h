#pragma once
// The anatomical frame (AF) of a PGD segment in its own technical frame,
// built from the segment's CAL landmarks (guide §6.1) with the recipes of
// the §7.3 summary for the manual palpation protocol (Table 4 layout:
// bodies 1 pelvis, 2 RTH, 3 RSH, 4 RFO, 5 LTH, 6 LSH, 7 LFO), Eq. 10-12
// (landmarks/anatomical_frame.h).
//
// The CAL records of a segment become the status-1 rows of its Table 4
// body. The thigh recipe needs one more point, the hip centre expressed in
// the thigh (Table 4's status-2 AC row of the thigh, "a neighbouring
// segment's landmark expressed in this segment's frame"), which a PGD file
// has no record for (CALRAC is the pelvis's). Two choices (HipCentre):
//  - femoral_head (the default): the thigh's own CAL record of the femoral
//    head centre, RFH / LFH, the point the thigh turns about, measured in
//    its frame: the AF needs no other segment and no reference posture.
//  - acetabulum: the pelvis's CAL RAC / LAC carried into the thigh through
//    the two URP records (the upright reference posture, §6.2):
//    p_thigh = URP_thigh^-1 (URP_pelvis (RAC)). §7.3 suggests AC for motion
//    analysis data, "because the accuracy for the determination of AC is
//    higher than that for FH".
// The two agree when the URP posture puts FH on AC.

#include <string_view>

#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/trial.h"
#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum {

/// The thigh's hip centre (see above).
enum class HipCentre { femoral_head, acetabulum };

/// The §7.3 recipe (manual palpation) of a PGD segment code: "RTH" ->
/// RTHIGH. InputError for a code other than the seven of Eq. 6.
const FrameRecipe& segment_frame_recipe(std::string_view segment);

/// The AF of `segment`: anatomical_to_table maps the AF to the segment's
/// technical frame (p_technical = R p_AF + d). CAL landmarks are assigned
/// to segments by segment_of_landmark(name, overrides). Throws InputError
/// naming the segment and the landmark when a CAL record the recipe needs
/// is missing (RFH / LFH for a thigh; with acetabulum, RAC / LAC of the
/// pelvis and the two URP records instead), or when the landmarks are
/// degenerate.
AnatomicalFrame segment_anatomical_frame(const Trial& trial, std::string_view segment,
                                         const LandmarkAssignment& overrides = {},
                                         HipCentre hip_centre = HipCentre::femoral_head);

}  // namespace vakhum
