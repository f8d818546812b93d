#include "vakhum/kinematics/trial.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/segment_codes.h"

namespace vakhum {

const UrpRecord* find_urp(const Trial& trial, std::string_view segment) {
  for (const auto& record : trial.records) {
    if (const auto* urp = std::get_if<UrpRecord>(&record); urp && urp->segment == segment) return urp;
  }
  return nullptr;
}

const DofRecord* find_dof(const Trial& trial, std::string_view segment) {
  for (const auto& record : trial.records) {
    if (const auto* dof = std::get_if<DofRecord>(&record); dof && dof->segment == segment) return dof;
  }
  return nullptr;
}

std::vector<std::string> trial_segments(const Trial& trial) {
  std::vector<std::string> in_file;
  for (const auto& record : trial.records) {
    std::string segment;
    if (const auto* urp = std::get_if<UrpRecord>(&record)) segment = urp->segment;
    if (const auto* dof = std::get_if<DofRecord>(&record)) segment = dof->segment;
    if (!segment.empty() && std::find(in_file.begin(), in_file.end(), segment) == in_file.end()) {
      in_file.push_back(segment);
    }
  }
  std::vector<std::string> ordered;
  for (const auto code : segment_codes) {
    if (std::find(in_file.begin(), in_file.end(), code) != in_file.end()) ordered.emplace_back(code);
  }
  for (const auto& segment : in_file) {
    if (std::find(ordered.begin(), ordered.end(), segment) == ordered.end()) ordered.push_back(segment);
  }
  return ordered;
}

std::vector<const CalRecord*> calibration_landmarks(const Trial& trial) {
  std::vector<const CalRecord*> result;
  for (const auto& record : trial.records) {
    if (const auto* cal = std::get_if<CalRecord>(&record)) result.push_back(cal);
  }
  return result;
}

RigidTransform technical_to_global(const double six_numbers[6]) {
  const Eigen::Vector3d rotation_vector(degrees_to_radians(six_numbers[0]), degrees_to_radians(six_numbers[1]),
                                        degrees_to_radians(six_numbers[2]));
  return rigid_transform_from_vector(rotation_vector,
                                     Eigen::Vector3d(six_numbers[3], six_numbers[4], six_numbers[5]));
}

RigidTransform technical_to_global(const UrpRecord& urp) {
  const double six[6] = {urp.rotation_vector.x(), urp.rotation_vector.y(), urp.rotation_vector.z(),
                         urp.position.x(),        urp.position.y(),        urp.position.z()};
  return technical_to_global(six);
}

namespace {

// The record of type Record for `code`, replaced or added (see trial.h).
template <class Record>
Record& record_for(Trial& trial, std::string_view code, std::string Record::*code_field) {
  if (code.empty() || !std::all_of(code.begin(), code.end(), [](unsigned char c) { return std::isalnum(c) != 0; })) {
    throw InputError("'" + std::string(code) + "': a PGD landmark or segment code is letters and digits");
  }
  // Rank of a record in the files' order; other records rank with CAL.
  const auto rank = [](const PgdRecord& record) { return std::holds_alternative<UrpRecord>(record) ? 1
                                                         : std::holds_alternative<DofRecord>(record) ? 2 : 0; };
  const int mine = rank(PgdRecord(Record{}));
  std::size_t insert_at = 0;
  for (std::size_t i = 0; i < trial.records.size(); ++i) {
    if (auto* record = std::get_if<Record>(&trial.records[i]); record && (*record).*code_field == code) return *record;
    if (rank(trial.records[i]) <= mine) insert_at = i + 1;
  }
  Record added;
  added.*code_field = std::string(code);
  added.header_fields = "-3 -2";
  return std::get<Record>(*trial.records.insert(trial.records.begin() + static_cast<std::ptrdiff_t>(insert_at), added));
}

void check_finite(const double* values, std::size_t count, std::string_view what) {
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) throw InputError(std::string(what) + ": number " + std::to_string(i + 1) + " is not finite");
  }
}

}  // namespace

void set_calibration_landmark(Trial& trial, std::string_view landmark, const Eigen::Vector3d& position) {
  check_finite(position.data(), 3, "CAL" + std::string(landmark));
  record_for<CalRecord>(trial, landmark, &CalRecord::landmark).position = position;
}

void set_reference_posture(Trial& trial, std::string_view segment, const Eigen::Vector3d& rotation_vector_degrees,
                           const Eigen::Vector3d& position) {
  check_finite(rotation_vector_degrees.data(), 3, "URP" + std::string(segment));
  check_finite(position.data(), 3, "URP" + std::string(segment));
  UrpRecord& urp = record_for<UrpRecord>(trial, segment, &UrpRecord::segment);
  urp.rotation_vector = rotation_vector_degrees;
  urp.position = position;
}

void set_dof(Trial& trial, std::string_view segment, double interval, std::vector<double> rows) {
  const std::string what = "DOF" + std::string(segment);
  if (rows.size() % 6 != 0) throw InputError(what + ": expected 6 numbers a frame, found " + std::to_string(rows.size()));
  if (!(interval > 0.0) || !std::isfinite(interval)) throw InputError(what + ": the interval between frames must be positive");
  check_finite(rows.data(), rows.size(), what);
  DofRecord& dof = record_for<DofRecord>(trial, segment, &DofRecord::segment);
  dof.interval = interval;
  if (dof.rows.size() == rows.size()) {
    std::copy(rows.begin(), rows.end(), dof.rows.begin());  // the same buffer: views of it stay valid
  } else {
    dof.rows = std::move(rows);
  }
}

}  // namespace vakhum
