#include "vakhum/imaging/ct_dataset.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "synthetic_ct.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::positions;
using test::SyntheticSeries;

bool any_problem_contains(const std::vector<std::string>& problems, const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(text) != std::string::npos; });
}

std::vector<std::string> all_problems(const std::vector<CtDataset>& datasets) {
  std::vector<std::string> problems;
  for (const auto& d : datasets) {
    problems.insert(problems.end(), d.problems.begin(), d.problems.end());
    for (const auto& s : d.series) problems.insert(problems.end(), s.problems.begin(), s.problems.end());
  }
  return problems;
}

struct TwoSequences {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  TwoSequences() {
    study.size = 40;
    test::write_two_sequences(scratch / "ct", study);
  }
};

TEST(CtDataset, sequences_of_one_frame_form_one_dataset_sorted_by_position_not_file_order) {
  const TwoSequences fixture;
  const DicomScan scan = scan_dicom(fixture.scratch / "ct");
  EXPECT_EQ(scan.files, 41u + 29u);
  EXPECT_TRUE(scan.problems.empty());
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  const CtDataset& d = datasets[0];
  EXPECT_EQ(d.frame_of_reference_uid, fixture.study.frame_uid);
  ASSERT_EQ(d.series.size(), 2u);
  EXPECT_EQ(d.series[0].description, "joint 1 mm");
  EXPECT_EQ(d.series[0].positions, positions(0, 40, 1));
  EXPECT_EQ(d.series[1].positions.front(), 36.0);
  EXPECT_NEAR(d.series[0].spacing, 1.0, 1e-9);
  EXPECT_NEAR(d.series[1].spacing, 3.0, 1e-9);
  EXPECT_NEAR(d.series[1].thickness, 3.0, 1e-9);
  EXPECT_NEAR(d.coverage(), 120.0, 1e-9);
  EXPECT_TRUE(all_problems(datasets).empty()) << all_problems(datasets).front();
}

TEST(CtDataset, stacking_keeps_the_true_positions_and_the_thinner_slices_where_sequences_overlap) {
  const TwoSequences fixture;
  const auto datasets = group_ct_datasets(scan_dicom(fixture.scratch / "ct").slices);
  ASSERT_EQ(datasets.size(), 1u);
  const auto stack = stack_slices(datasets[0]);
  std::vector<double> expected = positions(0, 40, 1);
  for (double z : positions(42, 120, 3)) expected.push_back(z);  // 36 and 39 lie under the 1 mm slices
  ASSERT_EQ(stack.size(), expected.size());
  for (std::size_t k = 0; k < stack.size(); ++k) {
    EXPECT_DOUBLE_EQ(stack[k].position, expected[k]) << k;
    EXPECT_EQ(stack[k].series, expected[k] <= 40 ? 0u : 1u) << k;
  }

  std::vector<std::string> problems;
  const Volume volume = load_volume(datasets[0], problems, 2);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(volume.slices, expected.size());
  EXPECT_EQ(volume.frame_of_reference_uid, fixture.study.frame_uid);
  EXPECT_TRUE(volume.origin.isApprox(Eigen::Vector3d(fixture.study.corner(), fixture.study.corner(), 0.0)));
  for (std::size_t k = 0; k < volume.slices; ++k) EXPECT_DOUBLE_EQ(volume.slice_offsets[k], expected[k]);
  EXPECT_EQ(uniform_slice_spacing(volume), 0.0);
  // HU: the core's ramp 200 + 2z on the axis, the cortical shell, air at the corner.
  const std::size_t centre = volume.columns / 2;  // 40 px of 0.8 mm: pixel 20 is 0.4 mm off axis
  for (std::size_t k = 0; k < volume.slices; ++k) {
    EXPECT_EQ(volume.voxels[voxel_index(volume, centre, centre, k)], 200 + 2 * expected[k]) << k;
    EXPECT_EQ(volume.voxels[voxel_index(volume, 0, 0, k)], -1000);
  }
  EXPECT_EQ(volume.voxels[voxel_index(volume, centre + 18, centre, 3)], 1500);  // 14.8 mm off axis
}

TEST(CtDataset, duplicate_positions_gaps_and_mixed_orientations_are_reported_and_the_rest_is_kept) {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  study.size = 16;
  SyntheticSeries series{{0, 1, 2, 3, 3, 4, 9, 10}, 1.0, 5, "messy"};
  const auto files = test::write_synthetic_series(scratch / "ct", study, series);
  // One more slice of the same series in another orientation (sagittal).
  DicomScan scan = scan_dicom(scratch / "ct");
  SyntheticSeries sagittal = series;
  sagittal.row_direction = Eigen::Vector3d::UnitY();
  sagittal.column_direction = -Eigen::Vector3d::UnitZ();
  test::write_synthetic_slice(scratch / "ct" / "odd", study, sagittal, scan.slices.front().series_uid, 5.0, 99);
  scan = scan_dicom(scratch / "ct");
  ASSERT_EQ(scan.slices.size(), 9u);
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  const DicomSeries& s = datasets[0].series.at(0);
  EXPECT_EQ(s.positions, (std::vector<double>{0, 1, 2, 3, 4, 9, 10}));
  const auto problems = all_problems(datasets);
  EXPECT_TRUE(any_problem_contains(problems, "duplicate position 3 mm")) << problems.size();
  EXPECT_TRUE(any_problem_contains(problems, "gap of 5 mm between 4 mm and 9 mm"));
  EXPECT_TRUE(any_problem_contains(problems, "1 slice(s) with ImageOrientationPatient 0\\1\\0\\0\\0\\-1"));
  EXPECT_TRUE(any_problem_contains(problems, (scratch / "ct" / "odd").string()));
}

