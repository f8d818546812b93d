#pragma once
// Hexahedra of known shape for the element tests (fe/element_geometry.h).

#include "vakhum/fe/element_geometry.h"

namespace vakhum::test {

/// A square frustum: bottom a x a at z = 0, top b x b at z = h, centred.
inline Hexa8Corners frustum(double a, double b, double h) {
  const double p = a / 2, q = b / 2;
  return {Eigen::Vector3d(-p, -p, 0), {p, -p, 0}, {p, p, 0}, {-p, p, 0},
          Eigen::Vector3d(-q, -q, h), {q, -q, h}, {q, q, h}, {-q, q, h}};
}

}  // namespace vakhum::test
