#pragma once
// Anatomical frames (AFs) from landmarks: guide §7.2, Eq. 10-12, with the
// point recipes and final rotations of the §7.3 summary table.
//
// Eq. 10  A = |P2 - P1|,  B = |P3 - P2|,  X = |A x B|
// Eq. 11  R = |P5 - P4|,  Y = |X x R|,    Z = X x Y
// Eq. 12  Rot15 = [X Y Z],  Rot_AF = Rot15 * Rot+
// where |v| = v / ||v||. The guide normalises only A, B and R; X and Y are
// normalised too (ERRATA, "Equations 10-12"), else Rot15 is not orthogonal.

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {

/// The two AL collection protocols of §7.1.
enum class Protocol {
  virtual_palpation,  ///< medical imaging: one CT global frame, 9 bodies (Table 6)
  manual_palpation    ///< motion analysis: per-segment technical frames, 7 bodies with S (Table 4)
};

/// "virtual" / "manual".
std::string_view protocol_name(Protocol protocol);

/// One of the 5 points of Eq. 10-11, or a frame origin.
struct RecipePoint {
  /// Acronym looked up in the segment's body ("RLE"). Empty: always computed
  /// as the midpoint of `first` and `second`.
  std::string landmark;
  /// When not empty, `landmark` is mid(first, second) (MSA, MI): the table's
  /// row is used when present, else the midpoint is computed.
  std::string first, second;
  /// True for a neighbour's landmark (status-2 row): RAC/LAC in the thigh of
  /// the manual protocol.
  bool neighbour = false;
};

/// How one segment's AF is built.
struct FrameRecipe {
  std::string segment;                  ///< §7.3 acronym: IPELVI RTHIGH ... ; RPATEL LPATEL
  std::string description;              ///< "right thigh"
  int body = 0;                         ///< B of the protocol's layout
  std::array<RecipePoint, 5> points;    ///< P1..P5 of Eq. 10-11
  RecipePoint origin;                   ///< the AF origin
  Eigen::Matrix3d final_rotation;       ///< Rot+ of §7.3 (post-multiplied)
};

/// The recipes of a protocol, in body order. The §7.3 point indices are the
/// Table 4 numbers; here they are named by acronym so that one recipe serves
/// both layouts:
///   IPELVI  RAS LAS MSA RAS LAS        origin mid(RAS,LAS)  Rot_Z(-90)
///           MSA = mid(RPS,LPS)
///   RTHIGH  RLE RME T   RMI T          origin RMI           Rot_X(-90)
///   LTHIGH  LME LLE T   LMI T          origin LMI           Rot_X(-90)
///           T = FH (virtual) or the status-2 AC row of the thigh (manual),
///           MI = mid(ME,LE)
///   RSHANK  RLM RMM RHF RMI RTT        origin RMI           Rot_X(-90)
///   LSHANK  LMM LLM LHF LMI LTT        origin LMI           Rot_X(-90)
///           MI = mid(MM,LM), the shank's own (not the status-0 MI of the
///           thigh's epicondyles that Table 4 also holds in the shank)
///   RFOOT_  RVM RFM RCA RSM RCA        origin RCA           Rot_X(-90) Rot_Z(-90)
///   LFOOT_  LFM LVM LCA LSM LCA        origin LCA           Rot_X(-90) Rot_Z(-90)
/// The left segments take P1 and P2 swapped, as the §7.3 table prints them.
/// Virtual palpation adds the patellae, for which the guide gives no recipe;
/// this one reproduces Table 7 (bodies 5 and 9) to its printed digits:
///   RPATEL  RP1 RP2 RP3 PO  RP3        origin PO = mid(RP1,RP2)  Rot_X(-90)
///   LPATEL  LP1 LP2 LP3 PO  LP3        origin PO = mid(LP1,LP2)  Rot_X(-90)
/// (P1, P2, P3 span the AF's x = 0 plane, P3 lies on its +y axis.)
const std::vector<FrameRecipe>& frame_recipes(Protocol protocol);

/// A segment's AF in the frame of the table it was built from.
struct AnatomicalFrame {
  std::string segment;      ///< §7.3 acronym
  std::string description;  ///< "right thigh"
  int body = 0;
  /// p_table = Rot_AF p_AF + origin: rotation = Rot_AF (columns X, Y, Z of the
  /// AF), translation = the origin, mm.
  RigidTransform anatomical_to_table;
};

/// Eq. 10-12 on five points. Throws InputError, with `context` (segment and
/// landmark names) in the message, when P1 = P2, P2 = P3, P4 = P5, when
/// P1, P2, P3 are collinear, or when P5 - P4 is normal to the plane.
/// @return Rot_AF = [X Y Z] * final_rotation, proper orthogonal
Eigen::Matrix3d anatomical_rotation(const std::array<Eigen::Vector3d, 5>& points,
                                    const Eigen::Matrix3d& final_rotation, const std::string& context);

/// The AF of one segment from a table. Throws InputError naming the segment
/// and the landmark(s) when a landmark is missing or the geometry degenerate.
AnatomicalFrame anatomical_frame(const LandmarkTable& table, const FrameRecipe& recipe);

/// Every AF of the protocol, in body order.
std::vector<AnatomicalFrame> anatomical_frames(const LandmarkTable& table, Protocol protocol);

/// The protocol a table's layout implies: virtual for a table without an S
/// column that has bodies 8 or 9 or patella landmarks (xPA xPM xPL xP1..xP4);
/// manual for a table with an S column, bodies 1-7 only and no patella
/// landmark. Throws InputError naming the conflict otherwise.
Protocol infer_protocol(const LandmarkTable& table);

}  // namespace vakhum
