#pragma once
// A synthetic CT of fiducial balls for the tests, built straight into a
// Volume: aluminium balls (2500 HU) beside, in and on pins out of a slab
// of cortical bone (1500 HU) in muscle (40 HU), averaged over each voxel's
// box by dense sub-sampling (partial volume), plus seeded Gaussian noise.
// The slices are 1 mm, then 3 mm, then 1 mm again (guide Table 1), and the
// volume's axes are turned and shifted, so that the truth, given in the CT
// frame, is only met through the volume's own geometry.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vakhum/imaging/volume.h"

namespace vakhum::test {

struct SceneBall {
  Eigen::Vector3d centre;  ///< local mm: (column * spacing, row * spacing, slice offset)
  double radius;
};

struct FiducialScene {
  std::vector<SceneBall> balls;
  // Bone where (p - slab_point) . slab_normal < 0.
  Eigen::Vector3d slab_point{40, 47, 45};
  Eigen::Vector3d slab_normal = Eigen::Vector3d(1, 0.1, 0.05).normalized();
  // Pins: segments of aluminium, radius pin_radius.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pins;
  double pin_radius = 0.5;
  double noise_sigma = 15;
  // Slices: offsets and true thicknesses.
  std::vector<double> offsets, thickness;
  std::size_t columns = 64, rows = 64;
  double column_spacing = 1.6, row_spacing = 1.5;
  Eigen::Matrix3d direction = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Vector3d origin{-51.2, 33.5, 812.25};

  double hu(const Eigen::Vector3d& p) const {
    for (const auto& b : balls) {
      if ((p - b.centre).squaredNorm() <= b.radius * b.radius) return 2500;
    }
    for (const auto& [a, b] : pins) {
      const Eigen::Vector3d ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((p - (a + t * ab)).norm() <= pin_radius) return 2500;
    }
    return (p - slab_point).dot(slab_normal) < 0 ? 1500 : 40;
  }
  // Whether a voxel box of half-diagonal `reach` about p may hold an edge.
  bool near_edge(const Eigen::Vector3d& p, double reach) const {
    if (std::abs((p - slab_point).dot(slab_normal)) < reach) return true;
    for (const auto& b : balls) {
      if (std::abs((p - b.centre).norm() - b.radius) < reach) return true;
    }
    for (const auto& [a, b] : pins) {
      const Eigen::Vector3d ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((p - (a + t * ab)).norm() < pin_radius + reach) return true;
    }
    return false;
  }
  Eigen::Vector3d to_ct(const Eigen::Vector3d& local) const { return origin + direction * local; }

  Volume volume(unsigned seed = 7) const {
    Volume v;
    v.columns = columns;
    v.rows = rows;
    v.slices = offsets.size();
    v.column_spacing = column_spacing;
    v.row_spacing = row_spacing;
    v.direction = direction;
    v.origin = origin;
    v.slice_offsets = offsets;
    v.voxels.resize(columns * rows * offsets.size());
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, noise_sigma);
    constexpr int n = 10;  // sub-samples per in-plane axis, 0.16 mm apart; as close along the normal
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const Eigen::Vector3d size(column_spacing, row_spacing, thickness[k]);
      const int nz = static_cast<int>(std::ceil(n * thickness[k] / 1.6));
      for (std::size_t j = 0; j < rows; ++j) {
        for (std::size_t i = 0; i < columns; ++i) {
          const Eigen::Vector3d centre(static_cast<double>(i) * column_spacing, static_cast<double>(j) * row_spacing,
                                       offsets[k]);
          double value = hu(centre);
          if (near_edge(centre, 0.5 * size.norm())) {
            double sum = 0;
            for (int a = 0; a < n; ++a) {
              for (int b = 0; b < n; ++b) {
                for (int c = 0; c < nz; ++c) {
                  sum += hu(centre + Eigen::Vector3d(((a + 0.5) / n - 0.5) * size.x(), ((b + 0.5) / n - 0.5) * size.y(),
                                                     ((c + 0.5) / nz - 0.5) * size.z()));
                }
              }
            }
            value = sum / (n * n * nz);
          }
          v.voxels[voxel_index(v, i, j, k)] = static_cast<std::int16_t>(std::lround(value + noise(random)));
        }
      }
    }
    return v;
  }
};

/// Slices of 1 mm (0..24), 3 mm (26..62) and 1 mm (64..90), with their thickness.
inline void mixed_slices(FiducialScene& scene) {
  for (int z = 0; z <= 24; ++z) scene.offsets.push_back(z), scene.thickness.push_back(1);
  for (int z = 26; z <= 62; z += 3) scene.offsets.push_back(z), scene.thickness.push_back(3);
  for (int z = 64; z <= 90; ++z) scene.offsets.push_back(z), scene.thickness.push_back(1);
}

}  // namespace vakhum::test
