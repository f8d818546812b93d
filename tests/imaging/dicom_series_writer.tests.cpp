#include "vakhum/imaging/dicom_series_writer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "python_check.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_pixels.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_writer.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

// A volume whose every fact is known: 40 columns x 30 rows (not square, so
// that rows and columns cannot be swapped unseen), unequal pixel spacings, an
// oblique orientation, slices 1 mm apart then 3 mm apart (guide Table 1),
// and HU that differ at every voxel, from below -1024 to 2899.
constexpr std::size_t columns = 40, rows = 30;
const std::vector<double> offsets = {0, 1, 2, 3, 6, 9, 12};

int truth_hu(std::size_t c, std::size_t r, std::size_t k) {
  return static_cast<int>((c * 37 + r * 101 + k * 977) % 4000) - 1100;
}

Eigen::Matrix3d truth_direction() {
  return (Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
const Eigen::Vector3d truth_origin(-120.3, 45.25, -600.123456789);

Volume truth_volume() {
  Volume v;
  v.columns = columns;
  v.rows = rows;
  v.slices = offsets.size();
  v.origin = truth_origin;
  v.column_spacing = 0.7;
  v.row_spacing = 0.9;
  v.direction = truth_direction();
  v.slice_offsets = offsets;
  v.voxels.resize(columns * rows * v.slices);
  for (std::size_t k = 0; k < v.slices; ++k) {
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < columns; ++c) {
        v.voxels[c + columns * (r + rows * k)] = static_cast<std::int16_t>(truth_hu(c, r, k));
      }
    }
  }
  return v;
}

DicomSeriesInfo sequence(int number, double thickness) {
  DicomSeriesInfo info;
  info.patient_name = "VAKHUM^synthetic";
  info.patient_id = "subject900";
  info.study_id = "dataset1";
  info.study_description = "dataset1 (up)";
  info.series_number = number;
  info.series_description = number == 1 ? "sequence1: hip joint (1 mm)" : "sequence2: femoral diaphysis (3 mm)";
  info.slice_thickness = thickness;
  return info;
}

// Table 1 in small: sequence1 = slices 0-3 (1 mm), sequence2 = slices 4-6 (3 mm).
void write_dataset(const fs::path& folder, const Volume& volume) {
  write_dicom_series(folder / "sequence1", volume, sequence(1, 1.0), 0, 4);
  write_dicom_series(folder / "sequence2", volume, sequence(2, 3.0), 4);
}

void expect_same_volume(const Volume& read, const Volume& truth) {
  EXPECT_EQ(read.columns, truth.columns);
  EXPECT_EQ(read.rows, truth.rows);
  ASSERT_EQ(read.slices, truth.slices);
  EXPECT_LT((read.origin - truth.origin).norm(), 1e-9);
  EXPECT_NEAR(read.column_spacing, truth.column_spacing, 1e-12);
  EXPECT_NEAR(read.row_spacing, truth.row_spacing, 1e-12);
  EXPECT_LT((read.direction - truth.direction).norm(), 1e-12);
  for (std::size_t k = 0; k < truth.slices; ++k) EXPECT_NEAR(read.slice_offsets[k], truth.slice_offsets[k], 1e-9) << k;
  ASSERT_EQ(read.voxels.size(), truth.voxels.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < truth.voxels.size(); ++i) differ += read.voxels[i] != truth.voxels[i];
  EXPECT_EQ(differ, 0u);
}

TEST(DicomSeriesWriter, our_reader_stacks_the_two_sequences_back_into_the_same_geometry_and_voxels) {
  ScratchDirectory scratch;
  const Volume truth = truth_volume();
  write_dataset(scratch / "dataset1", truth);
  const DicomScan scan = scan_dicom(scratch / "dataset1");
  EXPECT_TRUE(scan.problems.empty()) << scan.problems.front();
  ASSERT_EQ(scan.slices.size(), 7u);
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  EXPECT_TRUE(datasets[0].problems.empty());
  ASSERT_EQ(datasets[0].series.size(), 2u);
  const DicomSeries& first = datasets[0].series[0];
  const DicomSeries& second = datasets[0].series[1];
  EXPECT_EQ(first.series_number, 1);
  EXPECT_EQ(first.description, "sequence1: hip joint (1 mm)");
  EXPECT_DOUBLE_EQ(first.thickness, 1.0);
  EXPECT_NEAR(first.spacing, 1.0, 1e-9);
  EXPECT_EQ(second.series_number, 2);
  EXPECT_DOUBLE_EQ(second.thickness, 3.0);
  EXPECT_NEAR(second.spacing, 3.0, 1e-9);
  EXPECT_TRUE(first.problems.empty() && second.problems.empty());
  for (std::size_t i = 0; i < second.slices.size(); ++i) EXPECT_EQ(second.slices[i].instance_number, int(i) + 1);
  EXPECT_EQ(first.slices[0].modality, "CT");
  EXPECT_EQ(first.slices[0].transfer_syntax, "1.2.840.10008.1.2.1");  // explicit VR little endian
  std::vector<std::string> problems;
  const Volume read = load_volume(datasets[0], problems);
  EXPECT_TRUE(problems.empty());
  expect_same_volume(read, truth);
  EXPECT_EQ(read.frame_of_reference_uid, dicom_series_uids(sequence(1, 1)).frame_of_reference);
}