TEST(CtDataset, a_gantry_tilt_is_detected_from_the_positions) {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  study.size = 8;
  const auto scan = [&] {
    test::write_synthetic_series(scratch / "ct", study, {positions(0, 9, 1), 1.0, 1, "tilted"});
    DicomScan s = scan_dicom(scratch / "ct");
    for (auto& slice : s.slices) slice.position.y() += 0.1 * slice.position.z();  // shear: atan(0.1) = 5.7 deg
    return s;
  }();
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  EXPECT_NEAR(datasets[0].series[0].tilt_degrees, 5.71, 0.01);
  EXPECT_TRUE(any_problem_contains(all_problems(datasets), "gantry tilt of 5.71 degrees"));
}

TEST(CtDataset, coverage_beyond_1000_mm_is_reported) {
  std::vector<DicomSlice> slices(2);
  for (std::size_t i = 0; i < 2; ++i) {
    slices[i].rows = slices[i].columns = 4;
    slices[i].row_spacing = slices[i].column_spacing = 1;
    slices[i].series_uid = "1.2." + std::to_string(i);
    slices[i].position = Eigen::Vector3d(0, 0, i == 0 ? 0.0 : 1200.0);
  }
  const auto datasets = group_ct_datasets(slices);
  ASSERT_EQ(datasets.size(), 1u);
  EXPECT_DOUBLE_EQ(datasets[0].coverage(), 1200.0);
  EXPECT_TRUE(any_problem_contains(datasets[0].problems, "coverage of 1200 mm exceeds the 1000 mm"));
}

TEST(CtDataset, series_of_another_pixel_grid_form_a_dataset_of_their_own) {
  ScratchDirectory scratch;
  test::write_two_pixel_grids(scratch.operator/(""));
  const auto datasets = group_ct_datasets(scan_dicom(scratch.operator/("")).slices);
  ASSERT_EQ(datasets.size(), 2u);
  EXPECT_TRUE(any_problem_contains(all_problems(datasets), "in-plane grid differs"));
}

TEST(CtDataset, an_empty_folder_gives_no_slices_and_a_missing_one_an_error) {
  ScratchDirectory scratch;
  std::filesystem::create_directories(scratch / "empty");
  const DicomScan scan = scan_dicom(scratch / "empty");
  EXPECT_EQ(scan.files, 0u);
  EXPECT_TRUE(scan.slices.empty());
  EXPECT_TRUE(group_ct_datasets(scan.slices).empty());
  try {
    scan_dicom(scratch / "missing");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (scratch / "missing").string() + ": no such file or folder");
  }
}

TEST(CtDataset, files_that_are_not_images_are_listed_with_the_reason_and_the_scan_goes_on) {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  study.size = 8;
  const auto files = test::write_synthetic_series(scratch / "ct", study, {positions(0, 2, 1), 1.0, 1, "ok"});
  scratch.write("ct/README.txt", "not DICOM at all\n");
  // A non-image DICOM object: a data set with no Rows, Columns or Pixel Data.
  {
    gdcm::Writer writer;
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sop_class{"1.2.840.10008.5.1.4.1.1.88.11"};  // Basic Text SR
    ds.Insert(sop_class.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0018> sop_instance{"1.2.3.4"};
    ds.Insert(sop_instance.GetAsDataElement());
    writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    writer.SetFileName((scratch / "ct" / "report.dcm").c_str());
    ASSERT_TRUE(writer.Write());
  }
  // A slice cut in the middle of its pixel data.
  const std::string whole = read_file(files[0]);
  scratch.write("ct/cut", whole.substr(0, whole.size() - 40));
  const DicomScan scan = scan_dicom(scratch / "ct");
  EXPECT_EQ(scan.slices.size(), 3u);
  ASSERT_EQ(scan.problems.size(), 3u);
  const std::uint64_t offset = read_dicom_header(files[0]).pixel_offset;
  EXPECT_EQ(scan.problems[0], (scratch / "ct" / "README.txt").string() +
                                  ": not a DICOM file (neither a Part-10 file nor a bare data set); left out");
  EXPECT_EQ(scan.problems[1], (scratch / "ct" / "cut").string() + ": byte " + std::to_string(offset) +
                                  ": pixel data cut short: 128 bytes expected, 88 present; left out");
  EXPECT_EQ(scan.problems[2], (scratch / "ct" / "report.dcm").string() +
                                  ": not an image: no Rows, Columns or Pixel Data (SOP Class 1.2.840.10008.5.1.4.1.1.88.11); left out");
}

}  // namespace
}  // namespace vakhum
