// Trilinear interpolation on a rectilinear grid with non-uniform slice
// offsets (guide Figure 1).
#include "vakhum/imaging/volume_sampler.h"

#include <algorithm>
#include <limits>

namespace vakhum {

VolumeSampler::VolumeSampler(const Volume& volume)
    : volume_(volume),
      last_column_(static_cast<double>(volume.columns) - 1),
      last_row_(static_cast<double>(volume.rows) - 1),
      last_offset_(volume.slice_offsets.empty() ? 0.0 : volume.slice_offsets.back()) {}

Eigen::Vector3d VolumeSampler::continuous_index(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d local = volume_.direction.transpose() * (point - volume_.origin);
  return {local.x() / volume_.column_spacing, local.y() / volume_.row_spacing, local.z()};
}

bool VolumeSampler::inside(double column, double row, double offset) const {
  constexpr double tolerance = 1e-6;
  return column >= -tolerance && column <= last_column_ + tolerance && row >= -tolerance &&
         row <= last_row_ + tolerance && offset >= -tolerance && offset <= last_offset_ + tolerance;
}

std::size_t VolumeSampler::find_slice(double offset, std::size_t& slice_hint, double& weight) const {
  const auto& z = volume_.slice_offsets;
  const std::size_t nz = z.size();
  std::size_t k = std::min(slice_hint, nz - 1);
  while (k > 0 && z[k] > offset) --k;
  while (k + 1 < nz && z[k + 1] <= offset) ++k;
  slice_hint = k;
  const std::size_t k1 = std::min(k + 1, nz - 1);
  weight = k1 == k ? 0.0 : std::clamp((offset - z[k]) / (z[k1] - z[k]), 0.0, 1.0);
  return k;
}

VolumeSampler::Cell VolumeSampler::locate(double column, double row, double offset, std::size_t& slice_hint) const {
  Cell cell{};
  cell.k = find_slice(offset, slice_hint, cell.wz);
  cell.k1 = std::min(cell.k + 1, volume_.slice_offsets.size() - 1);
  const double c = std::clamp(column, 0.0, last_column_), r = std::clamp(row, 0.0, last_row_);
  cell.i = static_cast<std::size_t>(c);
  cell.j = static_cast<std::size_t>(r);
  cell.i1 = std::min(cell.i + 1, volume_.columns - 1);
  cell.j1 = std::min(cell.j + 1, volume_.rows - 1);
  cell.wx = c - static_cast<double>(cell.i);
  cell.wy = r - static_cast<double>(cell.j);
  return cell;
}

float VolumeSampler::at_index(double column, double row, double offset, std::size_t& slice_hint) const {
  if (!inside(column, row, offset)) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  // Plain copies, not a structured binding: the lambda below captures them (clang 14).
  const Cell cell = locate(column, row, offset, slice_hint);
  const std::size_t i = cell.i, i1 = cell.i1, j = cell.j, j1 = cell.j1;
  const double wx = cell.wx, wy = cell.wy, wz = cell.wz;
  const std::int16_t* v = volume_.voxels.data();
  const std::size_t nx = volume_.columns, plane = volume_.columns * volume_.rows;
  const auto bilinear = [&](std::size_t slice) {
    const std::int16_t* s = v + slice * plane;
    const double top = s[j * nx + i] + wx * (s[j * nx + i1] - s[j * nx + i]);
    const double bottom = s[j1 * nx + i] + wx * (s[j1 * nx + i1] - s[j1 * nx + i]);
    return top + wy * (bottom - top);
  };
  const double low = bilinear(cell.k);
  if (wz == 0.0) return static_cast<float>(low);
  return static_cast<float>(low + wz * (bilinear(cell.k1) - low));
}

bool VolumeSampler::cell_at_index(double column, double row, double offset, std::size_t& slice_hint,
                                  TrilinearCell& cell) const {
  if (!inside(column, row, offset)) {
    return false;
  }
  const auto [i, i1, j, j1, k, k1, wx, wy, wz] = locate(column, row, offset, slice_hint);
  const std::size_t columns[2] = {i, i1}, rows[2] = {j, j1}, slices[2] = {k, k1};
  const double column_weights[2] = {1 - wx, wx}, row_weights[2] = {1 - wy, wy}, slice_weights[2] = {1 - wz, wz};
  for (std::size_t corner = 0; corner < 8; ++corner) {
    const std::size_t dc = corner & 1, dr = (corner >> 1) & 1, ds = corner >> 2;
    cell.voxels[corner] = voxel_index(volume_, columns[dc], rows[dr], slices[ds]);
    cell.weights[corner] = column_weights[dc] * row_weights[dr] * slice_weights[ds];
  }
  return true;
}

void VolumeSampler::sample_line(const Eigen::Vector3d& start, const Eigen::Vector3d& step, std::size_t count,
                                float* out) const {
  std::size_t hint = 0;
  constexpr double tolerance = 1e-6;
  const bool along_columns = step.y() == 0 && step.z() == 0;
  if (!along_columns || !(start.y() >= -tolerance && start.y() <= last_row_ + tolerance && start.z() >= -tolerance &&
                          start.z() <= last_offset_ + tolerance)) {
    for (std::size_t s = 0; s < count; ++s) {
      const Eigen::Vector3d c = start + step * static_cast<double>(s);
      out[s] = at_index(c.x(), c.y(), c.z(), hint);
    }
    return;
  }
  // Row and slice are fixed along the line: find them, and their weights, once.
  const auto& z = volume_.slice_offsets;
  std::size_t k = 0;
  while (k + 1 < z.size() && z[k + 1] <= start.z()) ++k;
  const std::size_t k1 = std::min(k + 1, z.size() - 1);
  const double wz = k1 == k ? 0.0 : std::clamp((start.z() - z[k]) / (z[k1] - z[k]), 0.0, 1.0);
  const double r = std::clamp(start.y(), 0.0, last_row_);
  const auto j = static_cast<std::size_t>(r);
  const std::size_t j1 = std::min(j + 1, volume_.rows - 1);
  const double wy = r - static_cast<double>(j);
  const std::size_t nx = volume_.columns, plane = nx * volume_.rows;
  const std::int16_t* a = volume_.voxels.data() + k * plane + j * nx;  // (row j, slice k)
  const std::int16_t* b = volume_.voxels.data() + k * plane + j1 * nx;
  const std::int16_t* c = volume_.voxels.data() + k1 * plane + j * nx;
  const std::int16_t* d = volume_.voxels.data() + k1 * plane + j1 * nx;
  // Weights of the four rows once: value = sum of w * (row[i] + wx * (row[i1] - row[i])).
  const auto wa = static_cast<float>((1 - wy) * (1 - wz)), wb = static_cast<float>(wy * (1 - wz));
  const auto wc = static_cast<float>((1 - wy) * wz), wd = static_cast<float>(wy * wz);
  for (std::size_t s = 0; s < count; ++s) {
    const double column = start.x() + step.x() * static_cast<double>(s);
    if (!(column >= -tolerance && column <= last_column_ + tolerance)) {
      out[s] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const double cc = std::clamp(column, 0.0, last_column_);
    const auto i = static_cast<std::size_t>(cc);
    const std::size_t i1 = std::min(i + 1, nx - 1);
    const auto wx = static_cast<float>(cc - static_cast<double>(i));
    const auto lerp = [&](const std::int16_t* row) {
      return static_cast<float>(row[i]) + wx * static_cast<float>(row[i1] - row[i]);
    };
    out[s] = wa * lerp(a) + wb * lerp(b) + wc * lerp(c) + wd * lerp(d);
  }
}

}  // namespace vakhum
