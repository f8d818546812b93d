// The public DICOM functions, forwarded to vakhum_dicom.so, which is loaded
// on the first call (dicom_module.h). A thread count of 0 is resolved here,
// where the program's --threads is known (io/parallel.h), and the bytes of
// this thread's InputBytesScope are looked up here (io/input_file.h).
#include "dicom_module.h"

#include "vakhum/io/input_file.h"
#include "vakhum/io/parallel.h"

namespace vakhum {
namespace {

const DicomModule& dicom() {
  return module_table<DicomModule>(dicom_module_file, dicom_module_entry, "DICOM", VAKHUM_VERSION);
}

std::size_t threads_or_default(std::size_t threads) { return threads == 0 ? default_thread_count() : threads; }

}  // namespace

DicomSlice read_dicom_header(const std::filesystem::path& file) {
  return dicom().read_dicom_header(file, InputBytesScope::bytes_for(file));
}

std::string transfer_syntax_name(const std::string& uid) { return dicom().transfer_syntax_name(uid); }

void decode_dicom_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer) {
  dicom().decode_dicom_pixels(slice, hu, buffer, InputBytesScope::bytes_for(slice.file));
}

DicomLayout screen_dicom(std::istream& in, const std::string& name) { return dicom().screen_dicom(in, name); }

std::string name_based_uid(std::string_view root, std::string_view name) {
  return dicom().name_based_uid(root, name);
}

DicomSeriesUids dicom_series_uids(const DicomSeriesInfo& info, const std::string& frame_of_reference_uid) {
  return dicom().dicom_series_uids(info, frame_of_reference_uid);
}

std::vector<DicomFileBytes> dicom_series_files(const Volume& volume, const DicomSeriesInfo& info, std::size_t first,
                                               std::size_t count, std::size_t threads) {
  return dicom().dicom_series_files(volume, info, first, count, threads_or_default(threads));
}

std::vector<std::filesystem::path> write_dicom_series(const std::filesystem::path& folder, const Volume& volume,
                                                      const DicomSeriesInfo& info, std::size_t first,
                                                      std::size_t count, std::size_t threads) {
  return dicom().write_dicom_series(folder, volume, info, first, count, threads_or_default(threads));
}

}  // namespace vakhum
