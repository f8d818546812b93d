#pragma once
// NIfTI-1 (https://nifti.nimh.nih.gov/nifti-1, nifti1.h), single file .nii or
// gzipped .nii.gz. NIfTI coordinates are RAS+, DICOM's are LPS+: x and y
// change sign. The writer stores int16 HU (scl_slope 1), the same affine as
// sform (code 1, scanner anatomical) and qform (a rotation, qfac for a
// left-handed grid), units mm.

#include <filesystem>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// Writes `volume` (uniform slices) atomically; gzip when the path ends in
/// ".gz". Throws InputError for a non-uniform volume: resample it first.
void write_nifti(const Volume& volume, const std::filesystem::path& path);

/// Reads a 3-D int16 NIfTI-1 single file (.nii, or gzip content whatever the
/// name), either byte order; the geometry from sform, else qform, else pixdim.
/// Throws ParseError with the byte offset for anything else or data cut short.
Volume read_nifti(const std::filesystem::path& path);

}  // namespace vakhum
