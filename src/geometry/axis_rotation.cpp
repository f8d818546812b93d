#include "vakhum/geometry/axis_rotation.h"

#include <cmath>

namespace vakhum {

// Exact values at multiples of 90 degrees, so that the final rotations of
// the §7.3 table (Rot_X(-90), Rot_Z(-90)) hold exact zeros and ones.
static void exact_cos_sin(double angle, double& c, double& s) {
  const double quarter_turns = angle / (0.5 * 3.14159265358979323846);
  const double nearest = std::round(quarter_turns);
  if (std::abs(quarter_turns - nearest) < 1e-15) {
    const int k = static_cast<int>(std::fmod(std::fmod(nearest, 4.0) + 4.0, 4.0));
    constexpr double table_cos[4] = {1, 0, -1, 0};
    constexpr double table_sin[4] = {0, 1, 0, -1};
    c = table_cos[k];
    s = table_sin[k];
    return;
  }
  c = std::cos(angle);
  s = std::sin(angle);
}

Eigen::Matrix3d rotation_about_x(double angle) {
  double c, s;
  exact_cos_sin(angle, c, s);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotation_about_y(double angle) {
  double c, s;
  exact_cos_sin(angle, c, s);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_about_z(double angle) {
  double c, s;
  exact_cos_sin(angle, c, s);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

}  // namespace vakhum
