// Component selection on the isosurface of two separate balls, the larger
// with a cavity (its marrow), against their analytic volumes.
#include "vakhum/surface/component_selection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../imaging/analytic_volume.h"
#include "vakhum/imaging/isosurface.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_checks.h"

namespace vakhum {
namespace {

const Eigen::Vector3d big_centre(14, 15, 16), small_centre(38, 14, 15);
constexpr double big_radius = 11, cavity_radius = 5, small_radius = 6;

double ball(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

TriMesh two_balls() {
  test::AnalyticGrid grid;
  grid.columns = 50;
  grid.rows = 30;
  test::add_slices(grid.slice_offsets, 32, 1.0);
  const Volume v = test::analytic_volume(
      grid,
      [](const Eigen::Vector3d& p) {
        const double b = (p - big_centre).norm();
        return (b <= big_radius && b >= cavity_radius) || (p - small_centre).norm() <= small_radius;
      },
      1000, 0, 3);
  return isosurface(v, 500);
}

TEST(ComponentSelection, largest_keeps_the_biggest_shell_and_drops_cavities) {
  const TriMesh mesh = two_balls();
  const ComponentSelection one = largest_components(mesh, 1);
  EXPECT_EQ(one.found, 3u);
  EXPECT_EQ(one.shells, 2u);
  ASSERT_EQ(one.kept.size(), 1u);
  EXPECT_NEAR(one.kept_volumes[0] / ball(big_radius), 1.0, 0.02);
  const MeshReport r = check_mesh(one.mesh);
  EXPECT_TRUE(r.watertight());
  EXPECT_EQ(r.component_count, 1u);
  EXPECT_EQ(r.unused_vertex_count, 0u);
  EXPECT_NEAR(r.signed_volume / ball(big_radius), 1.0, 0.02);
  const Eigen::Vector3d box_centre = r.bounding_box.center();
  EXPECT_LT((box_centre - big_centre).norm(), 0.2);

  const ComponentSelection all = largest_components(mesh, 5);  // only the two shells
  ASSERT_EQ(all.kept.size(), 2u);
  EXPECT_NEAR(all.kept_volumes[1] / ball(small_radius), 1.0, 0.03);
  EXPECT_EQ(check_mesh(all.mesh).component_count, 2u);
  EXPECT_THROW(largest_components(mesh, 0), InputError);
}

TEST(ComponentSelection, a_seed_picks_the_shell_around_it_or_the_nearest) {
  const TriMesh mesh = two_balls();
  const auto centre_of = [](const ComponentSelection& s) {  // of the vertices: the ball's centre, about
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : s.mesh.vertices) sum += p;
    return Eigen::Vector3d(sum / double(s.mesh.vertices.size()));
  };
  EXPECT_LT((centre_of(seeded_component(mesh, small_centre)) - small_centre).norm(), 0.2);
  // In the cavity: enclosed by the big shell (and by its cavity, which is no shell).
  EXPECT_LT((centre_of(seeded_component(mesh, big_centre)) - big_centre).norm(), 0.2);
  EXPECT_LT((centre_of(seeded_component(mesh, big_centre + Eigen::Vector3d(0, 8, 0))) - big_centre).norm(), 0.2);
  // Outside both, nearer the small ball.
  EXPECT_LT((centre_of(seeded_component(mesh, Eigen::Vector3d(48, 14, 15))) - small_centre).norm(), 0.2);
  EXPECT_LT((centre_of(seeded_component(mesh, Eigen::Vector3d(0, 0, 16))) - big_centre).norm(), 0.2);
}

}  // namespace
}  // namespace vakhum
