#include "vakhum/fe/element_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/LU>  // determinant()

#include "../test_support/hexa8_shapes.h"

namespace vakhum {
namespace {

TEST(ElementGeometry, shape_functions_sum_to_one_and_pick_their_corner) {
  const std::array<double, 8> n = hexa8_shape({0.3, 0.7, 0.2});
  double sum = 0;
  for (double v : n) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  const std::array<double, 8> at_corner_6 = hexa8_shape({1, 1, 1});
  for (int k = 0; k < 8; ++k) EXPECT_EQ(at_corner_6[k], k == 6 ? 1.0 : 0.0);
}

TEST(ElementGeometry, a_cube_of_side_h_has_det_j_h_cubed_everywhere) {
  const Hexa8Corners cube = test::frustum(2.5, 2.5, 2.5);
  EXPECT_NEAR(hexa8_jacobian(cube, {0.1, 0.9, 0.4}).determinant(), 2.5 * 2.5 * 2.5, 1e-12);
  EXPECT_NEAR(hexa8_volume(cube), 2.5 * 2.5 * 2.5, 1e-12);
  EXPECT_TRUE(hexa8_point(cube, {0.5, 0.5, 0.5}).isApprox(Eigen::Vector3d(0, 0, 1.25)));
}

TEST(ElementGeometry, the_volume_of_a_frustum_is_the_prismatoid_formula) {
  // V = h/3 (a^2 + ab + b^2), the frustum of a square pyramid.
  EXPECT_NEAR(hexa8_volume(test::frustum(4, 2, 3)), 3.0 / 3.0 * (16 + 8 + 4), 1e-12);
}

TEST(ElementGeometry, an_inverted_hexahedron_has_a_negative_volume) {
  Hexa8Corners cube = test::frustum(1, 1, 1);
  std::swap(cube[1], cube[3]);
  std::swap(cube[5], cube[7]);
  EXPECT_NEAR(hexa8_volume(cube), -1.0, 1e-12);
}

TEST(ElementGeometry, the_tetrahedron_volume_is_a_sixth_of_its_box) {
  EXPECT_NEAR(tetra4_volume({Eigen::Vector3d(0, 0, 0), {2, 0, 0}, {0, 3, 0}, {0, 0, 4}}), 4.0, 1e-15);
  EXPECT_NEAR(tetra4_volume({Eigen::Vector3d(0, 0, 0), {0, 3, 0}, {2, 0, 0}, {0, 0, 4}}), -4.0, 1e-15);
}

}  // namespace
}  // namespace vakhum
