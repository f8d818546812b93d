#pragma once
// Rotation vector <-> rotation matrix, guide §6.2, Eq. 2 and Eq. 3
// (Spoor & Veldpaus, "Rigid body motion calculated from spatial coordinates
// of markers", J. Biomech. 13, 391-393, 1980).
//
// A rotation vector theta = angle * unit_axis, angle in radians. The PGD
// files store it in degrees; convert with degrees_to_radians() first.

#include <Eigen/Core>

namespace vakhum {

/// Eq. 2: R(theta) = cos(t) I + sin(t)/t A(theta) + (1 - cos(t))/t^2 theta theta^T,
/// with t = |theta| and A(theta) the skew matrix of Eq. 3.
/// Accurate to machine precision for every angle, including t -> 0
/// (series expansion, no division by zero) and t near pi.
/// @param[in] rotation_vector  3-vector, radians
/// @return 3x3 proper orthogonal matrix
Eigen::Matrix3d rotation_matrix_from_vector(const Eigen::Vector3d& rotation_vector);

/// Inverse of Eq. 2: the rotation vector with angle in [0, pi] of a rotation
/// matrix. Accurate near 0 and near pi (computed through the quaternion).
/// At exactly pi either of the two opposite vectors may be returned.
/// @param[in] rotation  3x3 rotation matrix (orthogonality is assumed)
/// @return rotation vector, radians
Eigen::Vector3d rotation_vector_from_matrix(const Eigen::Matrix3d& rotation);

/// Eq. 3: the skew-symmetric matrix A(theta), so that A(theta) v = theta x v.
Eigen::Matrix3d skew_matrix(const Eigen::Vector3d& v);

constexpr double pi = 3.14159265358979323846;
constexpr double degrees_to_radians(double degrees) { return degrees * (pi / 180.0); }
constexpr double radians_to_degrees(double radians) { return radians * (180.0 / pi); }

}  // namespace vakhum
