// find_fiducials against the analytic centres of a synthetic CT
// (fiducial_scene.h): partial volume, noise, bone beside and around the
// balls, pins, 1 mm and 3 mm slices, turned axes.
#include "vakhum/imaging/find_fiducials.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "fiducial_scene.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::FiducialScene;
using test::SceneBall;

// A point on the slab's surface at height (y, z), and the scene's outward normal.
Eigen::Vector3d on_slab(const FiducialScene& scene, double y, double z) {
  const Eigen::Vector3d& n = scene.slab_normal;
  const double x =
      scene.slab_point.x() - (n.y() * (y - scene.slab_point.y()) + n.z() * (z - scene.slab_point.z())) / n.x();
  return {x, y, z};
}

FiducialScene ball_scene() {
  FiducialScene scene;
  test::mixed_slices(scene);
  const Eigen::Vector3d& n = scene.slab_normal;
  // Touching the bone, 1 mm slices.
  scene.balls.push_back({on_slab(scene, 20.37, 10.31) + n * 2.5, 2.5});
  // Inserted in the bone, the centre 1 mm out of it, 1 mm slices.
  scene.balls.push_back({on_slab(scene, 70.12, 80.64) + n * 1.0, 2.0});
  // On a pin 4 mm out of the bone, 1 mm slices.
  const Eigen::Vector3d base = on_slab(scene, 50.71, 15.77);
  scene.balls.push_back({base + n * 7.0, 3.0});
  scene.pins.push_back({base - n * 3.0, base + n * 7.0});
  // Free, in the 3 mm sequence.
  scene.balls.push_back({{75.33, 30.48, 44.21}, 3.0});
  // Touching the bone, in the 3 mm sequence.
  scene.balls.push_back({on_slab(scene, 60.9, 37.93) + n * 2.5, 2.5});
  // Across the change from 1 mm to 3 mm slices.
  scene.balls.push_back({{82.1, 70.6, 25.4}, 2.5});
  // Small and free, 1 mm slices.
  scene.balls.push_back({{66.77, 12.02, 70.45}, 2.0});
  return scene;
}

TEST(FindFiducials, centres_within_0_2_mm_of_the_truth_beside_in_and_on_pins_out_of_bone_numbered_by_slice) {
  const FiducialScene scene = ball_scene();
  const Volume volume = scene.volume();
  const FiducialScan scan = find_fiducials(volume);
  ASSERT_EQ(scan.fiducials.size(), scene.balls.size());
  for (const auto& rejected : scan.rejected) ADD_FAILURE() << rejected.reason;
  double worst = 0;
  for (const SceneBall& ball : scene.balls) {
    const Eigen::Vector3d truth = scene.to_ct(ball.centre);
    const Fiducial* nearest = nullptr;
    for (const Fiducial& f : scan.fiducials) {
      if (nearest == nullptr || (f.centre - truth).norm() < (nearest->centre - truth).norm()) nearest = &f;
    }
    const double error = (nearest->centre - truth).norm();
    worst = std::max(worst, error);
    std::printf("ball r %.1f at local (%.2f, %.2f, %.2f): centre error %.3f mm, radius %.3f, peak %.0f, %zu voxels\n",
                ball.radius, ball.centre.x(), ball.centre.y(), ball.centre.z(), error, nearest->radius,
                nearest->peak_hu, nearest->voxels);
    EXPECT_LE(error, 0.2) << "ball at local " << ball.centre.transpose();
    EXPECT_NEAR(nearest->radius, ball.radius, 0.3);
    EXPECT_GE(nearest->peak_hu, 2000);
    EXPECT_LE(nearest->peak_hu, 2600);
  }
  std::printf("worst centre error %.3f mm\n", worst);
  // Numbered from 1 in the order of the slices.
  for (std::size_t i = 0; i < scan.fiducials.size(); ++i) {
    EXPECT_EQ(scan.fiducials[i].number, i + 1);
    if (i == 0) continue;
    const auto offset = [&](const Fiducial& f) { return scene.direction.col(2).dot(f.centre - scene.origin); };
    EXPECT_LT(offset(scan.fiducials[i - 1]), offset(scan.fiducials[i]));
  }
}

TEST(FindFiducials, an_implant_and_a_hot_voxel_are_not_balls) {
  FiducialScene scene;
  test::mixed_slices(scene);
  scene.balls.push_back({{70, 50, 12.3}, 2.5});
  Volume volume = scene.volume();
  // A block of metal 12 x 12 x 12 mm, and one voxel of 2200 HU in muscle.
  for (std::size_t k = 52; k < 64; ++k) {  // offsets 78..89
    for (std::size_t j = 5; j < 13; ++j) {
      for (std::size_t i = 50; i < 58; ++i) volume.voxels[voxel_index(volume, i, j, k)] = 3000;
    }
  }
  volume.voxels[voxel_index(volume, 55, 40, 5)] = 2200;
  const FiducialScan scan = find_fiducials(volume);
  ASSERT_EQ(scan.fiducials.size(), 1u);
  EXPECT_LE((scan.fiducials[0].centre - scene.to_ct({70, 50, 12.3})).norm(), 0.2);
  ASSERT_EQ(scan.rejected.size(), 2u);
  std::size_t too_large = 0, hot = 0;
  for (const auto& r : scan.rejected) {
    if (r.reason.find("too large for a ball") != std::string::npos) ++too_large;
    if (r.voxels == 1) ++hot;
  }
  EXPECT_EQ(too_large, 1u);
  EXPECT_EQ(hot, 1u);
}

TEST(FindFiducials, nothing_above_the_threshold_finds_nothing) {
  FiducialScene scene;
  test::mixed_slices(scene);
  const FiducialScan scan = find_fiducials(scene.volume());
  EXPECT_TRUE(scan.fiducials.empty());
  EXPECT_TRUE(scan.rejected.empty());
}

TEST(FindFiducials, a_threshold_that_takes_in_the_bone_is_refused) {
  Volume bone;  // 100 x 100 x 60 voxels of cortical bone
  bone.columns = bone.rows = 100;
  bone.slices = 60;
  for (std::size_t k = 0; k < bone.slices; ++k) bone.slice_offsets.push_back(static_cast<double>(k));
  bone.voxels.assign(100 * 100 * 60, 1500);
  FiducialSearch search;
  search.min_hu = 1000;
  try {
    find_fiducials(bone, search);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("voxels at or above 1000 HU: far more than fiducial balls hold"),
              std::string::npos)
        << e.what();
  }
}

TEST(SliceThickness, each_slice_is_as_thick_as_the_step_of_its_own_sequence) {
  FiducialScene scene;
  test::mixed_slices(scene);
  Volume volume;
  volume.slice_offsets = scene.offsets;
  volume.slices = scene.offsets.size();
  for (std::size_t k = 0; k < volume.slices; ++k) EXPECT_EQ(slice_thickness(volume, k), scene.thickness[k]) << k;
  volume.slice_offsets = {0};
  EXPECT_EQ(slice_thickness(volume, 0), 1.0);
}

}  // namespace
}  // namespace vakhum
