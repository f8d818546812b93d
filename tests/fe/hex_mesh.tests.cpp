#include "vakhum/fe/hex_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_surfaces.h"
#include "vakhum/fe/fe_boundary_faces.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr double pi = 3.14159265358979323846;

// The largest distance of a node of the outer faces from the sphere.
double boundary_node_distance_to_sphere(const FeMesh& mesh, double radius) {
  double worst = 0;
  for (const FeFace& face : fe_boundary_faces(mesh)) {
    for (std::uint32_t v : face.nodes) worst = std::max(worst, std::abs(mesh.nodes[v].norm() - radius));
  }
  return worst;
}

class HexMeshSphere : public testing::TestWithParam<double> {};

TEST_P(HexMeshSphere, has_the_sphere_volume_valid_elements_and_its_boundary_nodes_on_the_sphere) {
  const double r = 10.0, h = GetParam();
  const TriMesh sphere = test::sphere_surface(r, 5);  // 20480 facets, within 0.003 r of the sphere
  HexMeshOptions options;
  options.element_size = h;
  const FeMesh mesh = hex_mesh(sphere, options);
  const FeQuality q = fe_quality(mesh, &sphere);
  EXPECT_EQ(q.inverted_elements, 0u);
  EXPECT_GE(q.scaled_jacobian_min, 0.2);
  // The analytic volume 4/3 pi r^3, within 1 %.
  EXPECT_NEAR(q.volume / (4.0 / 3.0 * pi * r * r * r), 1.0, 0.01);
  // On the sphere, but for the volume offset of stage 5 (2/3 of a face's
  // centre gap, about h^2 / 12 r here) and the facets' own 0.003 r.
  EXPECT_LE(boundary_node_distance_to_sphere(mesh, r), 0.03 * r + h * h / (6 * r));
  EXPECT_LE(q.surface->hausdorff, 0.5 * h);
}

INSTANTIATE_TEST_SUITE_P(Sizes, HexMeshSphere, testing::Values(2.5, 1.6, 1.0));

class HexMeshCube : public testing::TestWithParam<double> {};

TEST_P(HexMeshCube, has_the_cube_volume_valid_elements_and_its_boundary_nodes_on_the_cube) {
  // A 10 mm cube turned so that no face lies along the grid. Its sharp
  // edges are rounded over about an element (docs/fe-meshing.md), so the
  // sizes are 10 and 20 elements along an edge.
  TriMesh cube = test::box_surface(Eigen::Vector3d(-5, -5, -5), Eigen::Vector3d(5, 5, 5));
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())).toRotationMatrix();
  for (auto& v : cube.vertices) v = turn * v;
  HexMeshOptions options;
  options.element_size = GetParam();
  const FeMesh mesh = hex_mesh(cube, options);
  const FeQuality q = fe_quality(mesh, &cube);
  EXPECT_EQ(q.inverted_elements, 0u);
  EXPECT_GE(q.scaled_jacobian_min, 0.2);
  EXPECT_NEAR(q.volume / 1000.0, 1.0, 0.03);
  // Nodes over the flat of a face, 3 elements or more from its edges, lie
  // on it (stage 5 has nothing to balance there); near the edges stage 5
  // moves them off it to make up the rounding's volume.
  double worst = 0;
  std::size_t flat = 0;
  for (const FeFace& face : fe_boundary_faces(mesh)) {
    for (std::uint32_t v : face.nodes) {
      const Eigen::Vector3d p = turn.transpose() * mesh.nodes[v];
      const Eigen::Vector3d a = p.cwiseAbs();
      int axis = 0;
      a.maxCoeff(&axis);
      bool interior = true;
      for (int other = 0; other < 3; ++other) {
        if (other != axis && a[other] > 5 - 3 * GetParam()) interior = false;
      }
      if (!interior) continue;
      ++flat;
      worst = std::max(worst, std::abs(a[axis] - 5));
    }
  }
  EXPECT_GT(flat, 100u);
  EXPECT_LE(worst, 0.05 * GetParam());
}

INSTANTIATE_TEST_SUITE_P(Sizes, HexMeshCube, testing::Values(1.0, 0.5));

