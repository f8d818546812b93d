#include "vakhum/geometry/point_triangle_distance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <set>

namespace vakhum {
namespace {

// A reference by another route: the projection onto the plane when it
// falls inside, otherwise the closest of the three sides.
Eigen::Vector3d reference_closest(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const auto on_segment = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& e) -> Eigen::Vector3d {
    const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
    return s + t * (e - s);
  };
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n * n.dot(p - a);
  const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
                      n.dot((a - c).cross(q - c)) >= 0;
  if (inside) return q;
  Eigen::Vector3d best = on_segment(a, b);
  for (const Eigen::Vector3d& x : {on_segment(b, c), on_segment(c, a)}) {
    if ((x - p).squaredNorm() < (best - p).squaredNorm()) best = x;
  }
  return best;
}

// Which of the 7 Voronoi regions the closest point x lies in: 0-2 vertex
// a, b, c; 3-5 edge ab, bc, ca; 6 face.
int region_of(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double area = (b - a).cross(c - a).norm();
  const double u = (b - x).cross(c - x).norm() / area;  // weight of a
  const double v = (c - x).cross(a - x).norm() / area;  // weight of b
  const double w = (a - x).cross(b - x).norm() / area;  // weight of c
  const double eps = 1e-9;
  if (v < eps && w < eps) return 0;
  if (u < eps && w < eps) return 1;
  if (u < eps && v < eps) return 2;
  if (w < eps) return 3;
  if (u < eps) return 4;
  if (v < eps) return 5;
  return 6;
}

TEST(ClosestPointOnTriangle, agrees_with_a_projection_and_sides_reference_in_all_seven_regions) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  const auto point = [&] { return Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random)); };
  std::set<int> regions;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d a = point(), b = point(), c = point(), p = point();
    if ((b - a).cross(c - a).norm() < 0.5) continue;  // keep the reference well conditioned
    const Eigen::Vector3d x = closest_point_on_triangle(p, a, b, c);
    const Eigen::Vector3d expected = reference_closest(p, a, b, c);
    ASSERT_NEAR((x - p).norm(), (expected - p).norm(), 1e-9) << "trial " << trial;
    ASSERT_LT((x - expected).norm(), 1e-7) << "trial " << trial;
    EXPECT_NEAR(squared_distance_to_triangle(p, a, b, c), (x - p).squaredNorm(), 1e-12);
    regions.insert(region_of(x, a, b, c));
  }
  EXPECT_EQ(regions, (std::set<int>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(ClosestPointOnTriangle, returns_each_region_s_point_for_a_right_triangle) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 2}, a, b, c), a);
  EXPECT_EQ(closest_point_on_triangle({2, -0.5, 1}, a, b, c), b);
  EXPECT_EQ(closest_point_on_triangle({-0.5, 3, 0}, a, b, c), c);
  EXPECT_TRUE(closest_point_on_triangle({0.5, -1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle({-2, 0.25, 0}, a, b, c).isApprox(Eigen::Vector3d(0, 0.25, 0)));
  EXPECT_TRUE(closest_point_on_triangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_point_on_triangle({0.2, 0.3, -4}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.3, 0)));
  EXPECT_DOUBLE_EQ(squared_distance_to_triangle({0.2, 0.3, -4}, a, b, c), 16.0);
}

TEST(ClosestPointOnTriangle, handles_collinear_and_coincident_corners) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  EXPECT_TRUE(closest_point_on_triangle({1.5, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle({3, 0, 1}, a, b, c).isApprox(c));
  EXPECT_EQ(closest_point_on_triangle({3, 4, 5}, a, a, a), a);
  EXPECT_TRUE(closest_point_on_triangle({0.5, 2, 0}, a, a, b).isApprox(Eigen::Vector3d(0.5, 0, 0)));
}

}  // namespace
}  // namespace vakhum
