#pragma once
// The section of a triangle mesh by a plane: the contour polylines where
// the plane cuts the surface (guide Figure 1: a bone model shown with the
// CT slice through it; §3.2: both are in the CT frame, so the model's
// section is the bone's outline on the slice).
//
// Each triangle that the plane crosses gives one segment between points on
// two of its edges; segments are chained through the edges they share, so a
// closed (watertight) mesh gives closed contours. A vertex exactly on the
// plane is counted on the positive side (symbolic perturbation), so every
// crossing is found once and contours never branch; such a vertex is one
// point of its contour (its crossed edges all meet the plane there: no
// consecutive duplicates), and a plane that only touches a vertex gives no
// contour. Chaining follows shared
// vertex indices: a mesh whose triangles do not share vertices (an unwelded
// STL) gives one open contour per triangle.

#include <Eigen/Core>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct PlaneContour {
  std::vector<Eigen::Vector3d> points;  ///< on the plane, in order; at least 2, no two consecutive equal
  bool closed = false;                  ///< the last point joins the first (which is not repeated)
};

/// The contours of `mesh` on the plane through `point` with normal `normal`
/// (any length but zero). For a consistently oriented closed mesh each
/// contour runs counterclockwise seen from the side `normal` points to
/// around solid material. Throws InputError (io/parse_error.h) for a zero normal.
std::vector<PlaneContour> plane_section(const TriMesh& mesh, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

}  // namespace vakhum
