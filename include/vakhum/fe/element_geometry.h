#pragma once
// The geometry of the linear solid elements on their parametric cell, the
// one set of shape functions that meshing, quality and material mapping
// share (guide chapter IV).
//
// The hexahedron is the trilinear map of the unit cube [0,1]^3 (BONEMAT
// integrates on it: r, s, t = 1/2n, 3/2n, ...): corner k of FeMesh's hexa8
// order sits at
//   0 (0,0,0)  1 (1,0,0)  2 (1,1,0)  3 (0,1,0)
//   4 (0,0,1)  5 (1,0,1)  6 (1,1,1)  7 (0,1,1)
// and x(r,s,t) = sum_k N_k(r,s,t) x_k with N_k the products of r or 1-r,
// s or 1-s, t or 1-t (Zienkiewicz & Taylor, The Finite Element Method,
// vol. 1, §8.7). The tetrahedron is the affine map of the unit simplex
// r, s, t >= 0, r + s + t <= 1: x = x0 + r (x1-x0) + s (x2-x0) + t (x3-x0).

#include <Eigen/Core>
#include <Eigen/LU>  // Matrix3d::determinant() of hexa8_jacobian's result, defined there
#include <array>

namespace vakhum {

using Hexa8Corners = std::array<Eigen::Vector3d, 8>;
using Tetra4Corners = std::array<Eigen::Vector3d, 4>;

/// The 8 trilinear shape functions at (r, s, t) in [0,1]^3; they sum to 1.
std::array<double, 8> hexa8_shape(const Eigen::Vector3d& rst);

/// The point x(r, s, t) of the hexahedron.
Eigen::Vector3d hexa8_point(const Hexa8Corners& corners, const Eigen::Vector3d& rst);

/// The Jacobian matrix dx/d(r,s,t) at (r, s, t): its columns are dx/dr,
/// dx/ds, dx/dt. Its determinant is the volume scale there (positive for a
/// hexahedron in FeMesh's order); a unit cube of side h gives h^3.
Eigen::Matrix3d hexa8_jacobian(const Hexa8Corners& corners, const Eigen::Vector3d& rst);

/// The volume, exact for any trilinear hexahedron (2 x 2 x 2 Gauss points
/// integrate det J, a polynomial of degree 2 in each of r, s, t, exactly).
/// Negative where the element is inverted.
double hexa8_volume(const Hexa8Corners& corners);

/// The signed volume of a tetrahedron, positive in FeMesh's order (0-1-2
/// counter-clockwise seen from 3); det J of the affine map is 6 times it.
double tetra4_volume(const Tetra4Corners& corners);

}  // namespace vakhum
