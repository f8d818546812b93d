#pragma once
// A PGD trial (Preprocessed Gait Data, guide chapter VI) as plain data.
// The grammar, and what in it is inferred rather than known, is in
// docs/pgd-format.md. Records keep the order they have in the file, and
// every field we do not understand is kept so that it is written back.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"

namespace vakhum {

/// !CAL<landmark>: one anatomical landmark in its segment's technical frame.
struct CalRecord {
  std::string landmark;       ///< e.g. "RIT"
  std::string header_fields;  ///< text after the tag, kept verbatim (meaning unknown)
  Eigen::Vector3d position;   ///< mm, technical frame
};

/// !URP<segment> (or !POPURP<segment>): the upright reference posture of a
/// segment's technical frame: maps the technical frame to the global frame.
struct UrpRecord {
  std::string segment;             ///< e.g. "RTH"
  std::string header_fields;       ///< e.g. "-3 -2", kept verbatim
  bool popurp = false;             ///< read from a POPURP record (written back as such)
  Eigen::Vector3d rotation_vector; ///< degrees, as in the file
  Eigen::Vector3d position;        ///< mm
};

/// !DOF<segment> <fields>;count; interval; t: the pose of the technical
/// frame at each of `count` frames.
struct DofRecord {
  std::string segment;        ///< e.g. "RTH"
  std::string header_fields;  ///< the text before the first ';' ("-3 -2"), kept verbatim
  double interval = 0.0;      ///< s between frames (0.010 in the guide's example)
  double third_field = 0.0;   ///< the header's last number (3.020 in the guide): meaning unknown, kept
  std::vector<double> rows;   ///< 6 numbers per frame: rotation vector (deg), position (mm)

  std::size_t frame_count() const { return rows.size() / 6; }
};

/// Any other record, kept line by line (header line included), verbatim.
struct RawRecord {
  std::vector<std::string> lines;
};

using PgdRecord = std::variant<CalRecord, UrpRecord, DofRecord, RawRecord>;

struct Trial {
  std::vector<std::string> preamble;  ///< lines before the first record, verbatim
  std::vector<PgdRecord> records;     ///< in file order
};

/// The URP / DOF record of a segment, or nullptr.
const UrpRecord* find_urp(const Trial& trial, std::string_view segment);
const DofRecord* find_dof(const Trial& trial, std::string_view segment);

/// Segments that have a URP or a DOF record, in the order of Eq. 6 for the
/// known codes, then the others in file order.
std::vector<std::string> trial_segments(const Trial& trial);

/// All CAL records, in file order.
std::vector<const CalRecord*> calibration_landmarks(const Trial& trial);

/// The six numbers of a URP record or DOF row as a transform from the
/// segment's technical frame to the global frame (degrees -> radians).
RigidTransform technical_to_global(const double six_numbers[6]);
RigidTransform technical_to_global(const UrpRecord& urp);

/// Building or editing a trial from numbers (the Python module's
/// Trial.set_*). Each replaces the record of the same landmark or segment,
/// keeping its header fields, or adds a new one with the header fields
/// "-3 -2" of the guide's files, after the last record of its kind (CAL
/// records first, then URP, then DOF, as the VAKHUM files have them).
/// InputError for a code that is not letters and digits or a non-finite
/// number; set_dof also for rows that are not 6 numbers a frame (rotation
/// vector in degrees, position in mm) or an interval that is not positive.
/// set_dof keeps the record's buffer of rows when the frame count is
/// unchanged, so that a view of it (Trial.dof() in Python) stays valid.
void set_calibration_landmark(Trial& trial, std::string_view landmark, const Eigen::Vector3d& position);
void set_reference_posture(Trial& trial, std::string_view segment, const Eigen::Vector3d& rotation_vector_degrees,
                           const Eigen::Vector3d& position);
void set_dof(Trial& trial, std::string_view segment, double interval, std::vector<double> rows);

}  // namespace vakhum
