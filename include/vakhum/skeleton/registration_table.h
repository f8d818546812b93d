#pragma once
// The registration of bone models with the kinematics (guide §6.4, Table 3):
// for each subject and segment, the orientation vector theta_CT (degrees)
// and the translation d_CT (mm) of Eq. 9,
//   A_s = R_CT A_CT + d_CT,   R_CT = R(theta_CT) by Eq. 2,
// which takes a bone from its CT frame into the reference posture of the
// kinematics data.
//
// Segments (Table 3's rows): pelvis, and right_/left_ thigh, patella,
// shank, foot. Two file layouts are read (docs/registration-table.md):
//  - the printed layout, as the guide prints Table 3: a header line of
//    subject names, then for each segment a "(mm)" line and a "(deg)" line
//    of 3 numbers per subject, the segment name on the first of the two;
//  - a TSV: header `subject segment tx ty tz dx dy dz`, one row per
//    subject and segment, theta in degrees, d in mm.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The nine segments of Table 3 in its row order.
inline constexpr std::array<std::string_view, 9> table3_segments = {
    "pelvis",     "right_thigh",  "right_patella", "right_shank", "right_foot",
    "left_thigh", "left_patella", "left_shank",    "left_foot"};

/// The canonical segment name of a spelling: "Right Thigh", "right_thigh",
/// "r_thigh", "RightThigh", "Pelvis" ...; "" when it names no Table 3 segment.
std::string table3_segment_key(std::string_view name);

/// The canonical subject name: "Subject006", "subject6", "S6", "6" ->
/// "subject006"; other names lowercased.
std::string subject_key(std::string_view name);

struct SegmentRegistration {
  std::string subject;                                 ///< subject_key of the table's name
  std::string segment;                                 ///< table3_segment_key
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();     ///< theta_CT, degrees
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< d_CT, mm
};

struct RegistrationTable {
  std::vector<SegmentRegistration> entries;  ///< in file order, one per subject and segment
};

/// Reads either layout (the TSV when the first line starts with "subject").
/// ParseError "file:line: ..." for malformed content.
RegistrationTable read_registration_table(const std::filesystem::path& path);
RegistrationTable parse_registration_table(std::string_view text, const std::string& name);

/// The canonical TSV (docs/registration-table.md), numbers as read.
std::string format_registration_table_tsv(const RegistrationTable& table);
void write_registration_table_tsv(const RegistrationTable& table, const std::filesystem::path& path);

/// The entry of a subject and segment (any accepted spelling), or nullptr.
const SegmentRegistration* find_registration(const RegistrationTable& table, std::string_view subject,
                                             std::string_view segment);

/// The subjects of the table, in order of first appearance.
std::vector<std::string> table_subjects(const RegistrationTable& table);

/// The subject a command works on (the one rule of `--subject`):
///  - `requested` given (any spelling subject_key accepts: "subject006",
///    "S6", "6"): its subject_key, when the table has that subject;
///  - `requested` empty: the table's only subject.
/// Throws InputError, the message beginning with `file` and listing the
/// table's subjects, when the table has no such subject, when it has no
/// subject at all, or when `requested` is empty and it has several.
std::string choose_subject(const RegistrationTable& table, std::string_view requested, const std::string& file);

}  // namespace vakhum
