// Taubin smoothing on the staircase of a noisy isosurface of a ball: the
// surface comes closer to the analytic sphere, the volume stays.
#include "vakhum/surface/taubin_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../imaging/analytic_volume.h"
#include "vakhum/imaging/isosurface.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_checks.h"

namespace vakhum {
namespace {

const Eigen::Vector3d centre(20.3, 19.6, 21.1);
constexpr double radius = 14;

// RMS over the vertices of |p - centre| - radius, mm.
double radial_rms(const TriMesh& m) {
  double sum = 0;
  for (const auto& p : m.vertices) sum += std::pow((p - centre).norm() - radius, 2);
  return std::sqrt(sum / double(m.vertices.size()));
}

TEST(TaubinSmoothing, reduces_roughness_and_keeps_the_volume) {
  test::AnalyticGrid grid;
  grid.columns = grid.rows = 40;
  test::add_slices(grid.slice_offsets, 42, 1.0);
  const Volume v = test::analytic_volume(
      grid, [](const Eigen::Vector3d& p) { return (p - centre).norm() <= radius; }, 1000, 0, 1, 60.0, 3);
  const TriMesh rough = isosurface(v, 500);  // no partial volume, noise: a jagged staircase
  const TriMesh smooth = taubin_smoothing(rough, {.iterations = 10});
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  const MeshReport before = check_mesh(rough), after = check_mesh(smooth);
  EXPECT_TRUE(after.closed() && after.manifold() && after.consistently_oriented());
  EXPECT_EQ(smooth.triangles, rough.triangles);
  EXPECT_NEAR(after.signed_volume / before.signed_volume, 1.0, 0.01);
  EXPECT_NEAR(after.signed_volume / sphere, 1.0, 0.02);
  EXPECT_LT(radial_rms(smooth), 0.6 * radial_rms(rough));
  std::cout << "radial RMS " << radial_rms(rough) << " -> " << radial_rms(smooth) << " mm; volume "
            << after.signed_volume / before.signed_volume - 1 << " relative\n";
}

TEST(TaubinSmoothing, refuses_parameters_that_shrink) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_THROW(taubin_smoothing(m, {.lambda = 0.5, .mu = -0.4}), InputError);
  EXPECT_THROW(taubin_smoothing(m, {.lambda = -0.1, .mu = -0.5}), InputError);
}

}  // namespace
}  // namespace vakhum