TEST(DicomSeriesWriter, bytes_in_memory_go_into_one_zip_per_sequence_that_our_reader_reads_as_a_folder) {
  ScratchDirectory scratch;
  const Volume truth = truth_volume();
  for (int s : {1, 2}) {
    std::vector<ZipOutputMember> members;
    auto files = dicom_series_files(truth, sequence(s, s == 1 ? 1.0 : 3.0), s == 1 ? 0 : 4, s == 1 ? 4 : 3);
    for (auto& [name, bytes] : files) {
      members.push_back({std::move(name), std::move(bytes)});
    }
    write_zip_archive(scratch / ("subject900_dataset1_sequence" + std::to_string(s) + ".zip"), members);
  }
  const DicomScan scan = scan_dicom(scratch / "");  // a folder of two archives
  EXPECT_TRUE(scan.problems.empty());
  const auto datasets = group_ct_datasets(scan.slices);
  ASSERT_EQ(datasets.size(), 1u);
  std::vector<std::string> problems;
  expect_same_volume(load_volume(datasets[0], problems), truth);
}

// `vakhum ct info`, as a user runs it, on a folder of one zip per sequence.
TEST(DicomSeriesWriter, ct_info_lists_the_two_sequences_of_the_zips_as_one_dataset_of_12_mm) {
  ScratchDirectory scratch;
  const Volume truth = truth_volume();
  for (int s : {1, 2}) {
    std::vector<ZipOutputMember> members;
    for (auto& [name, bytes] : dicom_series_files(truth, sequence(s, s == 1 ? 1.0 : 3.0), s == 1 ? 0 : 4, 4)) {
      members.push_back({name, std::move(bytes)});
    }
    fs::create_directories(scratch / "vakhum_dicom");
    write_zip_archive(scratch / "vakhum_dicom" / ("subject900_dataset1_sequence" + std::to_string(s) + ".zip"), members,
                      {.deflate_level = 1});
  }
  const std::string command = std::string(VAKHUM_CLI) + " ct info " + (scratch / "vakhum_dicom").string() +
                              " --json >" + (scratch / "info.json").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto info = nlohmann::json::parse(read_file(scratch / "info.json"));
  ASSERT_EQ(info["datasets"].size(), 1u) << info.dump(2);
  const auto& dataset = info["datasets"][0];
  EXPECT_NEAR(dataset["coverage"].get<double>(), 12.0, 1e-9);  // offsets 0 .. 12 (guide Table 1's coverage)
  EXPECT_EQ(dataset["stacked_slices"], 7);
  ASSERT_EQ(dataset["sequences"].size(), 2u);
  EXPECT_EQ(dataset["sequences"][0]["slices"], 4);
  EXPECT_EQ(dataset["sequences"][0]["thickness"], 1.0);
  EXPECT_EQ(dataset["sequences"][1]["slices"], 3);
  EXPECT_EQ(dataset["sequences"][1]["thickness"], 3.0);
  EXPECT_EQ(dataset["sequences"][1]["size"], nlohmann::json({40, 30}));
  EXPECT_EQ(dataset["sequences"][1]["pixel_spacing"], nlohmann::json({0.9, 0.7}));
  EXPECT_TRUE(info["problems"].empty()) << info["problems"].dump();
  EXPECT_TRUE(dataset["problems"].empty()) << dataset["problems"].dump();
}

TEST(DicomSeriesWriter, output_is_bit_identical_from_run_to_run_and_thread_count_to_thread_count) {
  const Volume volume = truth_volume();
  const auto once = dicom_series_files(volume, sequence(2, 3.0), 4, 3, 1);
  const auto again = dicom_series_files(volume, sequence(2, 3.0), 4, 3, 3);
  EXPECT_EQ(once, again);
  ASSERT_EQ(once.size(), 3u);
  // Part 10: 128-byte preamble then "DICM".
  EXPECT_EQ(once[0].second.substr(128, 4), "DICM");
  // Another description is another series; the study and frame stay.
  const DicomSeriesUids a = dicom_series_uids(sequence(2, 3)), b = dicom_series_uids(sequence(1, 1));
  EXPECT_NE(a.series, b.series);
  EXPECT_EQ(a.study, b.study);
  EXPECT_EQ(a.frame_of_reference, b.frame_of_reference);
  DicomSeriesInfo other_dataset = sequence(1, 1);
  other_dataset.study_id = "dataset2";
  const DicomSeriesUids c = dicom_series_uids(other_dataset);
  EXPECT_NE(c.study, b.study);
  EXPECT_NE(c.frame_of_reference, b.frame_of_reference);  // guide Figure 2: two frames
  EXPECT_NE(c.series, b.series);
}

