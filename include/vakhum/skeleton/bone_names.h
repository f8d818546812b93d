#pragma once
// Bone names (guide Table 2) and the segments that carry them (Table 3
// caption): the pelvis segment takes both iliac bones, the sacrum, L4/L5
// and the coccyx; the thigh the femur; the patella segment the patella; the
// shank the tibia and the fibula; the foot every foot bone. The fabella, a
// sesamoid in the lateral gastrocnemius tendon behind the femoral condyle,
// goes with the thigh.
//
// The PGD trials have no patella segment (posed_bone.h): a patella is
// registered with its own Table 3 row and then moves with its thigh.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The words of a name, lowercased: split at every character that is not a
/// letter or digit, and at camel-case humps ("RightFemur" -> right femur,
/// "r_femur.stl" -> r femur stl, "L4" -> l4).
std::vector<std::string> name_tokens(std::string_view name);

enum class BodySide { none, right, left };

struct BoneIdentity {
  std::string bone;                ///< canonical bone: femur, tibia, fibula, patella, iliac, sacrum, ...
  BodySide side = BodySide::none;  ///< none for the midline bones (sacrum, coccyx, L4, L5)
};

/// The bone named by the words of `name` (name_tokens): "femur_r",
/// "r_femur", "RightFemur", "femur_right", "FemurR", "tibia_l", "L5",
/// "sacrum"; a side letter or word glued to a bone word counts too
/// ("rfemur", "FEMURR", "lefttibia"). The side is none when the name gives
/// none, also for a bone that has one (it is never guessed). Nullopt when
/// the name holds no known bone, two bones of different segments or two
/// sides. Words that are neither bone nor side are ignored.
std::optional<BoneIdentity> find_bone(std::string_view name);

/// The bone named by a file name (its stem is used, read as find_bone
/// reads it: "femur_r", "r_femur", "RightFemur", "rfemur", "L5" ...).
/// Throws InputError naming `file` and listing the accepted names when the
/// name holds no known bone, two bones of different segments, two sides,
/// or no side for a bone that has one.
BoneIdentity recognise_bone(const std::filesystem::path& file);

/// The Table 3 segment of a bone: "pelvis", "right_thigh", ... (the keys of
/// registration_table.h).
std::string table3_segment_of(const BoneIdentity& bone);

/// The PGD segment that moves a Table 3 segment: pelvis -> IPE, right_thigh
/// and right_patella -> RTH, right_shank -> RSH, right_foot -> RFO, and the
/// left ones -> LTH LSH LFO.
std::string pgd_segment_of(std::string_view table3_segment);

/// Explicit bone -> Table 3 segment choices, keyed by the file as given,
/// its file name or its stem: {"femur_r.stl", "right_thigh"}.
using BoneAssignment = std::map<std::string, std::string, std::less<>>;

/// Parses "FILE=SEGMENT" entries, one per element (the CLI splits a
/// comma-separated --assign, so that a file name may hold a comma here); the
/// segment in any spelling table3_segment_key accepts. Throws
/// InputError (io/parse_error.h) for a bad entry.
BoneAssignment parse_bone_assignment(const std::vector<std::string>& entries);

/// The Table 3 segment of a file: its override if one matches, else the
/// one of recognise_bone().
std::string table3_segment_of_file(const std::filesystem::path& file, const BoneAssignment& overrides = {});

/// The accepted bone words, for help texts and messages.
std::string accepted_bone_names();

}  // namespace vakhum
