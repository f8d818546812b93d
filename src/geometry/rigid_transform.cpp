#include "vakhum/geometry/rigid_transform.h"

#include "vakhum/geometry/rotation_vector.h"

namespace vakhum {

RigidTransform rigid_transform_from_vector(const Eigen::Vector3d& rotation_vector,
                                           const Eigen::Vector3d& translation) {
  return {rotation_matrix_from_vector(rotation_vector), translation};
}

RigidTransform compose(const RigidTransform& second, const RigidTransform& first) {
  return {second.rotation * first.rotation, second.rotation * first.translation + second.translation};
}

RigidTransform inverse(const RigidTransform& transform) {
  const Eigen::Matrix3d rt = transform.rotation.transpose();
  return {rt, -(rt * transform.translation)};
}

Eigen::Matrix3Xd apply(const RigidTransform& transform, const Eigen::Matrix3Xd& points) {
  return (transform.rotation * points).colwise() + transform.translation;
}

RigidTransform relative_motion(const RigidTransform& technical_to_global_at_frame,
                               const RigidTransform& technical_to_global_reference) {
  RigidTransform reference_to_frame;
  reference_to_frame.rotation =
      technical_to_global_at_frame.rotation * technical_to_global_reference.rotation.transpose();  // Eq. 5
  reference_to_frame.translation = -(reference_to_frame.rotation * technical_to_global_reference.translation) +
                                   technical_to_global_at_frame.translation;  // Eq. 5
  return reference_to_frame;
}

}  // namespace vakhum
