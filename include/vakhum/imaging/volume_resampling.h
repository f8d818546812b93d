#pragma once
// Resampling a Volume onto a uniform grid (on request: `--spacing`), for the
// formats that need one (NRRD, NIfTI). The grid keeps the volume's origin
// and axes, so it stays in the CT frame (guide §3.2); values are trilinear
// across the true slice positions, rounded to the nearest HU.

#include <Eigen/Core>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// The volume sampled every spacing.x() mm along the columns, spacing.y() along
/// the rows and spacing.z() along the normal, from voxel (0,0,0) to the last one
/// the extent holds. Throws InputError (io/parse_error.h) for a non-positive spacing and
/// InputError if the result would exceed 2^31 voxels.
Volume resample_volume(const Volume& volume, const Eigen::Vector3d& spacing);

}  // namespace vakhum
