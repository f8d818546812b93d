#include "vakhum/imaging/volume_resampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vakhum/io/parallel.h"
#include "vakhum/imaging/volume_sampler.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

Volume resample_volume(const Volume& volume, const Eigen::Vector3d& spacing) {
  if (!(spacing.minCoeff() > 0) || !spacing.allFinite()) throw InputError("spacing must be positive");
  const Eigen::Vector3d extent(static_cast<double>(volume.columns - 1) * volume.column_spacing,
                               static_cast<double>(volume.rows - 1) * volume.row_spacing, volume.slice_offsets.back());
  const auto count = [](double length, double step) { return std::floor(length / step + 1e-6) + 1; };
  const double nx = count(extent.x(), spacing.x()), ny = count(extent.y(), spacing.y()), nz = count(extent.z(), spacing.z());
  if (nx * ny * nz > 2147483648.0) {
    throw InputError("resampling at that spacing gives " + std::to_string(static_cast<long long>(nx * ny * nz)) +
                     " voxels, more than 2^31: choose a larger spacing");
  }
  Volume result;
  result.frame_of_reference_uid = volume.frame_of_reference_uid;
  result.columns = static_cast<std::size_t>(nx);
  result.rows = static_cast<std::size_t>(ny);
  result.slices = static_cast<std::size_t>(nz);
  result.origin = volume.origin;
  result.direction = volume.direction;
  result.column_spacing = spacing.x();
  result.row_spacing = spacing.y();
  for (std::size_t k = 0; k < result.slices; ++k) result.slice_offsets.push_back(static_cast<double>(k) * spacing.z());
  result.voxels.resize(result.columns * result.rows * result.slices);
  const VolumeSampler sampler(volume);
  const double sx = spacing.x() / volume.column_spacing, sy = spacing.y() / volume.row_spacing;
  parallel_for(result.slices, 0, [&](std::size_t k, std::size_t) {
    std::size_t hint = 0;
    std::int16_t* out = result.voxels.data() + k * result.columns * result.rows;
    for (std::size_t j = 0; j < result.rows; ++j) {
      for (std::size_t i = 0; i < result.columns; ++i) {
        const float value = sampler.at_index(static_cast<double>(i) * sx, static_cast<double>(j) * sy,
                                             result.slice_offsets[k], hint);
        *out++ = std::isnan(value) ? outside_hu : static_cast<std::int16_t>(std::lround(value));
      }
    }
  });
  return result;
}

std::optional<Eigen::Vector3d> finest_uniform_spacing(const Volume& volume) {
  if (volume.slices < 2 || uniform_slice_spacing(volume) != 0.0) return std::nullopt;
  double finest = volume.slice_offsets.back();
  for (std::size_t k = 1; k < volume.slices; ++k) {
    finest = std::min(finest, volume.slice_offsets[k] - volume.slice_offsets[k - 1]);
  }
  return Eigen::Vector3d(volume.column_spacing, volume.row_spacing, finest);
}

}  // namespace vakhum
