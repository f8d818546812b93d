#include "vakhum/imaging/dicom_scan.h"

#include <algorithm>
#include <optional>

#include "vakhum/io/parallel.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "../io/loadable_module.h"

namespace vakhum {

DicomScan scan_dicom(const std::filesystem::path& path, std::size_t threads,
                     const std::function<void(std::size_t, std::size_t)>& progress) {
  // A folder, a zip archive or a folder inside one (chapter I: "each
  // sequence in a separate .zip file"), or one file.
  InputListing listing = list_input_files(path);
  DicomScan scan;
  scan.problems = std::move(listing.problems);
  const std::vector<std::filesystem::path>& files = listing.files;
  scan.files = files.size();

  std::vector<std::optional<DicomSlice>> headers(files.size());
  std::vector<std::string> reasons(files.size());
  parallel_for(
      files.size(), threads,
      [&](std::size_t index, std::size_t) {
        try {
          headers[index] = read_dicom_header(files[index]);
        } catch (const ParseError& e) {
          reasons[index] = e.what();
        } catch (const ModuleError&) {  // no DICOM at all: not a problem of this file
          throw;
        } catch (const std::exception& e) {  // I/O errors: unreadable file, vanished file
          reasons[index] = files[index].string() + ": " + e.what();
        }
      },
      progress);
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (headers[i]) {
      scan.slices.push_back(std::move(*headers[i]));
    } else {
      scan.problems.push_back(reasons[i] + "; left out");
    }
  }
  return scan;
}

}  // namespace vakhum
