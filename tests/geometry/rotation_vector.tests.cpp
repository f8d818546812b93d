#include "vakhum/geometry/rotation_vector.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "../test_support/rotation_checks.h"
#include "vakhum/geometry/axis_rotation.h"
#include "vakhum/geometry/quaternion.h"

namespace vakhum {
namespace {

Eigen::Vector3d degrees(double x, double y, double z) {
  return {degrees_to_radians(x), degrees_to_radians(y), degrees_to_radians(z)};
}

TEST(RotationVector, guide_section_6_2_urprth_matches_the_printed_matrix) {
  Eigen::Matrix3d printed;
  printed << 0.9701, -0.0436, -0.2386, 0.0392, 0.9990, -0.0233, 0.2394, 0.0133, 0.9708;
  const Eigen::Vector3d theta = degrees(1.057835, -13.833795, 2.395315);
  // ERRATA: the third radian component is +0.0418 (the guide prints -0.0418).
  EXPECT_NEAR(theta.z(), 0.0418, 5e-5);
  test::expect_matrix_near(rotation_matrix_from_vector(theta), printed, 1e-4);
}

TEST(RotationVector, guide_section_6_3_dofrth174_matches_the_printed_matrix) {
  Eigen::Matrix3d printed;  // ERRATA: entry [1][0] is -0.1080
  printed << 0.9817, 0.0890, -0.1686, -0.1080, 0.9884, -0.1069, 0.1571, 0.1231, 0.9799;
  test::expect_matrix_near(rotation_matrix_from_vector(degrees(6.644667, -9.409499, -5.690935)), printed, 1e-4);
}

TEST(RotationVector, guide_section_6_4_r_ct_of_subject006) {
  const Eigen::Matrix3d r = rotation_matrix_from_vector(degrees(69.2822, -69.2822, 69.2822));
  // ERRATA: the small entries are +-2.93e-6 in double precision.
  Eigen::Matrix3d expected;
  const double e = 2.93e-6;
  expected << -e, -1, e, -e, -e, -1, 1, -e, -e;
  test::expect_matrix_near(r, expected, 1e-5);
  EXPECT_NEAR(r(0, 0), -2.93e-6, 0.01e-6);
}

TEST(RotationVector, zero_vector_gives_the_identity_exactly) {
  EXPECT_EQ(rotation_matrix_from_vector(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity());
  EXPECT_EQ(rotation_vector_from_matrix(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
}

TEST(RotationVector, tiny_angles_keep_full_relative_precision) {
  for (double t : {1e-300, 1e-20, 1e-12, 1e-8, 1e-6, 9.9e-5, 1.01e-4}) {
    const Eigen::Vector3d theta = Eigen::Vector3d(0.3, -0.5, 0.8).normalized() * t;
    const Eigen::Matrix3d r = rotation_matrix_from_vector(theta);
    // First order: R = I + A(theta); the off-diagonal entries carry theta.
    EXPECT_NEAR(r(2, 1), theta.x(), 1e-15 * t + t * t) << t;
    const Eigen::Vector3d back = rotation_vector_from_matrix(r);
    EXPECT_LE((back - theta).norm(), 1e-12 * t) << t;
  }
}

TEST(RotationVector, angles_near_pi_round_trip) {
  for (double gap : {1e-3, 1e-6, 1e-9}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
    const Eigen::Vector3d theta = axis * (pi - gap);
    const Eigen::Vector3d back = rotation_vector_from_matrix(rotation_matrix_from_vector(theta));
    EXPECT_LE((back - theta).norm(), 1e-9) << gap;
  }
  // Exactly pi about x: either sign is the same rotation.
  const Eigen::Vector3d back = rotation_vector_from_matrix(rotation_about_x(pi));
  EXPECT_NEAR(std::abs(back.x()), pi, 1e-12);
  EXPECT_NEAR(back.tail<2>().norm(), 0.0, 1e-12);
}

TEST(RotationVector, random_vectors_round_trip_to_1e_12) {
  std::mt19937_64 random(20261212);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, pi - 1e-3);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(component(random), component(random), component(random)).normalized();
    const Eigen::Vector3d theta = axis * angle(random);
    const Eigen::Matrix3d r = rotation_matrix_from_vector(theta);
    ASSERT_LE((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    ASSERT_NEAR(r.determinant(), 1.0, 1e-14);
    ASSERT_LE((rotation_vector_from_matrix(r) - theta).norm(), 1e-12) << theta.transpose();
  }
}

TEST(RotationVector, agrees_with_axis_rotations) {
  for (double a : {-2.5, -0.3, 0.7, 3.0}) {
    test::expect_matrix_near(rotation_matrix_from_vector({a, 0, 0}), rotation_about_x(a), 1e-15);
    test::expect_matrix_near(rotation_matrix_from_vector({0, a, 0}), rotation_about_y(a), 1e-15);
    test::expect_matrix_near(rotation_matrix_from_vector({0, 0, a}), rotation_about_z(a), 1e-15);
  }
}

TEST(AxisRotation, quarter_turns_are_exact) {
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  EXPECT_EQ(rotation_about_x(degrees_to_radians(-90)), expected);
  expected << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  EXPECT_EQ(rotation_about_z(degrees_to_radians(-90)), expected);
}

TEST(Quaternion, round_trips_and_handles_every_branch) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 5000; ++i) {
    Eigen::Vector4d q(normal(random), normal(random), normal(random), normal(random));
    q.normalize();
    if (q[0] < 0) q = -q;
    const Eigen::Matrix3d r = matrix_from_quaternion(q);
    ASSERT_LE((quaternion_from_matrix(r) - q).norm(), 1e-13);
  }
  // 180 degrees about each axis (trace -1): the non-trace branches.
  for (const Eigen::Matrix3d& r : {rotation_about_x(pi), rotation_about_y(pi), rotation_about_z(pi)}) {
    test::expect_matrix_near(matrix_from_quaternion(quaternion_from_matrix(r)), r, 1e-15);
  }
}

}  // namespace
}  // namespace vakhum
