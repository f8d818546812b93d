#pragma once
// Resampling a Volume onto a uniform grid (on request: `--spacing`), for the
// formats that need one (NRRD, NIfTI). The grid keeps the volume's origin
// and axes, so it stays in the CT frame (guide §3.2); values are trilinear
// across the true slice positions, rounded to the nearest HU.

#include <Eigen/Core>
#include <optional>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// The volume sampled every spacing.x() mm along the columns, spacing.y() along
/// the rows and spacing.z() along the normal, from voxel (0,0,0) to the last one
/// the extent holds. Throws InputError (io/parse_error.h) for a non-positive spacing and
/// InputError if the result would exceed 2^31 voxels.
Volume resample_volume(const Volume& volume, const Eigen::Vector3d& spacing);

/// The grid an unevenly stacked volume (1 mm and 3 mm sequences, guide
/// Table 1) is resampled onto when no spacing is chosen, as `ct export`
/// does for the formats that need a uniform grid: the in-plane spacings
/// kept, and along the normal the finest step between two slices, so that
/// the thin sequences lose nothing. nullopt when the slices are evenly
/// spaced already (uniform_slice_spacing) or there is only one.
std::optional<Eigen::Vector3d> finest_uniform_spacing(const Volume& volume);

}  // namespace vakhum
