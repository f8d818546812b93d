#include "vakhum/kinematics/trial.h"

#include <algorithm>

#include "vakhum/geometry/rotation_vector.h"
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

}  // namespace vakhum
