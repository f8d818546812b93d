#include "vakhum/imaging/dicom_scan.h"

#include <algorithm>
#include <optional>

#include "vakhum/imaging/parallel_for.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

DicomScan scan_dicom(const std::filesystem::path& path, std::size_t threads,
                     const std::function<void(std::size_t, std::size_t)>& progress) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path, error)) throw InputError(path.string() + ": no such file or folder");
  DicomScan scan;
  std::vector<fs::path> files;
  if (fs::is_directory(path, error)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, error), end;
    for (; !error && it != end; it.increment(error)) {
      if (it->is_regular_file(error)) files.push_back(it->path());
    }
    if (error) scan.problems.push_back(path.string() + ": folder not read to the end: " + error.message());
  } else {
    files.push_back(path);
  }
  std::sort(files.begin(), files.end());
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
