#pragma once
// The frame a landmark table is expressed in (guide §7.1-7.3): one frame for
// the whole table (Table 6, the CT global frame; Table 4, the technical
// frames of a PGD file), or each body in its own anatomical frame (Tables 7
// and 8). The layout of Tables 6 and 7 is the same (N Name B X Y Z), so the
// frame is told from the numbers: in an anatomical-frame table each body's
// AF, built from its own landmarks by Eq. 10-12, is the identity (origin at
// 0, axes along X Y Z), and each body's landmarks sit near its origin.

#include <string>

#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {

enum class LandmarkFrame {
  anatomical,  ///< every body in its own AF (Table 7, Table 8)
  global,      ///< one frame for the table, or frames that are not the AFs (Table 6, Table 4)
  unknown      ///< no body gives any evidence (no landmark of any recipe)
};

struct LandmarkFrameEvidence {
  LandmarkFrame frame = LandmarkFrame::unknown;
  /// Why, for messages: the first body that is not in its own AF, or what
  /// all of them showed ("the AFs of bodies 1-9 are the identity ...").
  std::string reason;
};

/// The frame of `table`. Each body that a recipe of the table's protocol
/// names (frame_recipes: virtual without an S column, manual with one) is
/// judged by the strongest evidence it has:
///  1. its AF (anatomical_frame): in its own frame when the origin is within
///     1 mm of 0 and every entry of Rot_AF within 0.01 of the identity's;
///  2. else (landmarks missing, degenerate points) its AF origin alone
///     (mid(RAS,LAS), mid(ME,LE), mid(MM,LM), CA, mid(P1,P2)): within 1 mm of 0;
///  3. else the centroid of its landmarks: farther than 500 mm from 0, it
///     is not in its own AF (no body's landmarks lie that far from its AF
///     origin: the femoral head, 0.41 m from the knee, is the farthest);
///     nearer, the body proves nothing.
/// The table is anatomical when every judged body is in its own frame,
/// global when one is not, unknown when no body can be judged.
LandmarkFrameEvidence landmark_table_frame(const LandmarkTable& table);

/// Throws InputError, the message beginning with `name` (the file), when
/// landmark_table_frame(table) is the other one of anatomical and global
/// than `expected` (unknown passes): "table6.tsv: the table is in one
/// global frame, not in anatomical frames: body 1 (pelvis): ...".
void require_landmark_frame(const LandmarkTable& table, LandmarkFrame expected, const std::string& name);

}  // namespace vakhum
