// Stacking the sequences of a dataset (guide chapter II, Table 1, Figure 1;
// §3.2: the volume stays in the CT frame).
#include "vakhum/imaging/volume_stacking.h"

#include <algorithm>
#include <numeric>

#include "vakhum/imaging/dicom_pixels.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

std::vector<StackedSlice> stack_slices(const CtDataset& dataset) {
  std::vector<std::size_t> order(dataset.series.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return dataset.series[a].nominal_thickness() < dataset.series[b].nominal_thickness();
  });
  struct Footprint {
    double low, high;
  };
  std::vector<Footprint> taken;
  std::vector<StackedSlice> stack;
  for (const std::size_t index : order) {
    const DicomSeries& series = dataset.series[index];
    for (std::size_t k = 0; k < series.slices.size(); ++k) {
      const double z = series.positions[k];
      const bool covered = std::any_of(taken.begin(), taken.end(), [&](const Footprint& f) { return z > f.low && z < f.high; });
      if (!covered) stack.push_back({&series.slices[k], index, z});
    }
    const double half = 0.5 * (series.spacing > 0 ? series.spacing : series.nominal_thickness());
    taken.push_back({series.positions.front() - half, series.positions.back() + half});
  }
  std::sort(stack.begin(), stack.end(), [](const StackedSlice& a, const StackedSlice& b) { return a.position < b.position; });
  return stack;
}

Volume load_volume(const CtDataset& dataset, std::vector<std::string>& problems, std::size_t threads,
                   const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::vector<StackedSlice> stack = stack_slices(dataset);
  if (stack.empty()) throw InputError("dataset has no slices");
  const DicomSlice& first = *stack.front().slice;
  Volume volume;
  volume.frame_of_reference_uid = dataset.frame_of_reference_uid;
  volume.columns = first.columns;
  volume.rows = first.rows;
  volume.slices = stack.size();
  volume.column_spacing = first.column_spacing;
  volume.row_spacing = first.row_spacing;
  volume.direction.col(0) = first.row_direction;
  volume.direction.col(1) = first.column_direction;
  volume.direction.col(2) = first.row_direction.cross(first.column_direction).normalized();
  volume.origin = first.position;
  const std::size_t plane = volume.columns * volume.rows;
  volume.voxels.resize(plane * volume.slices);

  const std::size_t pool = std::min(threads == 0 ? default_thread_count() : threads, stack.size());
  std::vector<std::vector<char>> buffers(pool);
  std::vector<std::string> failures(stack.size());
  parallel_for(
      stack.size(), pool,
      [&](std::size_t k, std::size_t thread) {
        try {
          decode_dicom_pixels(*stack[k].slice, volume.voxels.data() + k * plane, buffers[thread]);
        } catch (const ParseError& e) {
          failures[k] = e.what();
        }
      },
      progress);

  // Close up the slices that failed, in place.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < stack.size(); ++k) {
    if (!failures[k].empty()) {
      problems.push_back(failures[k] + "; slice left out");
      continue;
    }
    if (kept != k) {
      std::copy_n(volume.voxels.begin() + static_cast<std::ptrdiff_t>(k * plane), plane,
                  volume.voxels.begin() + static_cast<std::ptrdiff_t>(kept * plane));
    }
    volume.slice_offsets.push_back(stack[k].position);
    ++kept;
  }
  if (kept == 0) throw InputError("no slice of the dataset could be decoded");
  volume.slices = kept;
  volume.voxels.resize(plane * kept);
  const double z0 = volume.slice_offsets.front();
  for (double& z : volume.slice_offsets) z -= z0;
  const auto first_kept = std::find_if(failures.begin(), failures.end(), [](const auto& f) { return f.empty(); });
  volume.origin = stack[static_cast<std::size_t>(first_kept - failures.begin())].slice->position;
  return volume;
}

}  // namespace vakhum
