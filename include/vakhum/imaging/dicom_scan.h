#pragma once
// Finding the DICOM images under a folder (guide chapter II: "storing the
// images of successive sequences within the same directory"). Every regular
// file is tried, whatever its name: VAKHUM and scanner exports often have no
// extension. Files that are not usable images are listed with the reason and
// the scan goes on.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/imaging/dicom_header.h"

namespace vakhum {

struct DicomScan {
  std::vector<DicomSlice> slices;     ///< the image headers, in path order
  std::vector<std::string> problems;  ///< "FILE: why it was left out", in path order
  std::size_t files = 0;              ///< regular files looked at
};

/// Reads the headers of every file under `path` (recursively; `path` may also be
/// one file) on `threads` threads (0: all cores). Throws InputError if `path`
/// does not exist; an empty folder gives an empty scan.
DicomScan scan_dicom(const std::filesystem::path& path, std::size_t threads = 0,
                     const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace vakhum
