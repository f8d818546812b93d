#include "vakhum/imaging/dicom_pixels.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "synthetic_ct.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// The decoded HU of one synthetic slice at z = 30 in `syntax`.
std::vector<std::int16_t> decode_synthetic(gdcm::TransferSyntax::TSType syntax, DicomSlice* header = nullptr) {
  ScratchDirectory scratch;
  const DicomSlice slice = read_dicom_header(test::write_one_slice(scratch / "ct", syntax, 48));
  if (header) *header = slice;
  std::vector<std::int16_t> hu(std::size_t{slice.rows} * slice.columns);
  std::vector<char> buffer;
  decode_dicom_pixels(slice, hu.data(), buffer);
  return hu;
}

TEST(DicomPixels, header_gives_the_geometry_and_the_rescale) {
  DicomSlice slice;
  decode_synthetic(gdcm::TransferSyntax::ExplicitVRLittleEndian, &slice);
  EXPECT_EQ(slice.rows, 48u);
  EXPECT_EQ(slice.columns, 48u);
  EXPECT_EQ(slice.bits_allocated, 16u);
  EXPECT_EQ(slice.pixel_representation, 1u);
  EXPECT_DOUBLE_EQ(slice.row_spacing, 0.8);
  EXPECT_DOUBLE_EQ(slice.column_spacing, 0.8);
  EXPECT_NEAR(slice.position.z(), 30.0, 1e-9);
  EXPECT_NEAR(slice.position.x(), -0.5 * 0.8 * 47, 1e-9);
  EXPECT_EQ(slice.normal(), Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(slice.rescale_intercept, -1024.0);
  EXPECT_DOUBLE_EQ(slice.rescale_slope, 1.0);
  EXPECT_DOUBLE_EQ(slice.slice_thickness, 1.0);
  EXPECT_EQ(slice.modality, "CT");
  EXPECT_EQ(slice.transfer_syntax, "1.2.840.10008.1.2.1");
}

TEST(DicomPixels, uncompressed_rle_and_jpeg_lossless_decode_to_the_same_hounsfield_units) {
  const auto native = decode_synthetic(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  // Pixel (24, 24) is 0.4 mm from the axis: core, 200 + 2 * 30.
  EXPECT_EQ(native[24 * 48 + 24], 260);
  EXPECT_EQ(native[24 * 48 + 40], 1500);  // 13.2 mm off axis: cortical shell
  EXPECT_EQ(native[0], -1000);
  EXPECT_EQ(decode_synthetic(gdcm::TransferSyntax::RLELossless), native);
  EXPECT_EQ(decode_synthetic(gdcm::TransferSyntax::JPEGLosslessProcess14_1), native);
  EXPECT_EQ(decode_synthetic(gdcm::TransferSyntax::ImplicitVRLittleEndian), native);
}

TEST(DicomPixels, a_transfer_syntax_gdcm_cannot_decode_is_refused_by_name) {
  ScratchDirectory scratch;
  // Same length UID: JPEG Lossless SV1 (...4.70) becomes JPIP Referenced (...4.94).
  std::string bytes = read_file(
      test::write_one_slice(scratch / "ct", gdcm::TransferSyntax::JPEGLosslessProcess14_1));
  const std::size_t at = bytes.find("1.2.840.10008.1.2.4.70");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 22, "1.2.840.10008.1.2.4.94");
  const auto file = scratch.write("jpip.dcm", bytes);
  try {
    const DicomSlice slice = read_dicom_header(file);
    std::vector<std::int16_t> hu(256);
    std::vector<char> buffer;
    decode_dicom_pixels(slice, hu.data(), buffer);
    FAIL() << "decoded";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find("1.2.840.10008.1.2.4.94"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vakhum
