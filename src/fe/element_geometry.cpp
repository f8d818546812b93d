#include "vakhum/fe/element_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace vakhum {

namespace {

// The parametric corner of each hexa8 node (element_geometry.h).
constexpr int corner_rst[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// r where the corner's coordinate is 1, 1 - r where it is 0.
double factor(int corner, double r) { return corner == 1 ? r : 1.0 - r; }
double factor_derivative(int corner) { return corner == 1 ? 1.0 : -1.0; }

}  // namespace

std::array<double, 8> hexa8_shape(const Eigen::Vector3d& rst) {
  std::array<double, 8> n{};
  for (int k = 0; k < 8; ++k) {
    n[k] = factor(corner_rst[k][0], rst.x()) * factor(corner_rst[k][1], rst.y()) * factor(corner_rst[k][2], rst.z());
  }
  return n;
}

Eigen::Vector3d hexa8_point(const Hexa8Corners& corners, const Eigen::Vector3d& rst) {
  const std::array<double, 8> n = hexa8_shape(rst);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k) x += n[k] * corners[k];
  return x;
}

Eigen::Matrix3d hexa8_jacobian(const Hexa8Corners& corners, const Eigen::Vector3d& rst) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const int* c = corner_rst[k];
    const double dr = factor_derivative(c[0]) * factor(c[1], rst.y()) * factor(c[2], rst.z());
    const double ds = factor(c[0], rst.x()) * factor_derivative(c[1]) * factor(c[2], rst.z());
    const double dt = factor(c[0], rst.x()) * factor(c[1], rst.y()) * factor_derivative(c[2]);
    j.col(0) += dr * corners[k];
    j.col(1) += ds * corners[k];
    j.col(2) += dt * corners[k];
  }
  return j;
}

double hexa8_volume(const Hexa8Corners& corners) {
  // Gauss-Legendre, 2 points on [0,1]: 1/2 -+ 1/(2 sqrt 3), weights 1/2.
  const double g = 0.5 / std::sqrt(3.0);
  const double points[2] = {0.5 - g, 0.5 + g};
  double volume = 0;
  for (const double r : points) {
    for (const double s : points) {
      for (const double t : points) volume += hexa8_jacobian(corners, {r, s, t}).determinant();
    }
  }
  return volume / 8.0;
}

double tetra4_volume(const Tetra4Corners& corners) {
  return (corners[1] - corners[0]).cross(corners[2] - corners[0]).dot(corners[3] - corners[0]) / 6.0;
}

}  // namespace vakhum
