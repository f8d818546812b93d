#include "vakhum/fe/mesh_quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_surfaces.h"
#include "vakhum/fe/fe_boundary_faces.h"

namespace vakhum {
namespace {

// n x 1 x 1 unit cubes along x, as hexa8 elements of FeMesh's order.
FeMesh cube_row(int n) {
  FeMesh m;
  for (int i = 0; i <= n; ++i) {
    for (int k = 0; k < 4; ++k) {
      m.nodes.emplace_back(double(i), double(k == 1 || k == 2), double(k >= 2));
      m.node_ids.push_back(std::int64_t(m.nodes.size()));
    }
  }
  // Node 4 i + (0: y0 z0, 1: y1 z0, 2: y1 z1, 3: y0 z1).
  for (int i = 0; i < n; ++i) {
    const auto a = std::uint32_t(4 * i), b = std::uint32_t(4 * i + 4);
    FeElement e;
    e.id = i + 1;
    e.nodes = {a, b, b + 1, a + 1, a + 3, b + 3, b + 2, a + 2};
    m.elements.push_back(e);
  }
  return m;
}

Eigen::Vector3d face_normal(const FeMesh& m, const FeFace& f) {
  const Eigen::Vector3d& a = m.nodes[f.nodes[0]];
  return (m.nodes[f.nodes[1]] - a).cross(m.nodes[f.nodes[2]] - a);
}

TEST(FeBoundaryFaces, two_cubes_side_by_side_have_ten_outer_quads_facing_out) {
  const FeMesh m = cube_row(2);
  const std::vector<FeFace> faces = fe_boundary_faces(m);
  ASSERT_EQ(faces.size(), 10u);
  const Eigen::Vector3d centre(1, 0.5, 0.5);
  for (const FeFace& f : faces) {
    ASSERT_EQ(f.nodes.size(), 4u);
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (auto v : f.nodes) mid += m.nodes[v] / 4.0;
    EXPECT_GT(face_normal(m, f).dot(mid - centre), 0) << "element " << f.element << " face " << f.local;
  }
}

TEST(FeBoundaryFaces, two_tetrahedra_on_a_shared_face_have_six_outer_triangles) {
  FeMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.node_ids = {1, 2, 3, 4, 5};
  FeElement up;
  up.id = 1;
  up.type = ElementType::tetra4;
  up.nodes = {0, 1, 2, 3};
  FeElement down = up;
  down.id = 2;
  down.nodes = {0, 2, 1, 4};
  m.elements = {up, down};
  const std::vector<FeFace> faces = fe_boundary_faces(m);
  ASSERT_EQ(faces.size(), 6u);
  for (const FeFace& f : faces) {
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (auto v : f.nodes) mid += m.nodes[v] / 3.0;
    const Eigen::Vector3d centre = f.element == 0 ? Eigen::Vector3d(0.25, 0.25, 0.25) : Eigen::Vector3d(0.25, 0.25, -0.25);
    EXPECT_GT(face_normal(m, f).dot(mid - centre), 0);
  }
  const FeQuality q = fe_quality(m);
  EXPECT_NEAR(q.volume, 2.0 / 6.0, 1e-15);
  EXPECT_EQ(q.tetra4_elements, 2u);
  EXPECT_EQ(q.inverted_elements, 0u);
}

TEST(FeQuality, unit_cubes_in_their_own_box_fit_it_exactly) {
  const FeMesh m = cube_row(3);
  const TriMesh box = test::box_surface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 1, 1));
  const FeQuality q = fe_quality(m, &box);
  EXPECT_EQ(q.hexa8_elements, 3u);
  EXPECT_NEAR(q.scaled_jacobian_min, 1.0, 1e-15);
  EXPECT_NEAR(q.scaled_jacobian_mean, 1.0, 1e-15);
  EXPECT_NEAR(q.volume, 3.0, 1e-14);
  EXPECT_EQ(q.boundary_faces, 14u);
  ASSERT_TRUE(q.surface.has_value());
  EXPECT_NEAR(q.surface->surface_volume, 3.0, 1e-14);
  EXPECT_NEAR(q.surface->volume_ratio, 1.0, 1e-14);
  EXPECT_LT(q.surface->hausdorff, 1e-12);
  // 14 faces, 4 corner samples and 16 area samples each.
  EXPECT_EQ(q.surface->samples, 14u * 20u);
}

TEST(FeQuality, distances_are_those_of_a_mesh_shifted_off_its_surface) {
  // The box surface moved 0.1 mm up: every sample of the mesh's top and
  // bottom faces is 0.1 from it; the side faces lie in the box's side
  // planes, and their samples (z = 1/8, 3/8, ...) are above z = 0.1, so at
  // 0. Two of six unit faces at 0.1: rms = sqrt(2 * 0.01 / 6).
  const FeMesh m = cube_row(1);
  const TriMesh box = test::box_surface(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(1, 1, 1.1));
  const FeQuality q = fe_quality(m, &box);
  EXPECT_NEAR(q.surface->hausdorff, 0.1, 1e-12);
  EXPECT_NEAR(q.surface->rms, std::sqrt(2.0 * 0.01 / 6.0), 1e-12);
}

TEST(FeQuality, counts_an_inverted_element_and_takes_the_first_percentile) {
  FeMesh m = cube_row(3);
  // Mirror element 3 by swapping its bottom and top faces.
  auto& n = m.elements[2].nodes;
  std::swap(n[0], n[4]);
  std::swap(n[1], n[5]);
  std::swap(n[2], n[6]);
  std::swap(n[3], n[7]);
  const FeQuality q = fe_quality(m);
  EXPECT_EQ(q.inverted_elements, 1u);
  EXPECT_NEAR(q.scaled_jacobian_min, -1.0, 1e-15);
  EXPECT_NEAR(q.scaled_jacobian_p1, -1.0, 1e-15);  // nearest rank ceil(0.03) = 1: the smallest
  EXPECT_NEAR(q.scaled_jacobian_mean, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(q.volume, 1.0, 1e-14);
}

}  // namespace
}  // namespace vakhum
