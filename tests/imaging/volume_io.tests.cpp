// NRRD and NIfTI export of a Volume, read back by our readers and by
// independent ones (VTK's vtkNrrdReader, nibabel), and the PNG slice outputs.
#include <gtest/gtest.h>
#include <png.h>

#include "../test_support/skip.h"
#include "../test_support/scratch.h"
#include "python_check.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/imaging/png_writer.h"
#include "vakhum/imaging/volume_file.h"
#include "vakhum/imaging/volume_resampling.h"
#include "vakhum/imaging/window_level.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// A small volume with an oblique, left-handed-free frame and distinct voxels.
Volume test_volume() {
  Volume v;
  v.frame_of_reference_uid = "1.2.826.0.1.3680043.2.1125.1";
  v.columns = 16;  // vtkNrrdReader (VTK 9.1) takes a short first axis for vector components
  v.rows = 4;
  v.slices = 3;
  v.origin = Eigen::Vector3d(-120.5, -80.25, 333.0);
  v.column_spacing = 0.75;
  v.row_spacing = 0.8;
  const double c = std::cos(0.3), s = std::sin(0.3);
  v.direction << c, -s, 0, s, c, 0, 0, 0, 1;
  v.slice_offsets = {0, 2.5, 5.0};
  for (std::size_t i = 0; i < 16 * 4 * 3; ++i) v.voxels.push_back(static_cast<std::int16_t>(-1024 + 97 * static_cast<int>(i)));
  return v;
}

void expect_same_volume(const Volume& a, const Volume& b, double tolerance) {
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.slices, b.slices);
  EXPECT_TRUE(a.origin.isApprox(b.origin, tolerance)) << b.origin.transpose();
  EXPECT_NEAR(a.column_spacing, b.column_spacing, tolerance);
  EXPECT_NEAR(a.row_spacing, b.row_spacing, tolerance);
  EXPECT_TRUE(a.direction.isApprox(b.direction, tolerance)) << b.direction;
  ASSERT_EQ(a.slice_offsets.size(), b.slice_offsets.size());
  for (std::size_t k = 0; k < a.slices; ++k) EXPECT_NEAR(a.slice_offsets[k], b.slice_offsets[k], tolerance);
  EXPECT_EQ(a.voxels, b.voxels);
}

TEST(VolumeFile, reads_nrrd_and_nifti_by_the_name_and_knows_no_other) {
  ScratchDirectory scratch;
  const Volume volume = test_volume();
  write_nrrd(volume, scratch / "v.NRRD");
  write_nifti(volume, scratch / "v.nii.gz");
  EXPECT_EQ(volume_file_format("a/b.Nii.GZ"), VolumeFileFormat::nifti);
  EXPECT_EQ(volume_file_format("b.nii"), VolumeFileFormat::nifti);
  EXPECT_EQ(volume_file_format("b.nrrd"), VolumeFileFormat::nrrd);
  EXPECT_FALSE(volume_file_format("dicom/IM0001"));
  EXPECT_FALSE(volume_file_format("ct.zip"));
  EXPECT_FALSE(volume_file_format("nii"));
  for (const char* name : {"v.NRRD", "v.nii.gz"}) {
    Volume back = read_volume_file(scratch / name);
    back.frame_of_reference_uid = volume.frame_of_reference_uid;
    expect_same_volume(volume, back, 1e-4);
  }
  EXPECT_THROW(read_volume_file(scratch / "v.png"), InputError);
}

TEST(FinestUniformSpacing, is_the_in_plane_spacing_and_the_smallest_step_of_uneven_slices) {
  Volume volume = test_volume();  // evenly spaced: 0, 2.5, 5
  EXPECT_FALSE(finest_uniform_spacing(volume));
  volume.slice_offsets = {0, 1.0, 4.0};  // a 1 mm step, then 3 mm (guide Table 1)
  const auto spacing = finest_uniform_spacing(volume);
  ASSERT_TRUE(spacing);
  EXPECT_EQ(*spacing, Eigen::Vector3d(0.75, 0.8, 1.0));
  volume.slices = 1;
  volume.slice_offsets = {0};
  volume.voxels.resize(16 * 4);
  EXPECT_FALSE(finest_uniform_spacing(volume)) << "one slice has no step";
}

