#include "vakhum/surface/mesh_checks.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "test_meshes.h"
#include "vakhum/surface/mesh_topology.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::box;
using test::icosphere;

TEST(CheckMesh, an_icosphere_has_the_area_and_volume_of_a_sphere_within_its_inscribed_and_circumscribed_balls) {
  const double r = 10.0;
  const TriMesh sphere = icosphere(3, r);
  const MeshReport report = check_mesh(sphere);
  EXPECT_EQ(report.vertex_count, 642u);
  EXPECT_EQ(report.triangle_count, 1280u);
  // The polyhedron lies between the ball of its inradius c r and the ball
  // of radius r (its vertices are on it); area and volume grow with inclusion.
  const double c = test::inradius(sphere) / r;
  const double area = 4.0 * std::numbers::pi * r * r;
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_GT(report.area, area * c * c);
  EXPECT_LT(report.area, area);
  EXPECT_GT(report.signed_volume, volume * c * c * c);
  EXPECT_LT(report.signed_volume, volume);
  EXPECT_GT(c, 0.99);  // so that the bounds above are within 3%
  EXPECT_NEAR(report.bounding_box.max().x(), r, 1e-12);
}

TEST(CheckMesh, an_icosphere_is_a_valid_closed_surface) {
  const MeshReport report = check_mesh(icosphere(3, 10.0));
  EXPECT_TRUE(report.closed());
  EXPECT_TRUE(report.manifold());
  EXPECT_TRUE(report.consistently_oriented());
  EXPECT_TRUE(report.watertight());
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_EQ(report.boundary_edge_count, 0u);
  EXPECT_EQ(report.degenerate_triangle_count, 0u);
  EXPECT_EQ(report.duplicate_triangle_count, 0u);
  EXPECT_EQ(report.self_intersection_count, 0u);
  EXPECT_FALSE(report.self_intersections_capped);
}

TEST(CheckMesh, a_cube_has_exact_area_and_volume) {
  const MeshReport report = check_mesh(box(Eigen::Vector3d(-1, 2, 3), Eigen::Vector3d(1, 5, 7)));
  EXPECT_DOUBLE_EQ(report.area, 2 * (2 * 3 + 3 * 4 + 2 * 4));
  EXPECT_DOUBLE_EQ(report.signed_volume, 2 * 3 * 4);
  EXPECT_EQ(report.bounding_box.min(), Eigen::Vector3d(-1, 2, 3));
  EXPECT_EQ(report.bounding_box.max(), Eigen::Vector3d(1, 5, 7));
  EXPECT_TRUE(report.watertight());
  EXPECT_EQ(report.component_count, 1u);
}

TEST(CheckMesh, facets_wound_inside_out_give_a_negative_volume_and_stay_consistent) {
  TriMesh cube = box();
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  const MeshReport report = check_mesh(cube);
  EXPECT_DOUBLE_EQ(report.signed_volume, -1.0);
  EXPECT_TRUE(report.consistently_oriented());
}

TEST(CheckMesh, one_flipped_facet_of_a_cube_makes_three_misoriented_edges) {
  TriMesh cube = box();
  std::swap(cube.triangles[5][1], cube.triangles[5][2]);
  const MeshReport report = check_mesh(cube);
  EXPECT_EQ(report.misoriented_edge_count, 3u);
  EXPECT_FALSE(report.consistently_oriented());
  EXPECT_TRUE(report.closed());
}

TEST(CheckMesh, an_open_box_has_the_four_edges_of_its_opening_as_boundary) {
  const MeshReport report = check_mesh(test::open_box());
  EXPECT_EQ(report.boundary_edge_count, 4u);
  EXPECT_FALSE(report.closed());
  EXPECT_TRUE(report.manifold());
  EXPECT_TRUE(report.consistently_oriented());
  EXPECT_EQ(report.unused_vertex_count, 0u);
  EXPECT_DOUBLE_EQ(report.area, 5.0);
}

TEST(CheckMesh, two_cubes_welded_at_a_corner_have_one_non_manifold_vertex) {
  const TriMesh mesh = test::weld(test::combine(box(), box(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2))));
  ASSERT_EQ(mesh.vertices.size(), 15u);
  const MeshReport report = check_mesh(mesh);
  EXPECT_EQ(report.non_manifold_vertex_count, 1u);
  EXPECT_EQ(report.non_manifold_edge_count, 0u);
  EXPECT_FALSE(report.manifold());
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_TRUE(report.closed());
  EXPECT_EQ(report.self_intersection_count, 0u);
  EXPECT_DOUBLE_EQ(report.signed_volume, 2.0);
}

TEST(CheckMesh, two_cubes_welded_along_an_edge_have_one_non_manifold_edge) {
  const TriMesh mesh = test::weld(test::combine(box(), box(Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 1))));
  ASSERT_EQ(mesh.vertices.size(), 14u);
  const MeshReport report = check_mesh(mesh);
  EXPECT_EQ(report.non_manifold_edge_count, 1u);
  EXPECT_FALSE(report.manifold());
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_EQ(report.boundary_edge_count, 0u);
  EXPECT_EQ(report.self_intersection_count, 0u);
}

TEST(CheckMesh, two_separate_cubes_touching_face_to_face_are_two_components_that_intersect) {
  const MeshReport report = check_mesh(test::combine(box(), box(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 1, 1))));
  EXPECT_EQ(report.component_count, 2u);
  EXPECT_TRUE(report.closed());
  EXPECT_TRUE(report.manifold());
  EXPECT_GE(report.self_intersection_count, 4u);  // at least the two facets of each touching side, pairwise
  EXPECT_DOUBLE_EQ(report.signed_volume, 2.0);
}

