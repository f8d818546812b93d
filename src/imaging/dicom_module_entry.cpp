// The one exported function of vakhum_dicom.so (dicom_module.h).
#include "dicom_module.h"

extern "C" __attribute__((visibility("default"))) const void* vakhum_dicom_module() {
  using namespace vakhum;
  static const DicomModule table{{VAKHUM_VERSION, sizeof(DicomModule)},
                                 &read_dicom_header,
                                 &transfer_syntax_name,
                                 &decode_dicom_pixels,
                                 &screen_dicom,
                                 &name_based_uid,
                                 &dicom_series_uids,
                                 &dicom_series_files,
                                 &write_dicom_series};
  return &table;
}
