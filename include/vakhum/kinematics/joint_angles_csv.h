#pragma once
// The joint angles of a trial as CSV (`vakhum pgd angles -o`):
//   frame,time,side,joint,flexion,adduction,rotation
// frame from 1, time in s from 0 (as `pgd pose` and `pgd simulate`), side
// `right` / `left`, joint `hip` / `knee` / `ankle`, angles in degrees with 6
// decimals, signs of kinematics/jcs_angles.h. One row per frame, side and
// joint: frame by frame, in the order of JointAngles::series.

#include <filesystem>
#include <string>

#include "vakhum/kinematics/joint_angles.h"

namespace vakhum {

/// The CSV text, header line included.
std::string format_joint_angles_csv(const JointAngles& angles);

/// Writes format_joint_angles_csv(angles) atomically.
void write_joint_angles_csv(const std::filesystem::path& path, const JointAngles& angles);

}  // namespace vakhum
