#pragma once
// The header of one DICOM image file: what grouping, sorting and stacking
// need (guide chapter II: "all in standard DICOM formats"), read with GDCM
// without the pixel data. Part-10 files and bare data sets (no 128-byte
// preamble, no "DICM", no group 0002, as old GE CT exports) are both read;
// a bare data set is taken as implicit VR little endian unless its first
// element carries a VR (dicom_screen.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>

namespace vakhum {

struct DicomSlice {
  std::filesystem::path file;
  std::string study_uid;               ///< (0020,000D)
  std::string series_uid;              ///< (0020,000E)
  std::string frame_of_reference_uid;  ///< (0020,0052), may be empty
  std::string sop_instance_uid;        ///< (0008,0018)
  std::string modality;                ///< (0008,0060)
  std::string series_description;      ///< (0008,103E)
  std::string transfer_syntax;         ///< UID, "1.2.840.10008.1.2" for a bare data set
  int series_number = 0;               ///< (0020,0011)
  int instance_number = 0;             ///< (0020,0013)
  std::uint32_t columns = 0;           ///< (0028,0011)
  std::uint32_t rows = 0;              ///< (0028,0010)
  std::uint16_t bits_allocated = 0;    ///< (0028,0100)
  std::uint16_t bits_stored = 0;       ///< (0028,0101), BitsAllocated when absent
  std::uint16_t high_bit = 0;          ///< (0028,0102), BitsStored - 1 when absent
  std::uint16_t pixel_representation = 0;  ///< (0028,0103): 0 unsigned, 1 signed
  Eigen::Vector3d position = Eigen::Vector3d::Zero();       ///< ImagePositionPatient, mm
  Eigen::Vector3d row_direction = Eigen::Vector3d::UnitX();  ///< ImageOrientationPatient[0..2]
  Eigen::Vector3d column_direction = Eigen::Vector3d::UnitY();  ///< ImageOrientationPatient[3..5]
  double row_spacing = 0.0;     ///< PixelSpacing[0]: mm between rows
  double column_spacing = 0.0;  ///< PixelSpacing[1]: mm between columns
  double slice_thickness = 0.0; ///< (0018,0050), 0 when absent
  double gantry_tilt = 0.0;     ///< (0018,1120) GantryDetectorTilt, degrees
  double rescale_slope = 1.0;   ///< (0028,1053)
  double rescale_intercept = 0.0;  ///< (0028,1052)
  /// Byte offset of the pixel data value in the file, and its expected length for
  /// native (uncompressed) transfer syntaxes (0 for encapsulated ones).
  std::uint64_t pixel_offset = 0;
  std::uint64_t pixel_bytes = 0;

  /// ImageOrientationPatient row x column: the slice normal.
  Eigen::Vector3d normal() const { return row_direction.cross(column_direction); }
};

/// Largest magnitude accepted for RescaleSlope and RescaleIntercept: a CT
/// rescale is 1 and -1024; beyond 10^6 every HU would be clamped to int16.
constexpr double dicom_max_rescale = 1e6;

/// Reads the header of one image file. The file is first screened
/// (dicom_screen.h): its whole element stream, every length checked against
/// the file, before GDCM reads it. Throws ParseError(file, 0, ...) for a
/// file that is not DICOM, a malformed element stream ("byte 1720: (0010,0010)
/// PN: value length 1426063360 goes past the end of the file (52 bytes left)"),
/// a DICOM object that is not a single-frame grey-level image (no Pixel Data,
/// a structured report, a multi-frame or colour image), BitsStored and
/// HighBit outside BitsAllocated (PS3.3 C.7.6.3.1.1: HighBit below
/// BitsStored - 1 is refused), a rescale of magnitude above
/// dicom_max_rescale or a slope of 0, encapsulated pixel data without a
/// fragment, a JPEG 2000 codestream whose SIZ (components, size, depth)
/// contradicts the header, missing or malformed geometry
/// (ImagePositionPatient, ImageOrientationPatient, PixelSpacing), or
/// native pixel data cut short ("byte 1476: pixel data cut short: 524288
/// bytes expected, 298524 present").
DicomSlice read_dicom_header(const std::filesystem::path& file);

/// The name of a transfer syntax UID ("JPEG Lossless, Non-Hierarchical, First-Order
/// Prediction"), or the UID itself when GDCM does not know it.
std::string transfer_syntax_name(const std::string& uid);

}  // namespace vakhum
