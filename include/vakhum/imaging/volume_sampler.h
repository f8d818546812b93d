#pragma once
// Trilinear interpolation in a Volume whose slices are not evenly spaced
// (guide Figure 1: "the frontal slice has been interpolated from the stack
// of horizontal slices"). In-plane the weights come from the column and row
// spacing; across slices from the true slice offsets, so a point between a
// 1 mm and a 3 mm slice is weighted by its distance to each.

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// The 8 voxels around a point and their trilinear weights: corner
/// (dc, dr, ds) in {0,1}^3 (column, row, slice steps) is entry dc + 2 dr + 4 ds.
/// At the last column, row or slice the "next" voxel is the same one.
struct TrilinearCell {
  std::array<std::size_t, 8> voxels{};  ///< indices into Volume::voxels
  std::array<double, 8> weights{};      ///< >= 0, summing to 1
};

class VolumeSampler {
 public:
  /// Keeps a reference: `volume` must outlive the sampler.
  explicit VolumeSampler(const Volume& volume);

  /// (column, row, offset along the normal in mm) of a CT-frame point.
  Eigen::Vector3d continuous_index(const Eigen::Vector3d& point) const;

  /// HU at continuous (column, row) and `offset` mm along the normal; NaN
  /// outside the volume (beyond the centres of the outer voxels). `slice_hint`
  /// is the slice found by the previous call; passing it back makes a run
  /// of nearby samples O(1) each.
  float at_index(double column, double row, double offset, std::size_t& slice_hint) const;

  /// The cell of at_index(column, row, offset, slice_hint) for a caller
  /// that interpolates its own function of the voxels (BONEMAT V3 maps each
  /// voxel to E before interpolating, fe/bonemat.h). False outside, as
  /// at_index is NaN there.
  bool cell_at_index(double column, double row, double offset, std::size_t& slice_hint, TrilinearCell& cell) const;

  /// `count` samples at continuous indices start + s * step, s = 0, 1, ...,
  /// into `out` (NaN outside): at_index along a line, with the row and slice
  /// weights computed once when the line runs along the columns (axial and
  /// frontal slices).
  void sample_line(const Eigen::Vector3d& start, const Eigen::Vector3d& step, std::size_t count, float* out) const;

  /// HU at a CT-frame point; NaN outside.
  float at(const Eigen::Vector3d& point, std::size_t& slice_hint) const {
    const Eigen::Vector3d c = continuous_index(point);
    return at_index(c.x(), c.y(), c.z(), slice_hint);
  }

 private:
  // Within the centres of the outer voxels (to 1e-6 voxel or mm).
  bool inside(double column, double row, double offset) const;
  // The slice k with z[k] <= offset < z[k+1] and the weight of k+1, walking from the hint.
  std::size_t find_slice(double offset, std::size_t& slice_hint, double& weight) const;
  // The 2 x 2 x 2 voxels around a point inside (indices of the lower and
  // upper column, row and slice) and the weights of the upper ones.
  struct Cell {
    std::size_t i, i1, j, j1, k, k1;
    double wx, wy, wz;
  };
  Cell locate(double column, double row, double offset, std::size_t& slice_hint) const;

  const Volume& volume_;
  double last_column_, last_row_, last_offset_;
};

}  // namespace vakhum
