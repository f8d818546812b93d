#pragma once
// Table 7 -> Table 8 (guide §7.1): a virtual-palpation table in anatomical
// frames reordered into the 7-body manual layout of Table 4, with an S
// column, so that it can be compared with Table 5.

#include <string>
#include <vector>

#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {

/// One row of the Table 8 layout.
struct ManualLayoutRow {
  int number;                 ///< N of Table 4 / Table 8
  int body;                   ///< B of the manual layout (1-7)
  int status;                 ///< S
  std::string name;           ///< acronym
  int source_body;            ///< virtual body holding the landmark (status 1, 2)
};

/// The 77 rows of Table 8 in order. Per segment: its measured landmarks
/// (status 1), the midpoints of §7.3 (status 0: MSA, MI), then, for the
/// shanks and feet, the neighbour's landmarks in this frame (status 2: the
/// thigh's ME, LE in the shank frame, the shank's MM, LM in the foot frame)
/// and their midpoint MI (status 0). Row 23/55 is RFH/LFH (status 1) where
/// Table 4 has RAC/LAC (status 2). The patellae and RPY RPP RIC LPY LPP LIC
/// of Table 7 have no row.
const std::vector<ManualLayoutRow>& manual_layout();

/// Table 8 from Table 7.
///  - status 1: the row of the same name and body in `anatomical`; IS2 and
///    IPY, which subject B lacks, are 0 0 0 when `anatomical` has none
///    (as printed in Table 8);
///  - status 0: the average of the two previous rows;
///  - status 2: the neighbour's landmark, taken from `global` (the same
///    subject in the CT frame, Table 6) and expressed in this segment's AF
///    built from `global` (virtual protocol). With global = nullptr the
///    status-2 rows and their status-0 midpoints are left out (the other
///    rows keep their numbers).
/// Throws InputError naming the landmark when a status-1 landmark is missing,
/// when either table has an S column (not the 9-body virtual layout), when
/// `anatomical` is in one global frame or `global` in anatomical frames
/// (require_landmark_frame, table_frame.h: the two tables swapped, or a
/// Table 6 given for both), and when the AFs of `global` cannot be built
/// (anatomical_frames).
LandmarkTable reorder_to_manual_layout(const LandmarkTable& anatomical, const LandmarkTable* global = nullptr);

}  // namespace vakhum
