#include "vakhum/imaging/volume.h"
#include "vakhum/io/parse_error.h"

#include <cmath>
#include <stdexcept>

namespace vakhum {

Eigen::Vector3d voxel_position(const Volume& volume, double column, double row, std::size_t slice) {
  return volume.origin + volume.direction.col(0) * (column * volume.column_spacing) +
         volume.direction.col(1) * (row * volume.row_spacing) + volume.direction.col(2) * volume.slice_offsets[slice];
}

double uniform_slice_spacing(const Volume& volume, double tolerance) {
  const auto& z = volume.slice_offsets;
  if (z.size() < 2) return 0.0;
  const double mean = (z.back() - z.front()) / static_cast<double>(z.size() - 1);
  for (std::size_t k = 1; k < z.size(); ++k) {
    if (std::abs(z[k] - z[k - 1] - mean) > tolerance) return 0.0;
  }
  return mean;
}

void check_volume(const Volume& volume, const std::string& context) {
  const auto fail = [&](const std::string& what) { throw ParseError(context, 0, what); };
  if (volume.columns == 0 || volume.rows == 0 || volume.slices == 0) fail("empty volume");
  if (volume.slice_offsets.size() != volume.slices) fail("one slice offset per slice expected");
  if (volume.voxels.size() != volume.columns * volume.rows * volume.slices) fail("voxel count does not match the sizes");
  if (!(volume.column_spacing > 0) || !(volume.row_spacing > 0) || !std::isfinite(volume.column_spacing) ||
      !std::isfinite(volume.row_spacing)) {
    fail("pixel spacing must be positive");
  }
  if (!volume.origin.allFinite()) fail("origin is not finite");
  if (!volume.direction.allFinite() ||
      !(volume.direction.transpose() * volume.direction).isIdentity(1e-4)) {
    fail("direction cosines are not orthonormal");
  }
  if (volume.slice_offsets[0] != 0.0) fail("the first slice offset must be 0");
  for (std::size_t k = 1; k < volume.slices; ++k) {
    if (!(volume.slice_offsets[k] > volume.slice_offsets[k - 1])) fail("slice offsets must increase");
  }
}

}  // namespace vakhum
