#include "vakhum/imaging/reslice.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "synthetic_ct.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_resampling.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// The two-sequence synthetic CT (1 mm z 0..40, 3 mm z 42..120), loaded once.
const Volume& synthetic_volume() {
  static const Volume volume = [] {
    ScratchDirectory scratch;
    test::write_two_sequences(scratch / "ct", test::new_study());
    auto datasets = group_ct_datasets(scan_dicom(scratch / "ct").slices);
    std::vector<std::string> problems;
    return load_volume(datasets.at(0), problems);
  }();
  return volume;
}

// True where trilinear interpolation must give the analytic value exactly:
// more than 1.2 mm (1.5 pixels) in-plane from the cylinder's interfaces, and
// more than 3.5 mm (beyond the 3 mm slice step) from the sphere's surface.
bool away_from_interfaces(const Eigen::Vector3d& p) {
  const double r = std::hypot(p.x(), p.y());
  return std::abs(r - 12) > 1.2 && std::abs(r - 20) > 1.2 &&
         std::abs((p - test::sphere_centre()).norm() - test::sphere_radius) > 3.5;
}

// Every pixel inside the volume and away from interfaces equals the object.
void expect_analytic(const SliceImage& image, std::size_t minimum_checked) {
  std::size_t checked = 0;
  const Volume& volume = synthetic_volume();
  const double extent = 0.5 * 0.8 * (static_cast<double>(volume.columns) - 1);
  for (std::size_t row = 0; row < image.height; ++row) {
    for (std::size_t column = 0; column < image.width; ++column) {
      const Eigen::Vector3d p = image.position(static_cast<double>(column), static_cast<double>(row));
      const bool inside = std::abs(p.x()) < extent - 1e-6 && std::abs(p.y()) < extent - 1e-6 && p.z() > 1e-6 &&
                          p.z() < 120 - 1e-6;
      if (!inside || !away_from_interfaces(p)) continue;
      ASSERT_NEAR(image.hu[row * image.width + column], test::synthetic_hu(p), 1e-3)
          << "pixel " << column << "," << row << " at " << p.transpose();
      ++checked;
    }
  }
  EXPECT_GE(checked, minimum_checked);
}

