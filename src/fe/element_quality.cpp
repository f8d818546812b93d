// Verdict's hexahedral scaled Jacobian (Stimpson et al. 2007, SAND2007-1751,
// §6.13); the definition and the one difference are in element_quality.h.
#include "vakhum/fe/element_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace vakhum {
namespace {

// The three neighbours of each corner along the edges, ordered so that
// (n0 - k, n1 - k, n2 - k) is right-handed in a positive element; these
// are the frames Verdict lists as J(0,0,0), J(1,0,0), ...
constexpr int corner_edges[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                    {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

// det[a b c] / (|a| |b| |c|); 0 when a vector has no length.
double scaled_determinant(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double lengths = std::sqrt(a.squaredNorm() * b.squaredNorm() * c.squaredNorm());
  if (!(lengths > 0)) return 0.0;
  return a.dot(b.cross(c)) / lengths;
}

}  // namespace

double hexa8_scaled_jacobian(const Hexa8Corners& corners) {
  // The centre's principal axes: the sums of the four edges along r, s and
  // t (4 times the columns of hexa8_jacobian at (1/2, 1/2, 1/2), written
  // out because this runs for every node move of hex_mesh).
  const Hexa8Corners& p = corners;
  const Eigen::Vector3d r = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Eigen::Vector3d s = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Eigen::Vector3d t = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  double smallest = scaled_determinant(r, s, t);
  for (int k = 0; k < 8; ++k) {
    const int* n = corner_edges[k];
    smallest = std::min(smallest, scaled_determinant(corners[n[0]] - corners[k], corners[n[1]] - corners[k],
                                                     corners[n[2]] - corners[k]));
  }
  return smallest;
}

double hexa8_min_corner_determinant(const Hexa8Corners& corners) {
  double smallest = 0;
  for (int k = 0; k < 8; ++k) {
    const int* n = corner_edges[k];
    const double det = (corners[n[0]] - corners[k]).dot((corners[n[1]] - corners[k]).cross(corners[n[2]] - corners[k]));
    smallest = k == 0 ? det : std::min(smallest, det);
  }
  return smallest;
}

}  // namespace vakhum
