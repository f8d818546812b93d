#include "vakhum/surface/decimate.h"
#include "vakhum/surface/decimate_shells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "test_meshes.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_topology.h"
#include "vakhum/io/parse_error.h"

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

// The edge queue is made on several threads, in blocks of vertices: the
// result is the one thread's, bit for bit.
TEST(Decimate, the_result_does_not_depend_on_the_thread_count) {
  const TriMesh sphere = test::icosphere(6, 10.0);  // 81,920 facets, 40,962 vertices: 6 blocks
  DecimateOptions options;
  options.target_facets = 20000;
  options.threads = 1;
  const TriMesh one = decimate(sphere, options).mesh;
  for (const std::size_t threads : {2u, 3u}) {
    options.threads = threads;
    const TriMesh many = decimate(sphere, options).mesh;
    EXPECT_EQ(many.triangles, one.triangles) << threads << " threads";
    EXPECT_EQ(many.vertices, one.vertices) << threads << " threads";
  }
}

TEST(Decimate, a_facet_that_refers_to_a_missing_vertex_is_rejected_before_any_work) {
  TriMesh mesh = test::icosphere(1);
  mesh.triangles[5][1] = 1000;
  EXPECT_THROW(decimate_to(mesh, 10), InputError);
}

// A tibia (large sphere) and a fibula (small sphere) in one file, as the
// VAKHUM S6 tibia_r.stl holds them.
TriMesh tibia_and_fibula() {
  return test::combine(test::icosphere(5, 20.0), test::icosphere(4, 8.0, Eigen::Vector3d(60, 0, 0)));  // 20480 + 5120
}

TEST(DecimateShells, shells_without_bone_names_share_the_file_target_by_their_facets) {
  const TriMesh pair = tibia_and_fibula();
  const std::vector<ShellTarget> targets = shell_targets(pair, 3000, ModelResolution::small);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].facets, 20480u);
  EXPECT_EQ(targets[1].facets, 5120u);
  EXPECT_EQ(targets[0].target_facets, 2400u);  // 3000 * 20480 / 25600
  EXPECT_EQ(targets[1].target_facets, 600u);
  EXPECT_TRUE(targets[0].bone.empty() && targets[1].bone.empty());
  DecimateOptions options;
  std::size_t last_done = 0, last_total = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_GE(done, last_done);
    last_done = done;
    last_total = total;
  };
  const ShellDecimation decimation = decimate_shells(pair, targets, options);
  EXPECT_TRUE(decimation.result.target_reached);
  EXPECT_EQ(decimation.shell_facets, (std::vector<std::size_t>{2400, 600}));
  EXPECT_EQ(decimation.result.mesh.triangles.size(), 3000u);
  EXPECT_EQ(decimation.result.input_facets, 25600u);
  EXPECT_EQ(decimation.result.target_facets, 3000u);
  expect_valid_closed_surface(decimation.result.mesh, 2);
  EXPECT_EQ(last_done, 25600u - 3000u);
  EXPECT_EQ(last_total, 25600u - 3000u);
  // The shells stay where they were: the first about the origin, the second about x = 60.
  const MeshComponents components = connected_components(decimation.result.mesh);
  for (std::size_t f = 0; f < decimation.result.mesh.triangles.size(); ++f) {
    const Eigen::Vector3d& p = decimation.result.mesh.vertices[decimation.result.mesh.triangles[f][0]];
    EXPECT_EQ(components.triangle_component[f], f < 2400 ? 0u : 1u);
    EXPECT_NEAR((p - (f < 2400 ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(60, 0, 0))).norm(), f < 2400 ? 20.0 : 8.0,
                1.0);
  }
}

TEST(DecimateShells, a_shell_whose_patch_names_a_bone_gets_that_bones_table_2_count) {
  TriMesh pair = tibia_and_fibula();
  pair.patches = {MeshPatch{"", "Tibia", "Exterior", 1}, MeshPatch{"", "Fibula", "Exterior", 2}};
  pair.triangle_patch.assign(pair.triangles.size(), 0);
  std::fill(pair.triangle_patch.begin() + 20480, pair.triangle_patch.end(), 1u);
  const std::vector<ShellTarget> targets = shell_targets(pair, std::nullopt, ModelResolution::small);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].bone, "Tibia");
  EXPECT_EQ(targets[0].target_facets, 3000u);  // Table 2, small
  EXPECT_EQ(targets[1].bone, "Fibula");
  EXPECT_EQ(targets[1].target_facets, 2000u);
  const ShellDecimation decimation = decimate_shells(pair, targets, DecimateOptions{});
  EXPECT_EQ(decimation.shell_facets, (std::vector<std::size_t>{3000, 2000}));
  ASSERT_EQ(decimation.result.mesh.triangle_patch.size(), 5000u);
  for (std::size_t f = 0; f < 5000; ++f) EXPECT_EQ(decimation.result.mesh.triangle_patch[f], f < 3000 ? 0u : 1u);
  // A shell with a patch that names no bone needs the file's target.
  pair.patches[1].inner_region = "Inside";
  EXPECT_THROW(shell_targets(pair, std::nullopt, ModelResolution::small), InputError);
  EXPECT_EQ(shell_targets(pair, 1000, ModelResolution::small)[1].target_facets, 200u);
  EXPECT_THROW(decimate_shells(pair, {targets[0]}, DecimateOptions{}), std::invalid_argument);
}

TEST(DecimateShells, a_single_shell_is_decimated_as_decimate_does) {
  const TriMesh sphere = test::icosphere(4, 10.0);
  const std::vector<ShellTarget> targets = shell_targets(sphere, 1000, ModelResolution::medium);
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0].target_facets, 1000u);
  const ShellDecimation shells = decimate_shells(sphere, targets, DecimateOptions{});
  EXPECT_EQ(shells.result.mesh.vertices, decimate_to(sphere, 1000).mesh.vertices);
}

}  // namespace
}  // namespace vakhum