TEST(Reslice, frontal_slice_interpolates_across_the_1_and_3_mm_slices_as_figure_1) {
  const Volume& volume = synthetic_volume();
  const SliceImage image = reslice(volume, standard_plane(volume, PlaneKind::frontal, 0.0), {0.5});
  EXPECT_EQ(image.width, 133u);   // 66.4 mm at 0.5 mm
  EXPECT_EQ(image.height, 241u);  // 120 mm
  EXPECT_TRUE(image.u.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(image.v.isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(image.origin.z(), 120.0, 1e-9);  // head up
  expect_analytic(image, 20000);
  // On the axis at z = 41.5, between the last 1 mm slice (40) and the first 3 mm one (42).
  const Eigen::Vector3d p(0, 0, 41.5);
  const Eigen::Vector3d d = p - image.origin;
  const auto column = static_cast<std::size_t>(std::lround(d.dot(image.u) / 0.5));
  const auto row = static_cast<std::size_t>(std::lround(d.dot(image.v) / 0.5));
  EXPECT_NEAR(image.hu[row * image.width + column], 283.0, 1e-3);
}

TEST(Reslice, axial_and_sagittal_slices_match_the_object) {
  const Volume& volume = synthetic_volume();
  const SliceImage axial = reslice(volume, standard_plane(volume, PlaneKind::axial, 60.0));
  EXPECT_EQ(axial.width, volume.columns);
  EXPECT_DOUBLE_EQ(axial.pixel, 0.8);
  expect_analytic(axial, 5000);
  // The axial slice on a voxel slice is that slice's voxels.
  const SliceImage on_slice = reslice(volume, standard_plane(volume, PlaneKind::axial, 20.0));
  for (std::size_t i = 0; i < on_slice.hu.size(); ++i) {
    ASSERT_EQ(on_slice.hu[i], volume.voxels[20 * volume.columns * volume.rows + i]);
  }
  const SliceImage sagittal = reslice(volume, standard_plane(volume, PlaneKind::sagittal, 3.0), {0.7});
  EXPECT_TRUE(sagittal.u.isApprox(Eigen::Vector3d::UnitY()));
  expect_analytic(sagittal, 10000);
}

TEST(Reslice, oblique_planes_from_a_normal_or_three_points_agree_and_cut_the_sphere) {
  const Volume& volume = synthetic_volume();
  // The plane x = y holds the cylinder axis and the sphere's centre.
  const SlicePlane by_normal = oblique_plane(volume, {0, 0, 60}, {1, -1, 0});
  const SlicePlane by_points = plane_through(volume, {0, 0, 60}, {0, 0, 0}, {10, 10, 60});
  EXPECT_TRUE(by_normal.normal().isApprox(by_points.normal()) || by_normal.normal().isApprox(-by_points.normal()));
  const SliceImage image = reslice(volume, by_normal, {0.6});
  expect_analytic(image, 10000);
  std::size_t sphere_pixels = 0;
  for (std::size_t row = 0; row < image.height; ++row) {
    for (std::size_t column = 0; column < image.width; ++column) {
      const Eigen::Vector3d p = image.position(static_cast<double>(column), static_cast<double>(row));
      if ((p - test::sphere_centre()).norm() < 4) {
        EXPECT_NEAR(image.hu[row * image.width + column], 800, 1e-3);
        ++sphere_pixels;
      }
    }
  }
  EXPECT_GT(sphere_pixels, 100u);
  EXPECT_THROW(plane_through(volume, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}), InputError);
}

TEST(Reslice, a_thick_slab_shows_the_maximum_or_the_mean_across_its_thickness) {
  const Volume& volume = synthetic_volume();
  // y = 14 is 10 mm from the sphere's centre: a thin slice misses it, a 6 mm slab reaches y = 17.
  const auto at_sphere = [](const SliceImage& image) {
    const Eigen::Vector3d d = Eigen::Vector3d(24, 14, 60) - image.origin;
    return image.hu[static_cast<std::size_t>(std::lround(d.dot(image.v) / image.pixel)) * image.width +
                    static_cast<std::size_t>(std::lround(d.dot(image.u) / image.pixel))];
  };
  const SlicePlane plane = standard_plane(volume, PlaneKind::frontal, 14.0);
  EXPECT_EQ(at_sphere(reslice(volume, plane, {0.8})), -1000);
  EXPECT_EQ(at_sphere(reslice(volume, plane, {0.8, 8.0, SlabMode::mip})), 800);
  const float mean = at_sphere(reslice(volume, plane, {0.8, 8.0, SlabMode::mean}));
  EXPECT_GT(mean, -1000);
  EXPECT_LT(mean, 800);
}

TEST(Reslice, a_plane_that_misses_the_volume_or_a_tiny_pixel_is_refused) {
  const Volume& volume = synthetic_volume();
  EXPECT_THROW(reslice(volume, standard_plane(volume, PlaneKind::axial, 500.0)), InputError);
  EXPECT_THROW(reslice(volume, standard_plane(volume, PlaneKind::axial, 10.0), {1e-4}), InputError);
  EXPECT_THROW(reslice(volume, standard_plane(volume, PlaneKind::axial, 10.0), {-1}), InputError);
  EXPECT_THROW(parse_plane_kind("transverse"), InputError);
}

TEST(Reslice, resampling_onto_a_uniform_grid_keeps_the_frame_and_the_values) {
  const Volume& volume = synthetic_volume();
  const Volume uniform = resample_volume(volume, {1.6, 1.6, 1.0});
  EXPECT_EQ(uniform.slices, 121u);
  EXPECT_DOUBLE_EQ(uniform_slice_spacing(uniform), 1.0);
  EXPECT_TRUE(uniform.origin.isApprox(volume.origin));
  for (std::size_t k = 0; k < uniform.slices; ++k) {
    for (std::size_t j = 0; j < uniform.rows; ++j) {
      for (std::size_t i = 0; i < uniform.columns; ++i) {
        const Eigen::Vector3d p = voxel_position(uniform, static_cast<double>(i), static_cast<double>(j), k);
        if (!away_from_interfaces(p)) continue;
        ASSERT_EQ(uniform.voxels[voxel_index(uniform, i, j, k)], std::lround(test::synthetic_hu(p))) << p.transpose();
      }
    }
  }
}

}  // namespace
}  // namespace vakhum
