#pragma once
// The guide's Eq. 1, 2-3 and 5 written out again, directly from the text of
// §6.2-6.3, without the library's geometry code: the writers' tests compare
// what a file holds with values computed here from the PGD numbers, so
// that a writer is never checked against the library that fed it.

#include <Eigen/Core>
#include <cmath>

namespace vakhum::test {

/// Eq. 2-3: R(θ) = cos θ I + (sin θ / θ) A(θ) + ((1 - cos θ) / θ²) θ θᵀ, θ in degrees.
inline Eigen::Matrix3d eq2_rotation_degrees(const Eigen::Vector3d& theta_degrees) {
  const Eigen::Vector3d t = theta_degrees * (3.14159265358979323846 / 180.0);
  const double angle = std::sqrt(t.dot(t));
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d a;      // Eq. 3
  a << 0, -t.z(), t.y(),  //
      t.z(), 0, -t.x(),   //
      -t.y(), t.x(), 0;
  return std::cos(angle) * Eigen::Matrix3d::Identity() + std::sin(angle) / angle * a +
         (1 - std::cos(angle)) / (angle * angle) * t * t.transpose();
}

/// A pose: p -> rotation p + translation.
struct ReferencePose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

/// A PGD line of 6 numbers (rotation vector in degrees, then position in mm) as a pose.
inline ReferencePose pgd_pose(const double* six) {
  return {eq2_rotation_degrees(Eigen::Vector3d(six[0], six[1], six[2])), Eigen::Vector3d(six[3], six[4], six[5])};
}

/// Eq. 5: R_n = R_DOF,n R_URPᵀ, d_n = -R_n d_URP + d_DOF,n.
inline ReferencePose eq5_pose(const double* urp, const double* dof) {
  const ReferencePose u = pgd_pose(urp), d = pgd_pose(dof);
  ReferencePose n;
  n.rotation = d.rotation * u.rotation.transpose();
  n.translation = -n.rotation * u.translation + d.translation;
  return n;
}

}  // namespace vakhum::test
