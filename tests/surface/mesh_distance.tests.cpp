#include "vakhum/surface/mesh_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "test_meshes.h"
#include "vakhum/geometry/point_triangle_distance.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::icosphere;

DistanceOptions few_samples(std::size_t samples = 20000) {
  DistanceOptions options;
  options.samples = samples;
  return options;
}

TEST(SurfaceDistance, a_mesh_is_at_distance_zero_from_itself) {
  const TriMesh sphere = icosphere(3, 10.0);
  const SurfaceDistance d = surface_distance(sphere, sphere, few_samples());
  EXPECT_LT(d.hausdorff, 1e-9);
  EXPECT_LT(d.mean, 1e-9);
  EXPECT_LT(d.rms, 1e-9);
}

TEST(SurfaceDistance, concentric_spheres_are_the_difference_of_their_radii_apart_within_the_tessellation_bounds) {
  const double r1 = 10.0;
  const double r2 = 12.0;
  const TriMesh inner = icosphere(3, r1);
  const TriMesh outer = icosphere(3, r2);
  // Each polyhedron lies between the ball of its inradius c r and the ball
  // of radius r, so every distance from one surface to the other is
  // between c r2 - r1 and r2 - c r1.
  const double c = test::inradius(inner) / r1;
  const double low = c * r2 - r1;
  const double high = r2 - c * r1;
  const SurfaceDistance d = surface_distance(inner, outer, few_samples());
  for (const OneSidedDistance& side : {d.a_to_b, d.b_to_a}) {
    EXPECT_GE(side.mean, low);
    EXPECT_LE(side.max, high);
    EXPECT_GE(side.rms, side.mean);
    EXPECT_LE(side.rms, side.max);
  }
  EXPECT_NEAR(d.hausdorff, r2 - r1, high - low);
  EXPECT_NEAR(d.mean, r2 - r1, high - low);
  // The vertices of the outer one are on the sphere r2, and the inner
  // surface is inside the ball r1.
  EXPECT_GE(d.hausdorff, r2 - r1 - 1e-9);
}

TEST(SurfaceDistance, a_plate_moved_along_its_normal_is_everywhere_the_translation_away) {
  const TriMesh a = test::plate(10.0, 4);
  const TriMesh b = test::translated(a, Eigen::Vector3d(0, 0, 0.75));
  const SurfaceDistance d = surface_distance(a, b, few_samples(5000));
  EXPECT_NEAR(d.hausdorff, 0.75, 1e-12);
  EXPECT_NEAR(d.mean, 0.75, 1e-12);
  EXPECT_NEAR(d.rms, 0.75, 1e-12);
  EXPECT_NEAR(d.a_to_b.area, 100.0, 1e-9);
}

TEST(SurfaceDistance, a_translated_cube_is_the_translation_length_away_in_hausdorff_distance) {
  const TriMesh a = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 10));
  const Eigen::Vector3d offset(0.3, 0.4, 0.0);  // length 0.5
  const SurfaceDistance d = surface_distance(a, test::translated(a, offset), few_samples());
  EXPECT_NEAR(d.hausdorff, 0.5, 1e-12);
  EXPECT_LT(d.mean, 0.5);
  EXPECT_GT(d.mean, 0.0);
}

TEST(SurfaceDistance, a_vertex_pulled_out_by_h_gives_a_hausdorff_distance_of_h) {
  const TriMesh sphere = icosphere(2, 10.0);
  TriMesh bumped = sphere;
  const double h = 0.8;
  // Vertex 0 is an icosahedron corner: the outward radial direction lies in
  // its normal cone, so the original vertex is the closest point to it.
  bumped.vertices[0] += h * bumped.vertices[0].normalized();
  const SurfaceDistance d = surface_distance(bumped, sphere, few_samples());
  EXPECT_NEAR(d.a_to_b.max, h, 1e-12);
  EXPECT_TRUE(d.a_to_b.max_at.isApprox(bumped.vertices[0]));
  EXPECT_LT(d.b_to_a.max, h);
  EXPECT_NEAR(d.hausdorff, h, 1e-12);
  EXPECT_LT(d.mean, 0.02 * h);  // the bump covers 5 of 320 facets
}

TEST(SurfaceDistance, the_symmetric_mean_and_rms_pool_both_directions_by_area) {
  const TriMesh small = icosphere(2, 5.0);
  const TriMesh large = icosphere(2, 8.0, Eigen::Vector3d(0.5, 0, 0));
  const SurfaceDistance d = surface_distance(small, large, few_samples());
  const double a = d.a_to_b.area;
  const double b = d.b_to_a.area;
  EXPECT_NEAR(d.mean, (a * d.a_to_b.mean + b * d.b_to_a.mean) / (a + b), 1e-12);
  EXPECT_NEAR(d.rms * d.rms, (a * d.a_to_b.rms * d.a_to_b.rms + b * d.b_to_a.rms * d.b_to_a.rms) / (a + b), 1e-9);
  EXPECT_DOUBLE_EQ(d.hausdorff, std::max(d.a_to_b.max, d.b_to_a.max));
}

TEST(SurfaceDistance, the_result_does_not_depend_on_the_number_of_threads) {
  const TriMesh a = icosphere(3, 10.0);
  const TriMesh b = icosphere(2, 10.5, Eigen::Vector3d(0.2, 0.1, 0));
  DistanceOptions one = few_samples();
  one.threads = 1;
  DistanceOptions four = few_samples();
  four.threads = 4;
  const SurfaceDistance x = surface_distance(a, b, one);
  const SurfaceDistance y = surface_distance(a, b, four);
  EXPECT_EQ(x.hausdorff, y.hausdorff);
  EXPECT_EQ(x.mean, y.mean);
  EXPECT_EQ(x.rms, y.rms);
  EXPECT_EQ(x.a_to_b.sample_count, y.a_to_b.sample_count);
}

