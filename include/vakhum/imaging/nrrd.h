#pragma once
// NRRD (http://teem.sourceforge.net/nrrd/format.html, version 4), the format
// 3D Slicer reads natively. A volume is written as one attached-header file:
// type short, space left-posterior-superior (the DICOM patient frame, so no
// axis is flipped), "space directions" = spacing x direction cosines,
// "space origin" = the centre of voxel (0,0,0), raw little-endian data.

#include <filesystem>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// Writes `volume` (uniform slices, see uniform_slice_spacing) atomically.
/// Throws InputError for a non-uniform volume: resample it first.
void write_nrrd(const Volume& volume, const std::filesystem::path& path);

/// Reads a 3-D scalar NRRD with attached header: type short (any of its
/// spellings), encoding raw or gzip, either endian, space
/// left-posterior-superior or right-anterior-superior (converted to LPS),
/// orthogonal space directions. Throws ParseError naming the file and line
/// (or byte offset for the data) for anything else or for data that are cut short.
Volume read_nrrd(const std::filesystem::path& path);

}  // namespace vakhum