TEST(CheckMesh, two_overlapping_cubes_intersect_and_a_capped_search_says_so) {
  const TriMesh mesh = test::combine(box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 2)),
                                     box(Eigen::Vector3d(1, 0.5, 0.25), Eigen::Vector3d(3, 2.5, 2.25)));
  const MeshReport report = check_mesh(mesh);
  EXPECT_GT(report.self_intersection_count, 0u);
  EXPECT_FALSE(report.self_intersections_capped);
  EXPECT_FALSE(report.watertight());

  MeshCheckOptions capped;
  capped.max_self_intersections = 1;
  const MeshReport first = check_mesh(mesh, capped);
  EXPECT_EQ(first.self_intersection_count, 1u);
  EXPECT_TRUE(first.self_intersections_capped);
}

TEST(CheckMesh, two_crossing_facets_are_one_self_intersection_and_apart_none) {
  TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, 1.5, 0.5}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(check_mesh(mesh).self_intersection_count, 1u);
  mesh.vertices[3].x() = mesh.vertices[4].x() = 3.0;
  mesh.vertices[5].x() = 4.0;
  EXPECT_EQ(check_mesh(mesh).self_intersection_count, 0u);
}

TEST(CheckMesh, facets_sharing_a_corner_intersect_only_when_one_pierces_the_other) {
  TriMesh mesh;
  // Facet 1 shares corner 0 with facet 0 and dips through it.
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 1, -1}, {1, 0.2, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(check_mesh(mesh).self_intersection_count, 1u);
  // Lifted clear of the plane of facet 0, it only touches at the corner.
  mesh.vertices[3].z() = 0.5;
  EXPECT_EQ(check_mesh(mesh).self_intersection_count, 0u);
}

TEST(CheckMesh, a_moebius_strip_is_open_and_cannot_be_oriented_consistently) {
  const TriMesh strip = test::moebius_strip(24);
  const MeshReport report = check_mesh(strip);
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_EQ(report.boundary_edge_count, 48u);
  EXPECT_EQ(report.misoriented_edge_count, 1u);
  EXPECT_TRUE(report.manifold());
  EXPECT_EQ(report.self_intersection_count, 0u);
}

TEST(CheckMesh, a_duplicated_facet_is_counted_and_makes_its_three_edges_non_manifold) {
  TriMesh sphere = icosphere(2, 5.0);
  sphere.triangles.push_back(sphere.triangles[7]);
  const MeshReport report = check_mesh(sphere);
  EXPECT_EQ(report.duplicate_triangle_count, 1u);
  EXPECT_EQ(report.non_manifold_edge_count, 3u);
  EXPECT_EQ(report.boundary_edge_count, 0u);
  EXPECT_EQ(report.self_intersection_count, 0u);
  EXPECT_FALSE(report.watertight());
}

TEST(CheckMesh, degenerate_facets_are_those_with_a_repeated_corner_or_no_height) {
  TriMesh mesh = box();
  mesh.vertices.emplace_back(0.5, 0.0, 0.0);        // 8: on the edge from vertex 0 to 1
  mesh.vertices.emplace_back(0.5, 1e-9, 0.0);       // 9: a height of 1e-9 over an edge of 1
  mesh.triangles.push_back({0, 1, 8});              // collinear
  mesh.triangles.push_back({0, 0, 3});              // repeated corner
  mesh.triangles.push_back({0, 1, 9});              // sliver below the 1e-6 default
  const MeshReport report = check_mesh(mesh);
  EXPECT_EQ(report.degenerate_triangle_count, 3u);

  MeshCheckOptions strict;
  strict.degenerate_ratio = 1e-10;
  EXPECT_EQ(check_mesh(mesh, strict).degenerate_triangle_count, 2u);
}

TEST(CheckMesh, an_empty_mesh_reports_zeros_and_is_not_closed) {
  const MeshReport report = check_mesh(TriMesh{});
  EXPECT_EQ(report.triangle_count, 0u);
  EXPECT_TRUE(report.bounding_box.isEmpty());
  EXPECT_EQ(report.component_count, 0u);
  EXPECT_FALSE(report.closed());
}

TEST(CheckMesh, unused_vertices_are_counted_and_do_not_make_components) {
  TriMesh mesh = box();
  mesh.vertices.emplace_back(5, 5, 5);
  const MeshReport report = check_mesh(mesh);
  EXPECT_EQ(report.unused_vertex_count, 1u);
  EXPECT_EQ(report.component_count, 1u);
}

TEST(CheckMesh, a_facet_referring_to_a_missing_vertex_is_rejected) {
  TriMesh mesh = box();
  mesh.triangles.push_back({0, 1, 8});
  EXPECT_THROW(check_mesh(mesh), InputError);
}

TEST(MeshTopology, the_edges_of_a_cube_are_eighteen_each_with_two_facets_in_opposite_directions) {
  const MeshEdges edges = mesh_edges(box());
  ASSERT_EQ(edges.edges.size(), 18u);
  for (const MeshEdges::Edge& edge : edges.edges) {
    EXPECT_LT(edge.v0, edge.v1);
    ASSERT_EQ(edge.count, 2u);
    EXPECT_NE(edges.uses[edge.first].forward, edges.uses[edge.first + 1].forward);
  }
}

TEST(MeshTopology, components_are_labelled_in_the_order_of_their_first_facet) {
  const TriMesh mesh = test::combine(test::combine(box(), icosphere(1, 1.0, Eigen::Vector3d(5, 0, 0))), box());
  const MeshComponents components = connected_components(mesh);
  EXPECT_EQ(components.count, 3u);
  EXPECT_EQ(components.triangle_component.front(), 0u);
  EXPECT_EQ(components.triangle_component[12], 1u);
  EXPECT_EQ(components.triangle_component.back(), 2u);
}

}  // namespace
}  // namespace vakhum