TEST(VolumeIo, nrrd_round_trips_with_its_geometry) {
  ScratchDirectory scratch;
  const Volume volume = test_volume();
  write_nrrd(volume, scratch / "v.nrrd");
  Volume back = read_nrrd(scratch / "v.nrrd");
  back.frame_of_reference_uid = volume.frame_of_reference_uid;
  expect_same_volume(volume, back, 1e-12);
}

TEST(VolumeIo, nrrd_export_reads_back_in_vtk_with_the_same_geometry) {
  if (!test::python_has("vtkmodules.vtkIOImage")) VAKHUM_SKIP_OR_FAIL("python3-vtk9 is not installed");
  ScratchDirectory scratch;
  Volume volume = test_volume();
  volume.direction.setIdentity();  // vtkImageData (VTK 9.1) has no direction matrix
  write_nrrd(volume, scratch / "v.nrrd");
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
from vtkmodules.vtkIOImage import vtkNrrdReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkNrrdReader()
r.SetFileName(")" + (scratch / "v.nrrd").string() + R"(")
r.Update()
image = r.GetOutput()
a = vtk_to_numpy(image.GetPointData().GetScalars())
print(image.GetDimensions(), "%.6f %.6f %.6f" % image.GetSpacing(), "%.6f %.6f %.6f" % image.GetOrigin(), a.dtype, int(a.sum()), int(a.ravel()[7]))
)", ok);
  ASSERT_TRUE(ok) << out;
  long sum = 0;
  for (const auto v : volume.voxels) sum += v;
  EXPECT_EQ(out, "(16, 4, 3) 0.750000 0.800000 2.500000 -120.500000 -80.250000 333.000000 int16 " + std::to_string(sum) +
                     " " + std::to_string(volume.voxels[7]) + "\n");
}

TEST(VolumeIo, nifti_round_trips_plain_and_gzipped) {
  ScratchDirectory scratch;
  const Volume volume = test_volume();
  for (const char* name : {"v.nii", "v.nii.gz"}) {
    write_nifti(volume, scratch / name);
    Volume back = read_nifti(scratch / name);
    back.frame_of_reference_uid = volume.frame_of_reference_uid;
    expect_same_volume(volume, back, 1e-5);  // float32 header fields
  }
  EXPECT_LT(std::filesystem::file_size(scratch / "v.nii.gz"), std::filesystem::file_size(scratch / "v.nii"));
}

TEST(VolumeIo, nifti_export_has_the_ras_affine_in_nibabel) {
  if (!test::python_has("nibabel")) VAKHUM_SKIP_OR_FAIL("python3-nibabel is not installed");
  ScratchDirectory scratch;
  const Volume volume = test_volume();
  write_nifti(volume, scratch / "v.nii.gz");
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
import nibabel, numpy
image = nibabel.load(")" + (scratch / "v.nii.gz").string() + R"(")
a = numpy.asanyarray(image.dataobj)
q = image.get_qform()
s = image.get_sform()
print(a.shape, a.dtype, int(a.sum()), int(a[1, 2, 0]), int(image.header["qform_code"]), int(image.header["sform_code"]))
print(" ".join("%.4f" % x for x in s[:3].ravel()))
print("qform==sform", numpy.allclose(q, s, atol=1e-4))
)", ok);
  ASSERT_TRUE(ok) << out;
  long sum = 0;
  for (const auto v : volume.voxels) sum += v;
  // RAS = diag(-1, -1, 1) LPS; columns spacing * direction, last column the origin.
  const Eigen::Matrix3d d = volume.direction;
  char affine[512];
  std::snprintf(affine, sizeof affine, "%.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f",
                -d(0, 0) * 0.75, -d(0, 1) * 0.8, -d(0, 2) * 2.5 + 0.0, 120.5, -d(1, 0) * 0.75, -d(1, 1) * 0.8,
                -d(1, 2) * 2.5 + 0.0, 80.25, d(2, 0) * 0.75, d(2, 1) * 0.8, d(2, 2) * 2.5, 333.0);
  EXPECT_EQ(out, "(16, 4, 3) int16 " + std::to_string(sum) + " " + std::to_string(volume.voxels[voxel_index(volume, 1, 2, 0)]) +
                     " 1 1\n" + affine + "\nqform==sform True\n");
}

