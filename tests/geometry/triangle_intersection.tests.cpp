#include "vakhum/geometry/triangle_intersection.h"

#include <gtest/gtest.h>

#include <random>

namespace vakhum {
namespace {

using V = Eigen::Vector3d;

const V a0(0, 0, 0), a1(2, 0, 0), a2(0, 2, 0);  // in the plane z = 0

TEST(TrianglesIntersect, a_triangle_piercing_another_intersects_it) {
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(0.5, 0.5, -1), V(0.5, 0.5, 1), V(1, 0.2, 0.3)));
}

TEST(TrianglesIntersect, a_triangle_above_the_plane_does_not) {
  EXPECT_FALSE(triangles_intersect(a0, a1, a2, V(0.5, 0.5, 0.1), V(0.5, 0.5, 1), V(1, 0.2, 0.3)));
}

TEST(TrianglesIntersect, crossing_the_plane_outside_the_triangle_does_not) {
  EXPECT_FALSE(triangles_intersect(a0, a1, a2, V(1.5, 1.5, -1), V(1.5, 1.5, 1), V(3, 3, 0)));
}

TEST(TrianglesIntersect, touching_at_a_corner_or_along_an_edge_counts) {
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(2, 0, 0), V(3, 0, 1), V(3, 1, 0)));
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(0.5, 0, 0), V(1.5, 0, 0), V(1, -1, 1)));
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(1, 1, 0), V(1, 1, 1), V(2, 2, 1)));  // a corner on the edge
}

TEST(TrianglesIntersect, coplanar_triangles_intersect_when_they_overlap_or_touch) {
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(0.5, 0.5, 0), V(3, 0.5, 0), V(0.5, 3, 0)));
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(0.2, 0.2, 0), V(0.4, 0.2, 0), V(0.2, 0.4, 0)));  // inside
  EXPECT_TRUE(triangles_intersect(a0, a1, a2, V(0, 0, 0), V(-1, 0, 0), V(0, -1, 0)));           // a corner
  EXPECT_FALSE(triangles_intersect(a0, a1, a2, V(1.5, 1.5, 0), V(3, 1.5, 0), V(1.5, 3, 0)));
}

TEST(TrianglesIntersect, is_symmetric_in_its_two_triangles_on_random_pairs) {
  std::mt19937 random(4);
  std::uniform_real_distribution<double> c(0.0, 3.0);
  const auto p = [&] { return V(c(random), c(random), c(random)); };
  int hits = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const V x0 = p(), x1 = p(), x2 = p(), y0 = p(), y1 = p(), y2 = p();
    const bool xy = triangles_intersect(x0, x1, x2, y0, y1, y2);
    ASSERT_EQ(xy, triangles_intersect(y0, y1, y2, x0, x1, x2)) << "trial " << trial;
    ASSERT_EQ(xy, triangles_intersect(x1, x2, x0, y2, y1, y0)) << "trial " << trial;
    // An edge of one through the other means intersection.
    if (segment_intersects_triangle(x0, x1, y0, y1, y2)) {
      ASSERT_TRUE(xy) << "trial " << trial;
    }
    hits += xy;
  }
  EXPECT_GT(hits, 500);
  EXPECT_LT(hits, 4500);
}

TEST(SegmentIntersectsTriangle, crossing_touching_and_missing) {
  EXPECT_TRUE(segment_intersects_triangle(V(0.5, 0.5, -1), V(0.5, 0.5, 1), a0, a1, a2));
  EXPECT_TRUE(segment_intersects_triangle(V(0.5, 0.5, 0), V(0.5, 0.5, 1), a0, a1, a2));
  EXPECT_FALSE(segment_intersects_triangle(V(0.5, 0.5, 0.1), V(0.5, 0.5, 1), a0, a1, a2));
  EXPECT_FALSE(segment_intersects_triangle(V(3, 3, -1), V(3, 3, 1), a0, a1, a2));
  EXPECT_TRUE(segment_intersects_triangle(V(-1, 1, 0), V(3, 1, 0), a0, a1, a2));   // in the plane, across
  EXPECT_FALSE(segment_intersects_triangle(V(-1, 3, 0), V(3, 3, 0), a0, a1, a2));  // in the plane, beyond
}

TEST(TrianglesSharingCornerIntersect, only_when_they_meet_away_from_the_corner) {
  // Neighbours around a corner of a flat fan: no.
  EXPECT_FALSE(triangles_sharing_corner_intersect(a0, a1, a2, V(-2, 0, 0), V(0, -2, 0)));
  // Folded through the plane: yes.
  EXPECT_TRUE(triangles_sharing_corner_intersect(a0, a1, a2, V(1, 1, -1), V(1, 0.2, 1)));
  // Coplanar and overlapping: yes.
  EXPECT_TRUE(triangles_sharing_corner_intersect(a0, a1, a2, V(1, 0.5, 0), V(0.5, 1, 0)));
  // Standing up from the corner: no.
  EXPECT_FALSE(triangles_sharing_corner_intersect(a0, a1, a2, V(-1, 0, 1), V(0, -1, 1)));
}

}  // namespace
}  // namespace vakhum