// A sphere with a deterministic bumpy radius: facets of many sizes and
// orientations, so that no distance is the same by symmetry.
TriMesh bumpy_sphere(int levels, double radius, const Eigen::Vector3d& centre) {
  TriMesh mesh = icosphere(levels, 1.0);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    mesh.vertices[i] = centre + radius * (1.0 + 0.15 * std::sin(7.0 * static_cast<double>(i))) * mesh.vertices[i];
  }
  return mesh;
}

// The oracle: with samples = 1 every facet has one sample, its centroid,
// of weight its area, and the vertices have weight 0 (mesh_distance.h);
// each distance by brute force over all facets of `to`.
OneSidedDistance brute_force_one_sample_per_facet(const TriMesh& from, const TriMesh& to) {
  const auto distance = [&](const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b, c] : to.triangles) {
      best = std::min(best, squared_distance_to_triangle(p, to.vertices[a], to.vertices[b], to.vertices[c]));
    }
    return std::sqrt(best);
  };
  OneSidedDistance result;
  double weighted = 0.0, squares = 0.0;
  for (const auto& [a, b, c] : from.triangles) {
    const Eigen::Vector3d &pa = from.vertices[a], &pb = from.vertices[b], &pc = from.vertices[c];
    const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
    const double d = distance((pa + pb + pc) / 3.0);
    result.area += area;
    weighted += area * d;
    squares += area * d * d;
    result.max = std::max(result.max, d);
  }
  for (const Eigen::Vector3d& v : from.vertices) result.max = std::max(result.max, distance(v));
  result.mean = weighted / result.area;
  result.rms = std::sqrt(squares / result.area);
  result.sample_count = from.triangles.size() + from.vertices.size();
  return result;
}

TEST(SurfaceDistance, meshes_far_apart_or_overlapping_agree_with_a_brute_force_oracle) {
  const TriMesh a = bumpy_sphere(3, 20.0, Eigen::Vector3d::Zero());
  for (const Eigen::Vector3d& centre : {Eigen::Vector3d(3, -2, 1), Eigen::Vector3d(1200, 0, 0),
                                        Eigen::Vector3d(-700, 500, 800)}) {
    const TriMesh b = bumpy_sphere(2, 17.0, centre);
    for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
      const OneSidedDistance expected = brute_force_one_sample_per_facet(*from, *to);
      const OneSidedDistance found = one_sided_distance(*from, *to, few_samples(1));
      EXPECT_EQ(found.sample_count, expected.sample_count);
      const double tolerance = 1e-9 * (1.0 + expected.max);
      EXPECT_NEAR(found.max, expected.max, tolerance) << centre.transpose();
      EXPECT_NEAR(found.mean, expected.mean, tolerance) << centre.transpose();
      EXPECT_NEAR(found.rms, expected.rms, tolerance) << centre.transpose();
      EXPECT_NEAR(found.area, expected.area, 1e-9 * expected.area);
    }
  }
}

TEST(SurfaceDistance, an_exception_in_the_progress_callback_reaches_the_caller) {
  const TriMesh sphere = icosphere(3, 10.0);
  DistanceOptions options = few_samples(200000);
  options.threads = 4;
  options.progress = [](std::size_t done, std::size_t) {
    if (done > 0) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(surface_distance(sphere, test::translated(sphere, Eigen::Vector3d(0.5, 0, 0)), options),
               std::runtime_error);
}

TEST(SurfaceDistance, samples_follow_the_area_with_at_least_one_per_facet) {
  const TriMesh sphere = icosphere(3, 10.0);  // 642 vertices, 1280 facets
  const OneSidedDistance coarse = one_sided_distance(sphere, sphere, few_samples(1));
  EXPECT_EQ(coarse.sample_count, 1280u + 642u);
  const OneSidedDistance fine = one_sided_distance(sphere, sphere, few_samples(100000));
  EXPECT_NEAR(static_cast<double>(fine.sample_count - 642), 100000.0, 20000.0);
  DistanceOptions spaced;
  spaced.spacing = 0.5;  // 4 samples per mm^2
  const OneSidedDistance by_spacing = one_sided_distance(sphere, sphere, spaced);
  EXPECT_NEAR(static_cast<double>(by_spacing.sample_count - 642), 4.0 * by_spacing.area, 0.2 * 4.0 * by_spacing.area);
}

TEST(SurfaceDistance, progress_is_reported_up_to_the_total) {
  const TriMesh sphere = icosphere(2, 1.0);
  DistanceOptions options = few_samples(1000);
  std::size_t last_done = 0, last_total = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_LE(done, total);
    last_done = done;
    last_total = total;
  };
  surface_distance(sphere, sphere, options);
  EXPECT_GT(last_total, 0u);
  EXPECT_EQ(last_done, last_total);
}

TEST(SurfaceDistance, a_mesh_without_area_is_rejected) {
  TriMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(surface_distance(flat, icosphere(1), few_samples()), InputError);
  EXPECT_THROW(surface_distance(icosphere(1), TriMesh{}, few_samples()), InputError);
}

TEST(SurfaceDistance, a_facet_referring_to_a_missing_vertex_is_rejected) {
  TriMesh bad = icosphere(1);
  bad.triangles.push_back({0, 1, 1000});
  EXPECT_THROW(surface_distance(bad, icosphere(1), few_samples()), InputError);
}

}  // namespace
}  // namespace vakhum
