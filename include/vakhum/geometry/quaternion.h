#pragma once
// Rotation matrix <-> unit quaternion. Quaternions are stored as
// Eigen::Vector4d (w, x, y, z), scalar first, the VRML/H-Anim and glTF
// writers reorder them as their format requires.

#include <Eigen/Core>

namespace vakhum {

/// Unit quaternion (w, x, y, z) with w >= 0 of a rotation matrix
/// (Shepperd's method: the largest of the four squared components is taken
/// first, so the result is accurate for every rotation).
Eigen::Vector4d quaternion_from_matrix(const Eigen::Matrix3d& rotation);

/// Rotation matrix of a quaternion (w, x, y, z); it is normalised first.
Eigen::Matrix3d matrix_from_quaternion(const Eigen::Vector4d& quaternion);

}  // namespace vakhum