// The catalog and the website hand the readers bytes already in memory
// (InputBytesScope); the DICOM readers live in a module with its own copy
// of the library, so the scope must reach it: here the path does not exist.
TEST(DicomSeriesWriter, header_and_pixels_are_read_from_the_bytes_of_an_input_scope) {
  const Volume volume = truth_volume();
  const auto files = dicom_series_files(volume, sequence(2, 3.0), 4, 1, 1);
  ASSERT_EQ(files.size(), 1u);
  const ScratchDirectory scratch;
  const std::filesystem::path absent = scratch / "not_on_disk.dcm";
  const InputBytesScope scope(absent, files[0].second);
  const DicomSlice slice = read_dicom_header(absent);
  ASSERT_EQ(slice.columns, columns);
  ASSERT_EQ(slice.rows, rows);
  std::vector<std::int16_t> hu(columns * rows);
  std::vector<char> buffer;
  decode_dicom_pixels(slice, hu.data(), buffer);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) ASSERT_EQ(hu[c + columns * r], truth_hu(c, r, 4)) << c << ", " << r;
  }
}

TEST(DicomSeriesWriter, uids_are_valid_and_fit_an_instance_number_under_any_root) {
  const std::regex uid(R"(^(0|[1-9][0-9]*)(\.(0|[1-9][0-9]*))*$)");  // PS3.5 9.1
  for (const std::string root : {"2.25", "1.2.826.0.1.3680043.10.999", "1.2.3.4.5.6.7.8.9.10.11.12.13.14.15.16"}) {
    std::set<std::string> seen;
    for (const std::string name : {"a", "b", "vakhum study\nsubject900\ndataset1"}) {
      const std::string u = name_based_uid(root, name);
      EXPECT_TRUE(std::regex_match(u, uid)) << u;
      EXPECT_LE(u.size() + 7, 64u) << u;
      EXPECT_EQ(u.rfind(root + ".", 0), 0u) << u;
      EXPECT_GE(u.size(), root.size() + 11) << u;  // at least 10 digits of the hash
      EXPECT_TRUE(seen.insert(u).second) << u;
    }
  }
  for (const std::string bad : {"", "1..2", "01.2", "1.2.", "1.a", "1.2.3.4.5.6.7.8.9.10.11.12.13.14.15.16.17"}) {
    EXPECT_THROW(name_based_uid(bad, "x"), InputError) << bad;
  }
}

