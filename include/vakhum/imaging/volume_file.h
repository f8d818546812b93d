#pragma once
// A CT volume given as one file instead of a DICOM folder: NRRD (nrrd.h) or
// NIfTI-1 (nifti.h), as `vakhum ct export` writes them and 3D Slicer, ITK or
// nibabel write them. The `ct` commands take either a DICOM folder (or zip
// archive) or such a file, which is then the one dataset.

#include <filesystem>
#include <optional>

#include "vakhum/imaging/volume.h"

namespace vakhum {

enum class VolumeFileFormat { nrrd, nifti };

/// The format a volume file's name gives: .nrrd, or .nii and .nii.gz (without
/// regard to case); nullopt for any other name (a DICOM folder, archive or file).
std::optional<VolumeFileFormat> volume_file_format(const std::filesystem::path& path);

/// Reads a .nrrd with read_nrrd, a .nii or .nii.gz with read_nifti (an
/// archive member too); throws as they do, and InputError for another name.
Volume read_volume_file(const std::filesystem::path& path);

}  // namespace vakhum
