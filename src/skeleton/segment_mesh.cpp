// §6.1: a segment drawn from its landmarks, as the convex hull of a small
// octahedron round each (see convex_hull.cpp).
#include "vakhum/skeleton/segment_mesh.h"

#include <string>

#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/surface/convex_hull.h"

namespace vakhum {

TriMesh segment_mesh(const LandmarkSet& landmarks, std::string_view segment, double landmark_radius) {
  if (landmarks.points.cols() == 0) {
    throw InputError("segment " + std::string(segment) + " (" + std::string(segment_name(segment)) +
                     "): no landmarks to draw it from");
  }
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(static_cast<std::size_t>(landmarks.points.cols()) * 6);
  for (Eigen::Index i = 0; i < landmarks.points.cols(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        Eigen::Vector3d corner = landmarks.points.col(i);
        corner[axis] += sign * landmark_radius;
        corners.push_back(corner);
      }
    }
  }
  return convex_hull(corners);
}

}  // namespace vakhum
