#pragma once
// Elementary rotations about the coordinate axes, right-handed, angle in
// radians: Rot_X, Rot_Y, Rot_Z of the §7.3 summary table.

#include <Eigen/Core>

namespace vakhum {

Eigen::Matrix3d rotation_about_x(double angle);
Eigen::Matrix3d rotation_about_y(double angle);
Eigen::Matrix3d rotation_about_z(double angle);

}  // namespace vakhum