TEST(VolumeIo, export_of_unevenly_spaced_slices_asks_for_resampling) {
  ScratchDirectory scratch;
  Volume volume = test_volume();
  volume.slice_offsets = {0, 1, 4};
  EXPECT_THROW(write_nrrd(volume, scratch / "v.nrrd"), InputError);
  EXPECT_THROW(write_nifti(volume, scratch / "v.nii"), InputError);
  EXPECT_FALSE(std::filesystem::exists(scratch / "v.nrrd"));
}

struct BadVolumeFile {
  const char* name;
  std::string bytes;
  std::size_t line;
  const char* message;
};

class VolumeReaders : public testing::TestWithParam<BadVolumeFile> {};

TEST_P(VolumeReaders, malformed_files_are_refused_with_file_place_and_reason) {
  ScratchDirectory scratch;
  const auto file = scratch.write(GetParam().name, GetParam().bytes);
  try {
    if (file.extension() == ".nrrd") {
      read_nrrd(file);
    } else {
      read_nifti(file);
    }
    FAIL() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), GetParam().line);
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

const std::string nrrd_header =
    "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 2 2 2\n"
    "space directions: (1,0,0) (0,1,0) (0,0,1)\nendian: little\nencoding: raw\nspace origin: (0,0,0)\n\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, VolumeReaders,
    testing::Values(BadVolumeFile{"magic.nrrd", "P5\n", 1, "not a NRRD file"},
                    BadVolumeFile{"cut.nrrd", nrrd_header + std::string(10, '\0'), 0,
                                  "byte 172: data cut short: 16 bytes expected, 10 present"},
                    BadVolumeFile{"float.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\n\n0000", 2,
                                  "type 'float' is not supported"},
                    BadVolumeFile{"huge.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 100000 100000 100000\n\n", 4,
                                  "need more data than the file's 0 bytes"},
                    BadVolumeFile{"short.nii", std::string(100, '\0'), 0, "byte 0: 100 bytes, too short"},
                    BadVolumeFile{"nosize.nii", std::string(400, '\0'), 0, "byte 0: sizeof_hdr is not 348"}));

// Reads a PNG back with libpng: (width, height, bit depth, colour type, first sample).
std::array<unsigned, 5> png_summary(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, file.c_str()));
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  const bool sixteen = image.format & PNG_FORMAT_FLAG_LINEAR;
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr));
  const unsigned first = sixteen ? reinterpret_cast<const std::uint16_t*>(pixels.data())[0] : pixels[0];
  return {image.width, image.height, sixteen ? 16u : 8u, (image.format & PNG_FORMAT_FLAG_COLOR) ? 3u : 1u, first};
}

TEST(SliceOutput, windows_map_hu_to_grey_and_pngs_read_back) {
  const Window bone = parse_window("bone");
  EXPECT_DOUBLE_EQ(bone.centre, 400);
  EXPECT_DOUBLE_EQ(bone.width, 1800);
  EXPECT_DOUBLE_EQ(parse_window("-600, 1500").centre, -600);
  EXPECT_THROW(parse_window("brain"), InputError);
  EXPECT_THROW(parse_window("40,0"), InputError);
  const std::vector<float> hu{-1000, -500, 400, 1300, 3000, 0};
  EXPECT_EQ(apply_window(hu, bone), (std::vector<std::uint8_t>{0, 0, 128, 255, 255, 71}));

  ScratchDirectory scratch;
  write_png_grey8(scratch / "g.png", 3, 2, apply_window(hu, bone));
  write_png_rgb8(scratch / "c.png", 1, 2, {255, 0, 0, 0, 255, 0});
  write_png_hu16(scratch / "h.png", 3, 2, hu);
  EXPECT_EQ(png_summary(scratch / "g.png"), (std::array<unsigned, 5>{3, 2, 8, 1, 0}));
  EXPECT_EQ(png_summary(scratch / "c.png"), (std::array<unsigned, 5>{1, 2, 8, 3, 255}));
  // libpng's simplified API returns 16-bit samples unchanged for a linear grey image.
  EXPECT_EQ(png_summary(scratch / "h.png"), (std::array<unsigned, 5>{3, 2, 16, 1, 32768 - 1000}));
  EXPECT_THROW(write_png_grey8(scratch / "bad.png", 3, 3, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace vakhum
