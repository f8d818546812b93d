#pragma once
// Rotations compared: matrices entry by entry (each entry named in the
// failure), and the angle between two rotations.
//
//   test::expect_matrix_near(rotation_matrix(theta), printed, 5e-5);
//   EXPECT_LT(test::angle_between_degrees(smoothed, truth), 0.5);

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "vakhum/geometry/rotation_vector.h"

namespace vakhum::test {

inline void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double tolerance) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(actual(i, j), expected(i, j), tolerance) << "entry " << i << "," << j;
}

/// Degrees between two rotations.
inline double angle_between_degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return radians_to_degrees(rotation_vector_from_matrix(a.transpose() * b).norm());
}

}  // namespace vakhum::test
