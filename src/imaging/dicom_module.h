#pragma once
// The DICOM functions, which need GDCM, as the module vakhum_dicom.so holds
// them (internal; io/loadable_module.h): dicom_module.cpp forwards the
// public functions of dicom_header.h, dicom_pixels.h, dicom_screen.h and
// dicom_series_writer.h to this table, dicom_module_entry.cpp fills it in
// the module from the same functions. The module's copy of the library has
// globals of its own, so what they hold on the caller's side goes across:
// the thread count resolved, and the bytes of the caller's InputBytesScope
// (io/input_file.h) for the file read, or nullptr.

#include "../io/loadable_module.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/imaging/dicom_pixels.h"
#include "vakhum/imaging/dicom_screen.h"
#include "vakhum/imaging/dicom_series_writer.h"

namespace vakhum {

struct DicomModule {
  ModuleStamp stamp;
  DicomSlice (*read_dicom_header)(const std::filesystem::path&, const std::string_view* scoped_bytes);
  std::string (*transfer_syntax_name)(const std::string&);
  void (*decode_dicom_pixels)(const DicomSlice&, std::int16_t*, std::vector<char>&,
                              const std::string_view* scoped_bytes);
  DicomLayout (*screen_dicom)(std::istream&, const std::string&);
  std::string (*name_based_uid)(std::string_view, std::string_view);
  DicomSeriesUids (*dicom_series_uids)(const DicomSeriesInfo&, const std::string&);
  std::vector<DicomFileBytes> (*dicom_series_files)(const Volume&, const DicomSeriesInfo&, std::size_t, std::size_t,
                                                    std::size_t);
  std::vector<std::filesystem::path> (*write_dicom_series)(const std::filesystem::path&, const Volume&,
                                                           const DicomSeriesInfo&, std::size_t, std::size_t,
                                                           std::size_t);
};

inline constexpr const char* dicom_module_file = "vakhum_dicom.so";
inline constexpr const char* dicom_module_entry = "vakhum_dicom_module";

}  // namespace vakhum
