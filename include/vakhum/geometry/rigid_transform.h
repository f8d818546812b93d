#pragma once
// Rigid transforms p' = R p + d, the form of Eq. 1, Eq. 4 and Eq. 9.
// Name each transform after the frames it maps, source first:
//   RigidTransform technical_to_global = ...;   // URP, Eq. 1
//   RigidTransform reference_to_frame = ...;    // R_n, d_n, Eq. 5

#include <Eigen/Core>

namespace vakhum {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R, proper orthogonal
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< d, mm

  /// R p + d
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

/// A transform from a rotation vector (radians) and a translation (mm): the
/// six numbers of a URP or DOF row once the angles are in radians.
RigidTransform rigid_transform_from_vector(const Eigen::Vector3d& rotation_vector,
                                           const Eigen::Vector3d& translation);

/// (second o first): p -> second(first(p)).
RigidTransform compose(const RigidTransform& second, const RigidTransform& first);

/// The inverse transform: p -> R^T (p - d).
RigidTransform inverse(const RigidTransform& transform);

/// Applies the transform to the columns of a 3 x N point set.
/// @param[in] points  3 by N matrix, one point per column (the guide's A)
/// @return 3 by N matrix R A + d
Eigen::Matrix3Xd apply(const RigidTransform& transform, const Eigen::Matrix3Xd& points);

/// Eq. 5: the motion from the reference posture to frame n,
///   R_n = R_DOF,n R_URP^T,   d_n = -R_n d_URP + d_DOF,n.
/// Both arguments map the segment's technical frame to the global frame,
/// one in the upright reference posture (URP), one at frame n (DOF).
/// @return reference_to_frame, so that A_ref,n = R_n A_ref + d_n (Eq. 4)
RigidTransform relative_motion(const RigidTransform& technical_to_global_at_frame,
                               const RigidTransform& technical_to_global_reference);

}  // namespace vakhum
