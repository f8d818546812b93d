#pragma once
// Stacking the sequences of one dataset into one Volume in the CT frame
// (guide chapter II, Figure 1: "the stack of horizontal slices obtained
// after superposition of several sequences"; §3.2: the models are in that
// frame, so the volume is not moved, resampled or reoriented).
//
// Stacking rule: the sequences are taken thinnest first (SliceThickness, or
// the slice spacing where it is absent). A slice is kept unless it lies
// within the footprint of a thinner sequence, [first - s/2, last + s/2] with
// s that sequence's spacing. So where a 1 mm and a 3 mm sequence overlap the
// 1 mm slices win, and the volume keeps every slice at its true,
// non-uniform position.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/volume.h"

namespace vakhum {

struct StackedSlice {
  const DicomSlice* slice = nullptr;  ///< into the dataset's series
  std::size_t series = 0;             ///< index into CtDataset::series
  double position = 0.0;              ///< mm along the normal
};

/// The slices of the volume, by position, after the thinner-wins rule.
std::vector<StackedSlice> stack_slices(const CtDataset& dataset);

/// Decodes the stacked slices of `dataset` into one Volume, on `threads` threads
/// (0: all cores), each decoding straight into its slice of the preallocated
/// voxels with one scratch buffer per thread. Slices that fail to decode are
/// left out and reported in `problems` ("FILE: why"). Throws InputError if
/// none decodes.
Volume load_volume(const CtDataset& dataset, std::vector<std::string>& problems, std::size_t threads = 0,
                   const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace vakhum
