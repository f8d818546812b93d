#include "vakhum/surface/plane_section.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "test_meshes.h"
#include "vakhum/imaging/slice_overlay.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Signed area of a contour projected on the plane (u, v): positive counterclockwise.
double signed_area(const PlaneContour& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  double area = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& a = c.points[i];
    const auto& b = c.points[(i + 1) % c.points.size()];
    area += a.dot(u) * b.dot(v) - b.dot(u) * a.dot(v);
  }
  return 0.5 * area;
}

TEST(PlaneSection, a_mesh_sphere_cut_by_a_plane_gives_one_closed_contour_on_the_analytic_circle) {
  const Eigen::Vector3d centre(10, -5, 60);
  const double radius = 15;
  const TriMesh sphere = test::icosphere(5, radius, centre);  // 10242 vertices, edges ~0.7 mm
  for (const double offset : {0.0, 6.0, -11.3}) {
    const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.4, 1).normalized();
    const Eigen::Vector3d point = centre + normal * offset;
    const auto contours = plane_section(sphere, point, normal);
    ASSERT_EQ(contours.size(), 1u) << offset;
    const PlaneContour& c = contours[0];
    EXPECT_TRUE(c.closed);
    const double circle = std::sqrt(radius * radius - offset * offset);
    // The polygon is inscribed: its points lie on the sphere's chords, within
    // the sagitta of the facets (about e^2 / 8r for edge e: < 0.01 mm).
    for (const auto& p : c.points) {
      EXPECT_NEAR((p - point).dot(normal), 0.0, 1e-9);
      EXPECT_NEAR((p - point).norm(), circle, 0.02) << offset;
    }
    const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
    EXPECT_NEAR(std::abs(signed_area(c, u, v)), std::numbers::pi * circle * circle, 0.01 * circle * circle);
    // Outward winding: counterclockwise seen from +normal.
    EXPECT_GT(signed_area(c, u, v), 0) << offset;
  }
}

TEST(PlaneSection, a_plane_through_vertices_or_missing_the_mesh_is_handled) {
  const TriMesh box = test::box({0, 0, 0}, {2, 2, 2});
  // z = 0 holds four vertices: they count as above, so the section is empty or a full loop, never a branch.
  for (const double z : {0.0, 1.0, 2.0}) {
    for (const auto& c : plane_section(box, {0, 0, z}, {0, 0, 1})) {
      EXPECT_TRUE(c.closed) << z;
    }
  }
  const auto middle = plane_section(box, {0, 0, 1}, {0, 0, 1});
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_NEAR(std::abs(signed_area(middle[0], Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY())), 4.0, 1e-12);
  EXPECT_TRUE(plane_section(box, {0, 0, 5}, {0, 0, 1}).empty());
  EXPECT_THROW(plane_section(box, {0, 0, 0}, {0, 0, 0}), InputError);
}

TEST(PlaneSection, a_plane_through_mesh_vertices_gives_each_vertex_once_with_no_consecutive_duplicates) {
  // The icosphere's equator z = 0 holds vertices (those of the icosahedron's
  // (+-1, +-phi, 0) and the midpoints of its edges between them).
  const TriMesh sphere = test::icosphere(4, 10.0);
  std::size_t on_plane = 0;
  for (const auto& v : sphere.vertices) on_plane += v.z() == 0.0 ? 1 : 0;
  ASSERT_GT(on_plane, 10u);
  for (const double z : {0.0, 1e-3}) {
    const auto contours = plane_section(sphere, {0, 0, z}, {0, 0, 1});
    ASSERT_EQ(contours.size(), 1u) << z;
    const PlaneContour& c = contours[0];
    EXPECT_TRUE(c.closed);
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const Eigen::Vector3d& next = c.points[(i + 1) % c.points.size()];
      EXPECT_GT((c.points[i] - next).norm(), 1e-6) << "z = " << z << ": points " << i << " and the next coincide";
    }
    if (z == 0.0) {
      std::size_t vertices_in_contour = 0;
      for (const auto& p : c.points) {
        vertices_in_contour += std::count(sphere.vertices.begin(), sphere.vertices.end(), p) > 0 ? 1 : 0;
      }
      EXPECT_EQ(vertices_in_contour, on_plane);  // each vertex on the plane once
    }
  }
  // A plane that touches the top vertex of a pyramid only: no contour.
  TriMesh pyramid;
  pyramid.vertices = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  pyramid.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3}, {1, 3, 2}};
  EXPECT_TRUE(plane_section(pyramid, {0, 0, 1}, {0, 0, 1}).empty());
  // The base plane through four vertices: the square, four points.
  const auto base = plane_section(pyramid, {0, 0, 0}, {0, 0, -1});
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0].points.size(), 4u);
}

TEST(PlaneSection, an_open_mesh_gives_open_contours) {
  TriMesh strip;
  strip.vertices = {{0, 0, -1}, {1, 0, -1}, {0, 0, 1}, {1, 0, 1}, {2, 0, -1}, {2, 0, 1}};
  strip.triangles = {{0, 1, 2}, {1, 3, 2}, {1, 4, 3}, {4, 5, 3}};
  const auto contours = plane_section(strip, {0, 0, 0}, {0, 0, 1});
  ASSERT_EQ(contours.size(), 1u);
  EXPECT_FALSE(contours[0].closed);
  EXPECT_EQ(contours[0].points.size(), 5u);
}

TEST(SliceOverlay, the_contour_of_a_sphere_falls_on_the_slice_pixels_of_its_circle) {
  SliceImage image;
  image.width = 100;
  image.height = 80;
  image.pixel = 0.5;
  image.origin = Eigen::Vector3d(-20, 0, 30);  // a frontal slice y = 0, head up
  image.u = Eigen::Vector3d::UnitX();
  image.v = -Eigen::Vector3d::UnitZ();
  image.hu.assign(100 * 80, 0);
  const TriMesh sphere = test::icosphere(4, 10, {5, 0, 10});
  const auto contours = slice_contours(image, sphere, "sphere.stl", overlay_colour(0));
  ASSERT_EQ(contours.size(), 1u);
  for (const auto& p : contours[0].pixels) {
    // Centre (5, 10) mm is pixel (50, 40); radius 10 mm is 20 pixels.
    EXPECT_NEAR((p - Eigen::Vector2d(50, 40)).norm(), 20.0, 0.1);
  }
  const auto rgb = draw_contours(100, 80, std::vector<std::uint8_t>(8000, 0), contours);
  const auto at = [&](int column, int row) { return rgb[3 * (static_cast<std::size_t>(row) * 100 + static_cast<std::size_t>(column))]; };
  EXPECT_EQ(at(70, 40), overlay_colour(0)[0]);  // rightmost point of the circle
  EXPECT_EQ(at(50, 20), overlay_colour(0)[0]);  // top
  EXPECT_EQ(at(50, 40), 0);                     // the centre is not drawn
}

}  // namespace
}  // namespace vakhum
