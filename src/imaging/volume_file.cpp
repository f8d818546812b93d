#include "vakhum/imaging/volume_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

std::optional<VolumeFileFormat> volume_file_format(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name.ends_with(".nrrd")) return VolumeFileFormat::nrrd;
  if (name.ends_with(".nii") || name.ends_with(".nii.gz")) return VolumeFileFormat::nifti;
  return std::nullopt;
}

Volume read_volume_file(const std::filesystem::path& path) {
  const auto format = volume_file_format(path);
  if (!format) throw InputError(path.string() + ": not a volume file: expected a name ending in .nrrd, .nii or .nii.gz");
  return *format == VolumeFileFormat::nrrd ? read_nrrd(path) : read_nifti(path);
}

}  // namespace vakhum
