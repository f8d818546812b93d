#include "vakhum/surface/inside_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../fe/test_surfaces.h"

namespace vakhum {
namespace {

// The octahedron |x| + |y| + |z| <= 1: 6 vertices on the axes.
TriMesh unit_octahedron() {
  TriMesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::uint32_t sx : {0u, 1u}) {
    for (std::uint32_t sy : {2u, 3u}) {
      for (std::uint32_t sz : {4u, 5u}) {
        // Outward: counter-clockwise seen from the octant's side.
        const bool flip = ((sx == 1) != (sy == 3)) != (sz == 5);
        m.triangles.push_back(flip ? std::array<std::uint32_t, 3>{sx, sz, sy} : std::array<std::uint32_t, 3>{sx, sy, sz});
      }
    }
  }
  return m;
}

TEST(InsideGrid, the_octahedron_sample_surface_encloses_its_volume) {
  EXPECT_NEAR(test::enclosed_volume(unit_octahedron()), 4.0 / 3.0, 1e-15);
}

TEST(InsideGrid, rows_through_vertices_and_along_edges_count_each_crossing_once) {
  // Rows at y, z = multiples of 0.25 go through the vertices (+-1, 0, 0),
  // touch the vertices (0, +-1, 0) and (0, 0, +-1), and graze edges such as
  // the one from (0, 1, 0) to (0, 0, 1) at (0, 0.5, 0.5). The x of the
  // points is offset by 0.05, so that none lies on the surface.
  const TriMesh m = unit_octahedron();
  const Eigen::Vector3d first(-1.45, -1.5, -1.5);
  const std::array<std::size_t, 3> counts{12, 13, 13};
  const std::vector<std::uint8_t> in = inside_grid(m, first, 0.25, counts);
  std::size_t inside_count = 0;
  for (std::size_t k = 0; k < counts[2]; ++k) {
    for (std::size_t j = 0; j < counts[1]; ++j) {
      for (std::size_t i = 0; i < counts[0]; ++i) {
        const Eigen::Vector3d p = first + 0.25 * Eigen::Vector3d(double(i), double(j), double(k));
        const bool expected = std::abs(p.x()) + std::abs(p.y()) + std::abs(p.z()) < 1.0;
        EXPECT_EQ(in[i + counts[0] * (j + counts[1] * k)] == 1, expected) << p.transpose();
        inside_count += expected;
      }
    }
  }
  EXPECT_GT(inside_count, 50u);
}

TEST(InsideGrid, rows_along_the_diagonal_edges_of_a_box_face_count_once) {
  // The box [-1, 1]^3: each face is cut along a diagonal; rows with y = z
  // run exactly through the diagonals of the x = +-1 faces.
  const TriMesh m = test::box_surface(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d first(-1.4, -0.75, -0.75);
  const std::array<std::size_t, 3> counts{15, 7, 7};
  const std::vector<std::uint8_t> in = inside_grid(m, first, 0.25, counts);
  for (std::size_t k = 0; k < counts[2]; ++k) {
    for (std::size_t j = 0; j < counts[1]; ++j) {
      for (std::size_t i = 0; i < counts[0]; ++i) {
        const double x = first.x() + 0.25 * double(i);
        EXPECT_EQ(in[i + counts[0] * (j + counts[1] * k)] == 1, std::abs(x) < 1.0) << i << " " << j << " " << k;
      }
    }
  }
}

TEST(InsideGrid, points_in_a_sphere_are_those_nearer_than_its_radius) {
  const TriMesh m = test::sphere_surface(10.0, 4);
  const Eigen::Vector3d first(-11.3, -11.1, -10.9);
  const std::array<std::size_t, 3> counts{24, 24, 24};
  const std::vector<std::uint8_t> in = inside_grid(m, first, 0.95, counts, 2);
  for (std::size_t k = 0; k < counts[2]; ++k) {
    for (std::size_t j = 0; j < counts[1]; ++j) {
      for (std::size_t i = 0; i < counts[0]; ++i) {
        const double r = (first + 0.95 * Eigen::Vector3d(double(i), double(j), double(k))).norm();
        if (std::abs(r - 10.0) < 0.05) continue;  // between the facets and the sphere
        EXPECT_EQ(in[i + counts[0] * (j + counts[1] * k)] == 1, r < 10.0) << i << " " << j << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace vakhum
