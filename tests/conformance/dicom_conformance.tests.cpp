// DICOM files from other projects (../shared/reference/dicom, SOURCES.md):
// pydicom's CT_small.dcm (Part-10, explicit VR) and three GE CT slices from
// ALBA without preamble or meta header (implicit VR). ExpectedSeries values are
// pydicom 2.3.1's (SOURCES.md), and, where python3-pydicom is installed,
// every pixel is compared with what pydicom decodes now.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "../test_support/skip.h"
#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_pixels.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

const std::filesystem::path dicom_dir = std::filesystem::path(VAKHUM_REFERENCE_DIR) / "dicom";

#define REQUIRE_REFERENCE()                                                         \
  if (!std::filesystem::exists(dicom_dir)) VAKHUM_SKIP_OR_FAIL(dicom_dir << " is absent (../shared/reference)")

std::vector<std::int16_t> decode(const DicomSlice& slice) {
  std::vector<std::int16_t> hu(std::size_t{slice.rows} * slice.columns);
  std::vector<char> buffer;
  decode_dicom_pixels(slice, hu.data(), buffer);
  return hu;
}

struct ExpectedSeries {
  const char* file;
  unsigned size;
  double spacing, z, thickness;
  long stored_min, stored_max, stored_sum, first;
};

class DicomConformance : public testing::TestWithParam<ExpectedSeries> {};

TEST_P(DicomConformance, header_and_pixels_agree_with_pydicom_2_3_1) {
  REQUIRE_REFERENCE();
  const ExpectedSeries& e = GetParam();
  const DicomSlice slice = read_dicom_header(dicom_dir / e.file);
  EXPECT_EQ(slice.rows, e.size);
  EXPECT_EQ(slice.columns, e.size);
  EXPECT_NEAR(slice.row_spacing, e.spacing, 1e-6);
  EXPECT_NEAR(slice.column_spacing, e.spacing, 1e-6);
  EXPECT_NEAR(slice.position.z(), e.z, 1e-6);
  EXPECT_NEAR(slice.slice_thickness, e.thickness, 1e-6);
  EXPECT_EQ(slice.rescale_slope, 1.0);
  EXPECT_EQ(slice.rescale_intercept, -1024.0);
  EXPECT_EQ(slice.modality, "CT");
  const auto hu = decode(slice);
  const long pixels = static_cast<long>(hu.size());
  EXPECT_EQ(*std::min_element(hu.begin(), hu.end()), e.stored_min - 1024);
  EXPECT_EQ(*std::max_element(hu.begin(), hu.end()), e.stored_max - 1024);
  EXPECT_EQ(std::accumulate(hu.begin(), hu.end(), 0L), e.stored_sum - 1024 * pixels);
  EXPECT_EQ(hu[0], e.first - 1024);
}

INSTANTIATE_TEST_SUITE_P(
    Reference, DicomConformance,
    testing::Values(ExpectedSeries{"CT_small.dcm", 128, 0.661468, -75.699997, 5.0, 128, 2191, 14826310, 175},
                    ExpectedSeries{"alba_ge_ct/1.2.840.113619.2.30.1.1762288646.2052.1034313897.698", 512, 0.742188, -36.5,
                             3.0, -2000, 2723, 8192993, -2000},
                    ExpectedSeries{"alba_ge_ct/1.2.840.113619.2.30.1.1762288646.2052.1034313897.699", 512, 0.742188, -38.5,
                             3.0, -2000, 2635, 7832032, -2000},
                    ExpectedSeries{"alba_ge_ct/1.2.840.113619.2.30.1.1762288646.2052.1034313897.700", 512, 0.742188, -40.5,
                             3.0, -2000, 2626, 7535284, -2000}));

TEST(DicomConformanceStack, the_three_ge_slices_without_meta_header_stack_by_position_2_mm_apart) {
  REQUIRE_REFERENCE();
  const DicomScan scan = scan_dicom(dicom_dir / "alba_ge_ct");
  EXPECT_TRUE(scan.problems.empty());
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  ASSERT_EQ(datasets[0].series.size(), 1u);
  const DicomSeries& series = datasets[0].series[0];
  EXPECT_EQ(series.positions, (std::vector<double>{-40.5, -38.5, -36.5}));
  EXPECT_DOUBLE_EQ(series.spacing, 2.0);  // SpacingBetweenSlices says 4.5: positions win
  EXPECT_EQ(series.slices[0].instance_number, 4);
  std::vector<std::string> problems;
  const Volume volume = load_volume(datasets[0], problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(volume.slices, 3u);
  EXPECT_NEAR(volume.origin.z(), -40.5, 1e-9);
  EXPECT_DOUBLE_EQ(uniform_slice_spacing(volume), 2.0);
}

TEST(DicomConformanceStack, every_pixel_equals_pydicoms_modality_lut_output) {
  REQUIRE_REFERENCE();
  if (!test::python_has("pydicom")) VAKHUM_SKIP_OR_FAIL("python3-pydicom is not installed");
  ScratchDirectory scratch;
  const DicomScan scan = scan_dicom(dicom_dir);
  ASSERT_EQ(scan.slices.size(), 4u);
  std::string script = R"(
import sys, pydicom, numpy
from pydicom.pixel_data_handlers.util import apply_modality_lut
for source, target in zip(sys.argv[1::2], sys.argv[2::2]):
    ds = pydicom.dcmread(source, force=True)
    if "TransferSyntaxUID" not in ds.file_meta:
        ds.file_meta.TransferSyntaxUID = pydicom.uid.ImplicitVRLittleEndian
    apply_modality_lut(ds.pixel_array, ds).astype("<i2").tofile(target)
)";
  write_file_atomically(scratch / "dump.py", script);
  std::string command = "/usr/bin/python3 " + (scratch / "dump.py").string();
  for (std::size_t i = 0; i < scan.slices.size(); ++i) {
    command += " '" + scan.slices[i].file.string() + "' '" + (scratch / std::to_string(i)).string() + "'";
  }
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (std::size_t i = 0; i < scan.slices.size(); ++i) {
    const auto ours = decode(scan.slices[i]);
    const std::string theirs = read_file(scratch / std::to_string(i));
    ASSERT_EQ(theirs.size(), ours.size() * 2) << scan.slices[i].file;
    EXPECT_EQ(std::memcmp(theirs.data(), ours.data(), theirs.size()), 0) << scan.slices[i].file;
  }
}

}  // namespace
}  // namespace vakhum
