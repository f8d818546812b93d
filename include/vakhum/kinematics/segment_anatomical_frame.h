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
// segment's landmark expressed in this segment's frame"). It is taken from
// the thigh's own CAL record of the femoral head centre, RFH / LFH: the
// point the thigh rotates about, measured in the thigh's frame, so the AF
// needs no other segment and no reference posture. (The alternative, the
// pelvis's RAC carried into the thigh through the two URPs, equals it only
// when the URP posture puts FH on AC.)

#include <string_view>

#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/trial.h"
#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum {

/// The §7.3 recipe (manual palpation) of a PGD segment code: "RTH" ->
/// RTHIGH. InputError for a code other than the seven of Eq. 6.
const FrameRecipe& segment_frame_recipe(std::string_view segment);

/// The AF of `segment`: anatomical_to_table maps the AF to the segment's
/// technical frame (p_technical = R p_AF + d). CAL landmarks are assigned
/// to segments by segment_of_landmark(name, overrides). Throws InputError
/// naming the segment and the landmark when a CAL record the recipe needs
/// is missing (RFH / LFH for a thigh), or when the landmarks are degenerate.
AnatomicalFrame segment_anatomical_frame(const Trial& trial, std::string_view segment,
                                         const LandmarkAssignment& overrides = {});

}  // namespace vakhum