TEST(HexMesh, a_plate_thinner_than_an_element_keeps_its_thickness_and_valid_elements) {
  // 20 x 20 x 1.5 mm meshed with 2 mm cubes: one cube through the plate's
  // thickness, a layer above and below. The two faces must not collapse
  // onto each other: away from the rim, every outer node lies on z = 0 or
  // z = 1.5. (The sharp rim itself is rounded, see docs/fe-meshing.md.)
  const TriMesh plate = test::box_surface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 1.5));
  HexMeshOptions options;
  options.element_size = 2.0;
  const FeMesh mesh = hex_mesh(plate, options);
  const FeQuality q = fe_quality(mesh, &plate);
  EXPECT_EQ(q.inverted_elements, 0u);
  EXPECT_GE(q.scaled_jacobian_min, 0.2);
  std::size_t bottom = 0, top = 0;
  for (const FeFace& face : fe_boundary_faces(mesh)) {
    for (std::uint32_t v : face.nodes) {
      const Eigen::Vector3d& p = mesh.nodes[v];
      if (p.x() < 5 || p.x() > 15 || p.y() < 5 || p.y() > 15) continue;
      const bool on_face = std::abs(p.z()) < 0.05 || std::abs(p.z() - 1.5) < 0.05;
      EXPECT_TRUE(on_face) << p.transpose();
      bottom += std::abs(p.z()) < 0.05;
      top += std::abs(p.z() - 1.5) < 0.05;
    }
  }
  EXPECT_GT(bottom, 16u);
  EXPECT_GT(top, 16u);
}

TEST(HexMesh, numbers_nodes_and_elements_from_one_and_names_the_level) {
  const TriMesh sphere = test::sphere_surface(10.0, 3);
  HexMeshOptions options;
  options.level = 2;
  const FeMesh mesh = hex_mesh(sphere, options);
  ASSERT_FALSE(mesh.elements.empty());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) EXPECT_EQ(mesh.node_ids[n], std::int64_t(n + 1));
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    EXPECT_EQ(mesh.elements[e].id, std::int64_t(e + 1));
    EXPECT_EQ(mesh.elements[e].type, ElementType::hexa8);
    EXPECT_EQ(mesh.elements[e].material, 0);
  }
  EXPECT_NE(mesh.title.find("level 2"), std::string::npos) << mesh.title;
  EXPECT_NO_THROW(check_fe_mesh(mesh, "hex_mesh"));
}

TEST(HexMesh, level_sizes_halve_the_element_volume_and_counts_grow_geometrically) {
  // V^(1/3) / 10 at level 1; each level divides h by sqrt 2.
  EXPECT_NEAR(hex_mesh_element_size(1000.0, 1), 1.0, 1e-12);
  EXPECT_NEAR(hex_mesh_element_size(1000.0, 3), 0.5, 1e-12);
  EXPECT_NEAR(hex_mesh_element_size(428665.0, 6), 1.3329, 1e-3);  // 75.40 / 10 / 2^2.5
  EXPECT_THROW(hex_mesh_element_size(1000.0, 7), InputError);
  EXPECT_THROW(hex_mesh_element_size(1000.0, 0), InputError);
  const TriMesh sphere = test::sphere_surface(10.0, 4);
  std::vector<double> counts;
  for (int level = 1; level <= 4; ++level) {
    HexMeshOptions options;
    options.level = level;
    counts.push_back(double(hex_mesh(sphere, options).elements.size()));
  }
  for (std::size_t l = 1; l < counts.size(); ++l) {
    const double ratio = counts[l] / counts[l - 1];
    EXPECT_GT(ratio, 2.0) << "level " << l + 1;
    EXPECT_LT(ratio, 3.6) << "level " << l + 1;
  }
}

TEST(HexMesh, an_open_surface_is_refused_with_its_name) {
  TriMesh open = test::box_surface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  open.triangles.pop_back();
  HexMeshOptions options;
  options.name = "cup.stl";
  try {
    hex_mesh(open, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cup.stl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
}

TEST(HexMesh, an_inside_out_surface_is_refused) {
  TriMesh inverted = test::box_surface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(hex_mesh(inverted, {}), InputError);
}

TEST(HexMesh, reports_progress_up_to_the_total) {
  const TriMesh sphere = test::sphere_surface(10.0, 3);
  HexMeshOptions options;
  options.level = 1;
  std::size_t last_done = 0, last_total = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_GT(done, last_done);
    last_done = done;
    last_total = total;
  };
  hex_mesh(sphere, options);
  EXPECT_EQ(last_done, last_total);
  EXPECT_GT(last_total, 0u);
}

}  // namespace
}  // namespace vakhum
