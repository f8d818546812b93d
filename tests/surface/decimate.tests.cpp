#include "vakhum/surface/decimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "test_meshes.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {
namespace {

// A torus about the z axis: `rings` x `sides` quads of two facets, outward
// winding, Euler characteristic 0.
TriMesh torus(int rings, int sides, double major = 3.0, double minor = 1.0) {
  TriMesh mesh;
  for (int i = 0; i < rings; ++i) {
    const double u = 2 * std::numbers::pi * i / rings;
    for (int j = 0; j < sides; ++j) {
      const double v = 2 * std::numbers::pi * j / sides;
      mesh.vertices.emplace_back((major + minor * std::cos(v)) * std::cos(u), (major + minor * std::cos(v)) * std::sin(u),
                                 minor * std::sin(v));
    }
  }
  const auto index = [&](int i, int j) { return static_cast<std::uint32_t>((i % rings) * sides + j % sides); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  return mesh;
}

long euler_characteristic(const TriMesh& mesh) {
  return static_cast<long>(mesh.vertices.size()) - static_cast<long>(mesh_edges(mesh).edges.size()) +
         static_cast<long>(mesh.triangles.size());
}

DecimateResult decimate_to(const TriMesh& mesh, std::size_t target) {
  DecimateOptions options;
  options.target_facets = target;
  return decimate(mesh, options);
}

// Closed, manifold, consistently oriented, no degenerate or duplicate facet.
void expect_valid_closed_surface(const TriMesh& mesh, std::size_t components) {
  const MeshReport report = check_mesh(mesh);
  EXPECT_TRUE(report.closed()) << report.boundary_edge_count << " boundary edges";
  EXPECT_TRUE(report.manifold()) << report.non_manifold_edge_count << " non-manifold edges, "
                                 << report.non_manifold_vertex_count << " non-manifold vertices";
  EXPECT_TRUE(report.consistently_oriented()) << report.misoriented_edge_count << " misoriented edges";
  EXPECT_EQ(report.degenerate_triangle_count, 0u);
  EXPECT_EQ(report.duplicate_triangle_count, 0u);
  EXPECT_EQ(report.unused_vertex_count, 0u);
  EXPECT_EQ(report.component_count, components);
  EXPECT_GT(report.signed_volume, 0.0) << "normals must still point outward";
}

class DecimatedSphere : public testing::TestWithParam<std::size_t> {};

TEST_P(DecimatedSphere, reaches_the_even_target_exactly_stays_a_closed_oriented_sphere_and_keeps_its_radius) {
  const TriMesh sphere = test::icosphere(4, 10.0);  // 5120 facets
  const std::size_t target = GetParam();
  const DecimateResult result = decimate_to(sphere, target);
  EXPECT_TRUE(result.target_reached);
  EXPECT_EQ(result.input_facets, 5120u);
  EXPECT_EQ(result.mesh.triangles.size(), target);
  expect_valid_closed_surface(result.mesh, 1);
  EXPECT_EQ(euler_characteristic(result.mesh), 2);
  // The vertices stay near the sphere; on coarse meshes the quadric
  // optimum lies outside it, where the planes of the facets around meet.
  const double tolerance = target >= 1000 ? 0.05 : target >= 100 ? 0.5 : 2.0;
  for (const Eigen::Vector3d& v : result.mesh.vertices) EXPECT_NEAR(v.norm(), 10.0, tolerance);
}

INSTANTIATE_TEST_SUITE_P(Targets, DecimatedSphere, testing::Values(5118u, 2560u, 1000u, 300u, 100u, 20u));

TEST(Decimate, an_odd_target_on_a_closed_mesh_ends_one_facet_below_it) {
  const DecimateResult result = decimate_to(test::icosphere(3), 501);
  EXPECT_TRUE(result.target_reached);
  EXPECT_EQ(result.mesh.triangles.size(), 500u);
  expect_valid_closed_surface(result.mesh, 1);
}

TEST(Decimate, a_target_at_or_above_the_facet_count_copies_the_mesh_unchanged) {
  const TriMesh sphere = test::icosphere(2);
  for (const std::size_t target : {sphere.triangles.size(), sphere.triangles.size() + 1, std::size_t{1000000}}) {
    const DecimateResult result = decimate_to(sphere, target);
    EXPECT_TRUE(result.target_reached);
    EXPECT_EQ(result.mesh.vertices, sphere.vertices);
    EXPECT_EQ(result.mesh.triangles, sphere.triangles);
  }
}

TEST(Decimate, a_sphere_asked_for_fewer_than_4_facets_ends_as_a_tetrahedron_with_target_not_reached) {
  for (const std::size_t target : {0u, 2u, 3u}) {
    const DecimateResult result = decimate_to(test::icosphere(2), target);
    EXPECT_FALSE(result.target_reached);
    EXPECT_EQ(result.mesh.triangles.size(), 4u);
    expect_valid_closed_surface(result.mesh, 1);
  }
}

TEST(Decimate, a_torus_keeps_its_hole_at_every_target) {
  const TriMesh ring = torus(48, 24);  // 2304 facets
  for (const std::size_t target : {2000u, 1000u, 200u, 50u}) {
    const DecimateResult result = decimate_to(ring, target);
    EXPECT_TRUE(result.target_reached) << target;
    EXPECT_EQ(result.mesh.triangles.size(), target);
    expect_valid_closed_surface(result.mesh, 1);
    EXPECT_EQ(euler_characteristic(result.mesh), 0) << target;
  }
}

TEST(Decimate, a_torus_asked_for_2_facets_stops_above_with_its_topology_intact) {
  const DecimateResult result = decimate_to(torus(24, 12), 2);
  EXPECT_FALSE(result.target_reached);
  // The smallest triangulated torus has 7 vertices and 14 facets.
  EXPECT_GE(result.mesh.triangles.size(), 14u);
  expect_valid_closed_surface(result.mesh, 1);
  EXPECT_EQ(euler_characteristic(result.mesh), 0);
}

TEST(Decimate, two_spheres_in_one_mesh_both_survive_as_closed_components) {
  const TriMesh pair = test::combine(test::icosphere(3, 1.0), test::icosphere(3, 2.0, Eigen::Vector3d(10, 0, 0)));
  for (const std::size_t target : {1280u, 400u, 8u}) {
    const DecimateResult result = decimate_to(pair, target);
    EXPECT_TRUE(result.target_reached);
    EXPECT_EQ(result.mesh.triangles.size(), target);
    expect_valid_closed_surface(result.mesh, 2);
    EXPECT_EQ(euler_characteristic(result.mesh), 4);
  }
  // Below 4 facets each, the two tetrahedra are the closest reachable.
  const DecimateResult floor = decimate_to(pair, 4);
  EXPECT_FALSE(floor.target_reached);
  EXPECT_EQ(floor.mesh.triangles.size(), 8u);
}

TEST(Decimate, an_open_plate_stays_flat_and_keeps_its_square_outline) {
  const TriMesh square = test::plate(10.0, 20);  // 800 facets
  const DecimateResult result = decimate_to(square, 100);
  EXPECT_TRUE(result.target_reached);
  const std::size_t facets = result.mesh.triangles.size();
  EXPECT_LE(facets, 100u);
  EXPECT_GE(facets, 99u);
  const MeshReport report = check_mesh(result.mesh);
  EXPECT_TRUE(report.manifold());
  EXPECT_TRUE(report.consistently_oriented());
  EXPECT_EQ(report.degenerate_triangle_count, 0u);
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_NEAR(report.area, 100.0, 1e-9);  // the outline does not move
  EXPECT_EQ(euler_characteristic(result.mesh), 1);
  for (const Eigen::Vector3d& v : result.mesh.vertices) {
    EXPECT_NEAR(v.z(), 0.0, 1e-12);
    EXPECT_GE(v.x(), -1e-9);
    EXPECT_LE(v.x(), 10.0 + 1e-9);
  }
}

TEST(Decimate, facets_keep_their_patch_labels) {
  TriMesh sphere = test::icosphere(3);
  sphere.patches = {{"upper", "", "", 0}, {"lower", "", "", 1}};
  for (const auto& [a, b, c] : sphere.triangles) {
    const double z = sphere.vertices[a].z() + sphere.vertices[b].z() + sphere.vertices[c].z();
    sphere.triangle_patch.push_back(z > 0 ? 0u : 1u);
  }
  const DecimateResult result = decimate_to(sphere, 200);
  ASSERT_EQ(result.mesh.triangle_patch.size(), result.mesh.triangles.size());
  EXPECT_EQ(result.mesh.patches.size(), 2u);
  for (std::size_t f = 0; f < result.mesh.triangles.size(); ++f) EXPECT_LT(result.mesh.triangle_patch[f], 2u);
}

TEST(Decimate, reports_progress_up_to_the_facets_to_remove) {
  std::size_t last_done = 0, last_total = 0, calls = 0;
  DecimateOptions options;
  options.target_facets = 1000;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_LE(done, total);
    EXPECT_GE(done, last_done);
    last_done = done;
    last_total = total;
    ++calls;
  };
  decimate(test::icosphere(5), options);  // 20480 facets
  EXPECT_GT(calls, 1u);
  EXPECT_EQ(last_total, 20480u - 1000u);
  EXPECT_EQ(last_done, last_total);
}

TEST(Decimate, vertices_on_a_non_manifold_edge_do_not_move) {
  TriMesh mesh = test::icosphere(2);
  const std::array<std::uint32_t, 3> first = mesh.triangles[0];
  const Eigen::Vector3d fin_tip = 3.0 * (mesh.vertices[first[0]] + mesh.vertices[first[1]]);
  mesh.vertices.push_back(fin_tip);  // a third facet on the edge first[0]-first[1]
  mesh.triangles.push_back({first[0], first[1], static_cast<std::uint32_t>(mesh.vertices.size() - 1)});
  const DecimateResult result = decimate_to(mesh, 40);
  const auto kept = [&](const Eigen::Vector3d& p) {
    return std::find(result.mesh.vertices.begin(), result.mesh.vertices.end(), p) != result.mesh.vertices.end();
  };
  EXPECT_TRUE(kept(mesh.vertices[first[0]]));
  EXPECT_TRUE(kept(mesh.vertices[first[1]]));
  EXPECT_TRUE(kept(fin_tip));
  EXPECT_EQ(check_mesh(result.mesh).degenerate_triangle_count, 0u);
}

TEST(Decimate, a_facet_that_refers_to_a_missing_vertex_is_rejected_before_any_work) {
  TriMesh mesh = test::icosphere(1);
  mesh.triangles[5][1] = 1000;
  EXPECT_THROW(decimate_to(mesh, 10), std::invalid_argument);
}

}  // namespace
}  // namespace vakhum
