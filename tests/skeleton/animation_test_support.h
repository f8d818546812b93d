#pragma once
// What the animation tests share: the example trial's animation, a trial
// with records removed, the angle between two rotations, a small posed bone.

#include <Eigen/Geometry>
#include <algorithm>
#include <string_view>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/skeleton/animation.h"

namespace vakhum::test {

/// The example trial without the URP and DOF records of `segment`.
inline Trial trial_without(std::string_view segment) {
  Trial trial = example_trial();
  std::erase_if(trial.records, [&](const PgdRecord& record) {
    if (const auto* urp = std::get_if<UrpRecord>(&record)) return urp->segment == segment;
    if (const auto* dof = std::get_if<DofRecord>(&record)) return dof->segment == segment;
    return false;
  });
  return trial;
}

/// A unit-ish tetrahedron bone at `where` (mm), moving with `segment`.
inline PosedBone tetrahedron_bone(std::string name, std::string segment, const Eigen::Vector3d& where) {
  PosedBone bone{std::move(name), std::move(segment), {}};
  bone.mesh.vertices = {where, where + Eigen::Vector3d(20, 0, 0), where + Eigen::Vector3d(0, 20, 0),
                        where + Eigen::Vector3d(0, 0, 20)};
  bone.mesh.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return bone;
}

}  // namespace vakhum::test
