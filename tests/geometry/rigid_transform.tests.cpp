#include "vakhum/geometry/rigid_transform.h"

#include <gtest/gtest.h>

#include <random>

#include "vakhum/geometry/rotation_vector.h"

namespace vakhum {
namespace {

RigidTransform random_transform(std::mt19937_64& random) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return rigid_transform_from_vector(Eigen::Vector3d(u(random), u(random), u(random)) * 1.5,
                                     Eigen::Vector3d(u(random), u(random), u(random)) * 1000.0);
}

TEST(RigidTransform, inverse_undoes_the_transform) {
  std::mt19937_64 random(1);
  for (int i = 0; i < 100; ++i) {
    const RigidTransform t = random_transform(random);
    const Eigen::Vector3d p(12.5, -400.0, 3.25);
    EXPECT_LE((inverse(t)(t(p)) - p).norm(), 1e-10);
    const RigidTransform identity = compose(inverse(t), t);
    EXPECT_LE((identity.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_LE(identity.translation.norm(), 1e-10);
  }
}

TEST(RigidTransform, compose_applies_first_then_second) {
  std::mt19937_64 random(2);
  const RigidTransform a = random_transform(random);
  const RigidTransform b = random_transform(random);
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_LE((compose(b, a)(p) - b(a(p))).norm(), 1e-10);
}

TEST(RigidTransform, apply_moves_every_column) {
  std::mt19937_64 random(3);
  const RigidTransform t = random_transform(random);
  Eigen::Matrix3Xd points(3, 4);
  points << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  const Eigen::Matrix3Xd moved = apply(t, points);
  for (int k = 0; k < 4; ++k) EXPECT_LE((moved.col(k) - t(points.col(k))).norm(), 1e-12);
}

// ERRATA: Eq. 4 composed with Eq. 1 equals R_DOF A + d_DOF, for any
// technical-frame point set A.
TEST(RelativeMotion, eq4_after_eq1_equals_the_dof_pose) {
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> u(-300.0, 300.0);
  for (int i = 0; i < 200; ++i) {
    const RigidTransform technical_to_global_reference = random_transform(random);  // URP
    const RigidTransform technical_to_global_at_frame = random_transform(random);   // DOF_n
    const RigidTransform reference_to_frame =
        relative_motion(technical_to_global_at_frame, technical_to_global_reference);  // Eq. 5
    const Eigen::Vector3d a(u(random), u(random), u(random));
    const Eigen::Vector3d via_guide = reference_to_frame(technical_to_global_reference(a));  // Eq. 1, Eq. 4
    EXPECT_LE((via_guide - technical_to_global_at_frame(a)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace vakhum
