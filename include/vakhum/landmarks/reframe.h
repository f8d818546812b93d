#pragma once
// Landmarks re-expressed in anatomical frames (guide §7.1):
// Table 6 -> Table 7 (virtual palpation), Table 4 -> Table 5 (manual
// palpation; Table 5 is missing from the guide, so this output defines it).

#include <vector>

#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {

/// p_AF = Rot_AF^T (p - origin) for every row, with the AF of the row's body.
/// N, Name, B and S are kept. Throws InputError for a row whose body has no
/// frame in `frames`.
LandmarkTable reframe_landmarks(const LandmarkTable& table, const std::vector<AnatomicalFrame>& frames);

/// anatomical_frames(table, protocol), then reframe_landmarks.
LandmarkTable reframe_landmarks(const LandmarkTable& table, Protocol protocol);

}  // namespace vakhum