TEST(DicomSeriesWriter, what_does_not_fit_dicom_is_refused_naming_it) {
  Volume volume = truth_volume();
  const auto refused = [&](const Volume& v, const DicomSeriesInfo& info, std::size_t first, std::size_t count,
                           const std::string& words) {
    SCOPED_TRACE(words);
    try {
      dicom_series_files(v, info, first, count);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused(volume, sequence(1, 0.0), 2, 3, "unevenly spaced");  // offsets 2, 3, 6
  refused(volume, sequence(1, 0.0), 6, 1, "are one");
  refused(volume, sequence(1, 1.0), 7, 1, "beyond the volume");
  DicomSeriesInfo info = sequence(1, 1.0);
  info.series_description = "back\\slash";
  refused(volume, info, 0, 1, "series description");
  info = sequence(1, 1.0);
  info.study_id = "a study id of more than 16";
  refused(volume, info, 0, 1, "study ID");
  info = sequence(0, 1.0);
  refused(volume, info, 0, 1, "series number 0");
  volume.voxels[5 + columns * (3 + rows * 2)] = 32000;  // 32000 + 1024 > 32767
  refused(volume, sequence(1, 1.0), 0, 4, "voxel (5, 3, 2) of 32000 HU");
  EXPECT_NO_THROW(dicom_series_files(volume, sequence(1, 1.0), 0, 2));  // the slices written are checked, not others
  volume.voxels.pop_back();
  EXPECT_THROW(dicom_series_files(volume, sequence(1, 1.0)), ParseError);  // check_volume
}

// pydicom, an independent reader, on every file: the geometry against the
// truth above, the values of the tags, and every pixel. pydicom validates
// every value against its VR as it converts it (reading_validation_mode =
// RAISE), and the script converts them all.
TEST(DicomSeriesWriter, pydicom_reads_every_file_with_the_right_position_spacing_thickness_and_pixels) {
  if (!test::python_has("pydicom")) VAKHUM_SKIP_OR_FAIL("python3-pydicom is not installed");
  ScratchDirectory scratch;
  const Volume truth = truth_volume();
  write_dataset(scratch / "dataset1", truth);
  // The truth, for the script: per slice its file, IPP, thickness, step, and HU.
  nlohmann::json expected = nlohmann::json::array();
  const Eigen::Matrix3d d = truth_direction();
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const bool thin = k < 4;
    const Eigen::Vector3d ipp = truth_origin + d.col(2) * offsets[k];
    std::string hu;
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < columns; ++c) hu += std::to_string(truth_hu(c, r, k)) + " ";
    expected.push_back({{"folder", thin ? "sequence1" : "sequence2"},
                        {"instance", thin ? k + 1 : k - 3},
                        {"ipp", {ipp.x(), ipp.y(), ipp.z()}},
                        {"thickness", thin ? 1.0 : 3.0},
                        {"step", thin ? 1.0 : 3.0},
                        {"hu", hu}});
  }
  write_file_atomically(scratch / "expected.json", expected.dump());
  nlohmann::json iop = {d(0, 0), d(1, 0), d(2, 0), d(0, 1), d(1, 1), d(2, 1)};
  write_file_atomically(scratch / "iop.json", iop.dump());
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
import json, os, sys, numpy, pydicom, pydicom.config, uuid
pydicom.config.settings.reading_validation_mode = pydicom.config.RAISE
root = os.path.dirname(sys.argv[0])
expected = json.load(open(root + '/expected.json'))
iop = json.load(open(root + '/iop.json'))
files = {}
for folder in ('sequence1', 'sequence2'):
    for name in os.listdir(root + '/dataset1/' + folder):
        ds = pydicom.dcmread(root + '/dataset1/' + folder + '/' + name)
        for element in ds:  # every value converted, and so validated
            element.value
        files[(folder, int(ds.InstanceNumber))] = ds
assert len(files) == len(expected), len(files)
close = lambda a, b, tol: all(abs(float(x) - float(y)) <= tol for x, y in zip(a, b)) and len(a) == len(b)
uids = set()
for e in expected:
    ds = files[(e['folder'], e['instance'])]
    what = e['folder'] + ' ' + str(e['instance'])
    assert ds.file_meta.TransferSyntaxUID == '1.2.840.10008.1.2.1', what
    assert ds.file_meta.MediaStorageSOPClassUID == ds.SOPClassUID == '1.2.840.10008.5.1.4.1.1.2', what
    assert ds.file_meta.MediaStorageSOPInstanceUID == ds.SOPInstanceUID, what
    assert ds.Modality == 'CT' and ds.PatientID == 'subject900' and ds.StudyID == 'dataset1', what
    assert str(ds.PatientName) == 'VAKHUM^synthetic' and ds.StudyDescription == 'dataset1 (up)', what
    assert ds.SeriesNumber == (1 if e['folder'] == 'sequence1' else 2), what
    assert close(ds.ImagePositionPatient, e['ipp'], 1e-9), (what, ds.ImagePositionPatient, e['ipp'])
    assert close(ds.ImageOrientationPatient, iop, 1e-12), (what, ds.ImageOrientationPatient)
    assert close(ds.PixelSpacing, [0.9, 0.7], 0), (what, ds.PixelSpacing)  # row spacing, then column spacing
    assert float(ds.SliceThickness) == e['thickness'], (what, ds.SliceThickness)
    assert close([ds.SpacingBetweenSlices], [e['step']], 1e-9), what
    assert (ds.Rows, ds.Columns) == (30, 40), what
    assert (ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation) == (16, 16, 15, 1), what
    assert (ds.RescaleIntercept, ds.RescaleSlope, ds.SamplesPerPixel) == (-1024, 1, 1), what
    assert ds.PhotometricInterpretation == 'MONOCHROME2', what
    hu = ds.pixel_array.astype(numpy.int32) * int(ds.RescaleSlope) + int(ds.RescaleIntercept)
    truth = numpy.array(e['hu'].split(), dtype=numpy.int32).reshape(30, 40)
    assert (hu == truth).all(), (what, int((hu != truth).sum()))
    for u in (ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID):
        assert u.startswith('2.25.'), u
        first = u.split('.')[2]
        assert uuid.UUID(int=int(first)).version == 8, u  # RFC 9562 version 8
    uids.add(ds.SOPInstanceUID)
    assert 'StudyDate' in ds and ds.StudyDate == '', what
assert len(uids) == len(expected)
print('ok', len(files))
)",
                                           ok);
  EXPECT_TRUE(ok) << out;
  EXPECT_EQ(out, "ok 7\n");
}

}  // namespace
}  // namespace vakhum
