#pragma once
// Segment and landmark codes of the PGD files (guide §6.1, Table 4).
//
// Segment codes: IPE pelvis, RTH/LTH thigh, RSH/LSH shank, RFO/LFO foot.
// Landmark codes: a side letter (R, L; I for the two midline pelvic points
// IS2 and IPY) followed by the two-letter acronym of Table 4 / Table 6.
//
// Default landmark -> segment rule (Table 4 bodies 1-7):
//   pelvis IPE : IS2 IPY and side + IT AS PS SA PI AC PY PP IC (MSA is the midline SA)
//   thigh  xTH : side + FH GT LE ME MI LC MC LP MP AT
//   shank  xSH : side + TT HF MR LR YT MM LM
//   foot   xFO : side + CA ST TN FM SM VM VT PT
// Patella landmarks (PA PM PL P1-P4) and unknown codes have no default
// segment; give one with an override (LandmarkAssignment).

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The seven PGD segments in the order of Eq. 6.
inline constexpr std::array<std::string_view, 7> segment_codes = {"IPE", "RTH", "RSH", "RFO",
                                                                  "LTH", "LSH", "LFO"};

/// "IPE" -> "pelvis", "RTH" -> "right thigh", ...; the code itself if unknown.
std::string_view segment_name(std::string_view code);

/// "IPE" -> "pelvic", "RTH" -> "rthigh": the guide's subscript (A_rthigh, R_rthigh,n).
std::string_view segment_subscript(std::string_view code);

/// Landmark code -> segment code overrides, e.g. {"RAC", "RTH"}.
using LandmarkAssignment = std::map<std::string, std::string, std::less<>>;

/// The segment a CAL landmark belongs to: the override if there is one,
/// else the default rule above, else "" (unassigned).
std::string segment_of_landmark(std::string_view landmark, const LandmarkAssignment& overrides = {});

/// Parses entries "LANDMARK=SEGMENT" ({"RAC=RTH", "RP1=RTH"}: the CLI's
/// comma-separated --assign) into overrides, blanks around either side
/// ignored; throws InputError (io/parse_error.h) for a bad entry.
LandmarkAssignment parse_landmark_assignment(const std::vector<std::string>& entries);

}  // namespace vakhum
