#pragma once
// What the writers' tests (glTF, X3D) share to check a file against values
// computed in the test: the guide's §6.2-6.3 trial with the thigh's
// landmarks, the PGD segment of each H-Anim joint, Eq. 5 of a trial's
// segment from its numbers, the angle between two rotations (without the
// library's rotation code).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../kinematics/guide_example.h"
#include "../landmarks/guide_tables.h"
#include "../test_support/reference_kinematics.h"
#include "vakhum/kinematics/pgd.h"

namespace vakhum::test {

/// The §6.2-6.3 PGD of tests/data with the right thigh's measured landmarks
/// of Table 4 (body 2, status 1) as its CAL records: the CAL records of "a
/// typical PGD file" (§7.1).
inline Trial guide_trial_with_thigh_landmarks() {
  std::string text = test::guide_example_pgd();
  for (const LandmarkRow& row : test::guide_table(4).rows) {
    if (row.body != 2 || row.status != 1) continue;
    std::ostringstream cal;
    cal.precision(15);
    cal << "!CAL" << row.name << "\n" << row.position.x() << " " << row.position.y() << " " << row.position.z() << "\n";
    text += cal.str();
  }
  return parse_pgd(text, "guide.pgd");
}

/// The right thigh's measured landmarks of Table 4 (technical frame, mm).
inline std::vector<Eigen::Vector3d> guide_thigh_landmarks() {
  std::vector<Eigen::Vector3d> points;
  for (const LandmarkRow& row : test::guide_table(4).rows) {
    if (row.body == 2 && row.status == 1) points.push_back(row.position);
  }
  return points;
}

/// H-Anim joint -> the PGD segment that drives it (docs/animation.md).
inline const std::map<std::string, std::string>& joint_segments() {
  static const std::map<std::string, std::string> segments = {
      {"HumanoidRoot", "IPE"}, {"sacroiliac", "IPE"}, {"r_hip", "RTH"},  {"r_knee", "RSH"},
      {"r_ankle", "RFO"},      {"l_hip", "LTH"},      {"l_knee", "LSH"}, {"l_ankle", "LFO"}};
  return segments;
}

/// Eq. 5 of `segment` at 0-based `frame`, from the URP and DOF numbers of
/// `trial` (reference_kinematics.h); std::invalid_argument without them.
inline ReferencePose trial_eq5_pose(const Trial& trial, const std::string& segment, std::size_t frame) {
  const UrpRecord* urp = find_urp(trial, segment);
  const DofRecord* dof = find_dof(trial, segment);
  if (urp == nullptr || dof == nullptr || frame >= dof->frame_count()) {
    throw std::invalid_argument("no URP and DOF numbers of " + segment + " at frame " + std::to_string(frame + 1));
  }
  const double urp_numbers[6] = {urp->rotation_vector.x(), urp->rotation_vector.y(), urp->rotation_vector.z(),
                                 urp->position.x(),        urp->position.y(),        urp->position.z()};
  return eq5_pose(urp_numbers, dof->rows.data() + 6 * frame);
}

/// Degrees between two rotations: acos((trace(aᵀ b) - 1) / 2).
inline double angle_degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

}  // namespace vakhum::test
