#include "vakhum/fe/align_fe_mesh.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "vakhum/io/parse_error.h"

namespace vakhum {

FeMesh align_fe_mesh(const FeMesh& mesh, const Eigen::Matrix4d& matrix, const std::string& context) {
  const double det = matrix.topLeftCorner<3, 3>().determinant();
  if (!(det > 0)) {
    throw InputError(context + ": the alignment's rotation part has determinant " + std::to_string(det) +
                     ": a mirror or a collapse would turn every element inside out");
  }
  FeMesh aligned = mesh;
  for (Eigen::Vector3d& node : aligned.nodes) node = (matrix * node.homogeneous()).head<3>();
  return aligned;
}

}  // namespace vakhum
