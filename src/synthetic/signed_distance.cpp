#include "vakhum/synthetic/signed_distance.h"

#include <algorithm>
#include <cmath>

#include "vakhum/geometry/point_triangle_distance.h"

namespace vakhum::synthetic {

double sphere_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double radius) {
  return (p - centre).norm() - radius;
}

double round_cone_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra,
                           double rb) {
  // In the plane of the axis and p: h along the axis from a, q >= 0 across
  // it. The straight part of the outline touches both caps; its outward
  // normal is n = (sin f, cos f) with sin f = (ra - rb) / length, and its
  // direction t = (cos f, -sin f). Along t, a's tangent point sits at s = 0
  // and b's at s = length cos f: before the first, the cap at a is nearest;
  // past the second, the cap at b.
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (length <= std::abs(ra - rb)) {  // one sphere holds the other
    return ra >= rb ? sphere_distance(p, a, ra) : sphere_distance(p, b, rb);
  }
  const Eigen::Vector3d u = axis / length;
  const double h = (p - a).dot(u);
  const double q = ((p - a) - h * u).norm();
  const double sine = (ra - rb) / length;
  const double cosine = std::sqrt(1.0 - sine * sine);
  const double s = h * cosine - q * sine;
  if (s < 0.0) return std::sqrt(h * h + q * q) - ra;
  if (s > length * cosine) return std::sqrt((h - length) * (h - length) + q * q) - rb;
  return h * sine + q * cosine - ra;
}

double ellipsoid_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii) {
  const Eigen::Vector3d local = p - centre;
  const double k0 = local.cwiseQuotient(radii).norm();
  const double k1 = local.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 < 1e-12) return -radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double plate_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c, double half_thickness) {
  return std::sqrt(squared_distance_to_triangle(p, a, b, c)) - half_thickness;
}

double smooth_union(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double smooth_subtraction(double a, double b, double k) { return -smooth_union(-a, b, k); }

}  // namespace vakhum::synthetic
