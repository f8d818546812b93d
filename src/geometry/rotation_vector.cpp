#include "vakhum/geometry/rotation_vector.h"

#include <cmath>

#include "vakhum/geometry/quaternion.h"

namespace vakhum {

Eigen::Matrix3d skew_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d a;
  a << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;   // Eq. 3
  return a;
}

Eigen::Matrix3d rotation_matrix_from_vector(const Eigen::Vector3d& rotation_vector) {
  const double t2 = rotation_vector.squaredNorm();
  const double t = std::sqrt(t2);
  // The two coefficients of Eq. 2, sin(t)/t and (1 - cos t)/t^2. Below
  // t = 1e-4 their Taylor series is exact to double precision; above, the
  // half-angle form 2 sin^2(t/2) avoids the cancellation in 1 - cos t.
  double sin_over_t;
  double one_minus_cos_over_t2;
  if (t < 1e-4) {
    sin_over_t = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    one_minus_cos_over_t2 = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    const double s = std::sin(0.5 * t);
    sin_over_t = std::sin(t) / t;
    one_minus_cos_over_t2 = 2.0 * s * s / t2;
  }
  const double cos_t = 1.0 - one_minus_cos_over_t2 * t2;
  return cos_t * Eigen::Matrix3d::Identity() + sin_over_t * skew_matrix(rotation_vector) +
         one_minus_cos_over_t2 * (rotation_vector * rotation_vector.transpose());  // Eq. 2
}

Eigen::Vector3d rotation_vector_from_matrix(const Eigen::Matrix3d& rotation) {
  // Through the unit quaternion (w, v) = (cos(t/2), sin(t/2) axis): the
  // angle t = 2 atan2(|v|, w) is well conditioned everywhere in [0, pi].
  const Eigen::Vector4d q = quaternion_from_matrix(rotation);  // w >= 0
  const Eigen::Vector3d v = q.tail<3>();
  const double s = v.norm();
  const double w = q[0];
  if (s < 1e-8) {
    // 2 atan2(s, w) / s = (2 / w) (1 - s^2 / (3 w^2) + ...)
    return v * (2.0 / w) * (1.0 - s * s / (3.0 * w * w));
  }
  return v * (2.0 * std::atan2(s, w) / s);
}

}  // namespace vakhum
