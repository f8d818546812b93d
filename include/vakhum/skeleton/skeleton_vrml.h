#pragma once
// The "final users" full skeleton of guide §5.1: one VRML97 file that
// Inlines every bone file, the upper dataset as it is and the lower dataset
// inside a Transform that carries C_low->up (alignment.h), so that the bone
// files stay untouched in their CT frames.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "vakhum/skeleton/alignment.h"

namespace vakhum {

/// The fields of a VRML97 Transform (ISO/IEC 14772-1 §6.52, center 0):
///   p' = T R SR S SR^-1 p.
struct VrmlTransformFields {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotation{0, 0, 1, 0};  ///< unit axis, angle (radians)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector4d scale_orientation{0, 0, 1, 0};
};

/// The Transform of a homogeneous matrix. Rigid: the rotation as an axis
/// and an angle (rotation_vector_from_matrix), scale 1. Otherwise the polar
/// decomposition L = Q P, P = V S V^T: rotation Q, scaleOrientation V,
/// scale S, which carries any L with det L > 0 exactly (shears included).
/// A mirror or a singular L (det <= 0) has no Transform with positive
/// scales: InputError.
VrmlTransformFields vrml_transform_fields(const Eigen::Matrix4d& matrix, bool rigid);

struct SkeletonVrmlOptions {
  bool allow_nonrigid = false;  ///< accept a C that is not a rotation + translation
};

/// Writes `output`: the upper bones Inlined as they are, the lower ones in
/// a Transform carrying C. Bone files that are not VRML (STL, SURF, OBJ,
/// PLY) are converted into `<output stem>_bones/<stem>.wrl` next to
/// `output`; Inline urls are relative to `output`'s folder. Checks every
/// input (rigidity of C unless allowed, existence and format of every
/// file) before it writes anything; the files are committed together
/// (OutputSet, io/atomic_output.h): on any error none is written.
/// @return the files written, `output` last
std::vector<std::filesystem::path> write_skeleton_vrml(const std::vector<std::filesystem::path>& up,
                                                       const std::vector<std::filesystem::path>& low,
                                                       const Alignment& alignment,
                                                       const std::filesystem::path& output,
                                                       const SkeletonVrmlOptions& options = {});

}  // namespace vakhum
