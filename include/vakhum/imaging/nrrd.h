#pragma once
// NRRD (http://teem.sourceforge.net/nrrd/format.html, version 4), the format
// 3D Slicer reads natively. A volume is written as one attached-header file:
// type short, space left-posterior-superior (the DICOM patient frame, so no
// axis is flipped), "space directions" = spacing x direction cosines,
// "space origin" = the centre of voxel (0,0,0), raw little-endian data.

#include <cstdint>
#include <filesystem>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// Writes `volume` (uniform slices, see uniform_slice_spacing) atomically.
/// Throws InputError for a non-uniform volume: resample it first.
void write_nrrd(const Volume& volume, const std::filesystem::path& path);

/// Largest voxel data read: 4 GiB (2^31 int16 voxels). A gzip-encoded NRRD
/// is inflated to at most the size its `sizes` give.
constexpr std::uint64_t nrrd_max_bytes = std::uint64_t{4} << 30;

/// Reads a 3-D scalar NRRD with attached header: type short (any of its
/// spellings), encoding raw or gzip, either endian, space
/// left-posterior-superior or right-anterior-superior (converted to LPS),
/// orthogonal space directions. `sizes` are checked before anything is
/// allocated: against the bytes after the header (raw: 2 a voxel; gzip: at
/// most 1100 voxels a byte) and against nrrd_max_bytes. Throws ParseError
/// naming the file and line (or byte offset for the data) for anything else
/// or for data that are cut short.
Volume read_nrrd(const std::filesystem::path& path);

}  // namespace vakhum
