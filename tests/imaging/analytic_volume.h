#pragma once
// Analytic CT volumes for the isosurface tests: a solid given by an inside
// test, sampled with partial-volume averaging (each voxel the mean of n^3
// points spread over its footprint: the spacings in-plane, half the gaps to
// the neighbouring slices along the normal), HU = outside + (inside -
// outside) * fraction, plus optional seeded Gaussian noise, rounded to int16.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "vakhum/imaging/volume.h"

namespace vakhum::test {

struct AnalyticGrid {
  std::size_t columns = 0, rows = 0;
  double column_spacing = 1.0, row_spacing = 1.0;
  std::vector<double> slice_offsets;  ///< from 0, increasing
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
};

/// Offsets of `count` slices `step` apart after `previous` (a sequence of Table 1).
inline void add_slices(std::vector<double>& offsets, std::size_t count, double step) {
  for (std::size_t k = 0; k < count; ++k) offsets.push_back(offsets.empty() ? 0.0 : offsets.back() + step);
}

/// `inside(p)`: p (CT frame, mm) is in the solid.
inline Volume analytic_volume(const AnalyticGrid& grid, const std::function<bool(const Eigen::Vector3d&)>& inside,
                              double hu_inside, double hu_outside, int supersample = 4, double noise_sigma = 0.0,
                              unsigned seed = 1) {
  Volume v;
  v.columns = grid.columns;
  v.rows = grid.rows;
  v.slices = grid.slice_offsets.size();
  v.column_spacing = grid.column_spacing;
  v.row_spacing = grid.row_spacing;
  v.slice_offsets = grid.slice_offsets;
  v.origin = grid.origin;
  v.direction = grid.direction;
  v.voxels.resize(v.columns * v.rows * v.slices);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma > 0 ? noise_sigma : 1.0);
  const int n = supersample;
  for (std::size_t k = 0; k < v.slices; ++k) {
    const double below = k > 0 ? v.slice_offsets[k] - v.slice_offsets[k - 1] : v.slice_offsets[1] - v.slice_offsets[0];
    const double above = k + 1 < v.slices ? v.slice_offsets[k + 1] - v.slice_offsets[k] : below;
    for (std::size_t j = 0; j < v.rows; ++j) {
      for (std::size_t i = 0; i < v.columns; ++i) {
        int hits = 0;
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            for (int c = 0; c < n; ++c) {
              const double u = (a + 0.5) / n - 0.5, w = (b + 0.5) / n - 0.5, s = (c + 0.5) / n;
              const double dz = s < 0.5 ? -(0.5 - s) * below : (s - 0.5) * above;
              const Eigen::Vector3d p = v.origin + v.direction.col(0) * ((double(i) + u) * v.column_spacing) +
                                        v.direction.col(1) * ((double(j) + w) * v.row_spacing) +
                                        v.direction.col(2) * (v.slice_offsets[k] + dz);
              hits += inside(p) ? 1 : 0;
            }
          }
        }
        double hu = hu_outside + (hu_inside - hu_outside) * hits / double(n * n * n);
        if (noise_sigma > 0) hu += noise(random);
        v.voxels[voxel_index(v, i, j, k)] = static_cast<std::int16_t>(std::lround(hu));
      }
    }
  }
  return v;
}

}  // namespace vakhum::test
