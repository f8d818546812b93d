// The one exported function of vakhum_dicom.so (dicom_module.h).
#include "dicom_module.h"

#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

// The caller's scoped bytes of `file`, when it had them, as this copy's scope.
template <class Read>
auto in_scope(const std::filesystem::path& file, const std::string_view* scoped_bytes, Read read) {
  if (scoped_bytes == nullptr) return read();
  const InputBytesScope scope(file, *scoped_bytes);
  return read();
}

DicomSlice read_header(const std::filesystem::path& file, const std::string_view* scoped_bytes) {
  return in_scope(file, scoped_bytes, [&] { return read_dicom_header(file); });
}

void decode_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer,
                   const std::string_view* scoped_bytes) {
  in_scope(slice.file, scoped_bytes, [&] { decode_dicom_pixels(slice, hu, buffer); });
}

}  // namespace
}  // namespace vakhum

extern "C" __attribute__((visibility("default"))) const void* vakhum_dicom_module() {
  using namespace vakhum;
  static const DicomModule table{{VAKHUM_VERSION, sizeof(DicomModule)},
                                 &read_header,
                                 &transfer_syntax_name,
                                 &decode_pixels,
                                 &screen_dicom,
                                 &name_based_uid,
                                 &dicom_series_uids,
                                 &dicom_series_files,
                                 &write_dicom_series};
  return &table;
}
