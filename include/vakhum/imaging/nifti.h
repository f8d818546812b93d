#pragma once
// NIfTI-1 (https://nifti.nimh.nih.gov/nifti-1, nifti1.h), single file .nii or
// gzipped .nii.gz. NIfTI coordinates are RAS+, DICOM's are LPS+: x and y
// change sign. The writer stores int16 HU (scl_slope 1), the same affine as
// sform (code 1, scanner anatomical) and qform (a rotation, qfac for a
// left-handed grid), units mm.

#include <cstdint>
#include <filesystem>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// Writes `volume` (uniform slices) atomically; gzip when the path ends in
/// ".gz". Throws InputError for a non-uniform volume: resample it first.
void write_nifti(const Volume& volume, const std::filesystem::path& path);

/// Largest voxel data read: 4 GiB (2^31 int16 voxels, a 1000 mm dataset at
/// 0.25 mm and 512 x 512 is 1 GiB). A .nii.gz is inflated to at most this
/// (plus 1 MiB of header and extensions) and 1100 times its size.
constexpr std::uint64_t nifti_max_bytes = std::uint64_t{4} << 30;

/// Reads a 3-D int16 NIfTI-1 single file (.nii, or gzip content whatever the
/// name), either byte order; the geometry from sform, else qform, else pixdim.
/// vox_offset must be a finite number from 0 to the file's size: below 352
/// it is read as 352 (the end of the header and its extension flag, as
/// nifti1_io.c does), a fraction is floored. Throws ParseError with the byte
/// offset for anything else, more than nifti_max_bytes of voxels, or data
/// cut short.
Volume read_nifti(const std::filesystem::path& path);

}  // namespace vakhum
