#pragma once
// Volume: a CT dataset stacked into one block of voxels in the CT frame.
//
// Guide §3.2: the bone models "are defined in the original reference frame
// of the medical imaging system", so the volume keeps that frame untouched:
// DICOM patient coordinates (LPS: +x towards the patient's left, +y
// posterior, +z head), in mm, named by the FrameOfReferenceUID.
//
// Voxels are int16 Hounsfield units. CT numbers are integers on every
// scanner of the VAKHUM era (RescaleSlope 1) and fit in int16 with room to
// spare; int16 halves the memory of float (a 1000 mm dataset at 1 mm, 512 x
// 512, is 500 MiB instead of 1 GiB), and NRRD, NIfTI and the 16-bit PNG take
// it as is. A non-integer rescale is rounded to the nearest HU.
//
// Slices need not be evenly spaced: where a 1 mm sequence meets a 3 mm one
// (guide Table 1) the volume keeps each slice at its true position.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vakhum/imaging/voxel_allocator.h"

namespace vakhum {

struct Volume {
  /// FrameOfReferenceUID of the CT frame the geometry is in; empty if the files had none.
  std::string frame_of_reference_uid;
  std::size_t columns = 0;  ///< nx: voxels along direction.col(0)
  std::size_t rows = 0;     ///< ny: voxels along direction.col(1)
  std::size_t slices = 0;   ///< nz: voxels along direction.col(2)
  /// CT-frame position of the centre of voxel (0,0,0), mm (ImagePositionPatient of the first slice).
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double column_spacing = 1.0;  ///< mm from one column to the next (DICOM PixelSpacing[1])
  double row_spacing = 1.0;     ///< mm from one row to the next (DICOM PixelSpacing[0])
  /// Unit axes in the CT frame: col(0) the DICOM row direction (increasing column
  /// index), col(1) the column direction (increasing row index), col(2) their cross
  /// product, the slice normal.
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
  /// #slices distances, mm, of each slice from the first along direction.col(2):
  /// slice_offsets[0] == 0, strictly increasing.
  std::vector<double> slice_offsets;
  /// #columns * #rows * #slices HU, index column + columns * (row + rows * slice).
  /// (A std::vector whose resize() leaves new voxels unset: voxel_allocator.h.)
  std::vector<std::int16_t, VoxelAllocator<std::int16_t>> voxels;
};

/// The HU given to samples outside the volume: air.
inline constexpr std::int16_t outside_hu = -1024;

/// CT-frame position of the centre of voxel (column, row, slice), mm.
Eigen::Vector3d voxel_position(const Volume& volume, double column, double row, std::size_t slice);

/// Index of voxel (column, row, slice) in Volume::voxels.
inline std::size_t voxel_index(const Volume& volume, std::size_t column, std::size_t row, std::size_t slice) {
  return column + volume.columns * (row + volume.rows * slice);
}

/// The slice step when every step is within `tolerance` mm of the mean one,
/// 0 otherwise (non-uniform stacking, or fewer than two slices).
double uniform_slice_spacing(const Volume& volume, double tolerance = 1e-3);

/// Throws ParseError naming `context` (io/parse_error.h) unless the sizes, spacings,
/// direction and offsets are consistent (every reader's result is checked).
void check_volume(const Volume& volume, const std::string& context);

}  // namespace vakhum
