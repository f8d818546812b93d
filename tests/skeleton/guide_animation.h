#pragma once
// What the writers' tests (glTF, X3D) share to check a file against values
// computed in the test: the guide's §6.2-6.3 trial with the thigh's
// landmarks, the PGD segment of each H-Anim joint, the angle between two
// rotations (without the library's rotation code).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "../kinematics/guide_example.h"
#include "../landmarks/guide_tables.h"
#include "vakhum/kinematics/pgd.h"

namespace vakhum::test {

/// The §6.2-6.3 PGD of tests/data with the right thigh's measured landmarks
/// of Table 4 (body 2, status 1) as its CAL records: the CAL records of "a
/// typical PGD file" (§7.1).
inline Trial guide_trial_with_thigh_landmarks() {
  std::string text = testing::guide_example_pgd();
  for (const LandmarkRow& row : testing::guide_table(4).rows) {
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
  for (const LandmarkRow& row : testing::guide_table(4).rows) {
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

/// Degrees between two rotations: acos((trace(aᵀ b) - 1) / 2).
inline double angle_degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

}  // namespace vakhum::test
