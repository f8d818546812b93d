#pragma once
// The lower meshes registered to the upper ones (guide chapter IV: "the
// meshes of the lower dataset ... registered with C_low->up", §5): every
// node moved by the alignment matrix of chapter V (skeleton/alignment.h),
// elements, ids and materials unchanged.

#include <Eigen/Core>
#include <string>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// `mesh` with each node x replaced by C x (C a 4 x 4 homogeneous matrix,
/// mm). InputError, naming `context` (the alignment file), for a matrix
/// whose linear part has a determinant <= 0: it would turn every element
/// inside out (C_low->up is a rotation; skeleton/alignment.h checks that).
FeMesh align_fe_mesh(const FeMesh& mesh, const Eigen::Matrix4d& matrix, const std::string& context);

}  // namespace vakhum
