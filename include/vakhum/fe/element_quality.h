#pragma once
// The hexahedron's scaled Jacobian, as Verdict defines it (C. J. Stimpson,
// C. D. Ernst, P. Knupp, P. P. Pebay, D. Thompson, "The Verdict Geometric
// Quality Library", Sandia report SAND2007-1751, 2007, §6.13 "Hexahedral
// scaled Jacobian"; the function hex_scaled_jacobian of Verdict, which
// VTK's vtkMeshQuality::HexScaledJacobian calls).
//
// Verdict evaluates nine frames and returns the smallest of
//   det[a b c] / (|a| |b| |c|)
// over them:
//   - at each corner k, the three edges leaving it, in the order that makes
//     a right-handed frame for a positive element (corner 0: 1-0, 3-0, 4-0;
//     corner 1: 2-1, 0-1, 5-1; ...; corner 7: 6-7, 4-7, 3-7). That frame is
//     the Jacobian matrix of the trilinear map at that corner (element_
//     geometry.h) up to the order of its columns, which changes neither the
//     determinant nor the lengths;
//   - at the centre, the three "principal axes", the sums of the four
//     parallel edges in each parametric direction (Verdict's calc_hex_efg),
//     which are 4 times the columns of the Jacobian matrix at (1/2, 1/2, 1/2).
// A cuboid of any proportions gives 1, a corner where two edges are
// parallel gives 0, an inverted corner a negative value; the range is
// [-1, 1].
//
// One difference: where an edge (or a principal axis) has zero length,
// Verdict returns its "huge" value, DBL_MAX, which would make a collapsed
// element look best; hexa8_scaled_jacobian returns 0 there (no volume).

#include "vakhum/fe/element_geometry.h"

namespace vakhum {

/// The scaled Jacobian of a hexa8 in FeMesh's node order: the minimum over
/// the 8 corners and the centre (see top of file); 1 for a cuboid, <= 0
/// for a degenerate or inverted element.
double hexa8_scaled_jacobian(const Hexa8Corners& corners);

/// The smallest determinant of the Jacobian matrix at the 8 corners (mm^3;
/// a cube of side h gives h^3). Positive at every corner is the check that
/// FE codes make for a valid (not inverted) linear hexahedron: necessary
/// for det J > 0 everywhere, and sufficient for the near-parallelepiped
/// elements of a grid mesh.
double hexa8_min_corner_determinant(const Hexa8Corners& corners);

}  // namespace vakhum
