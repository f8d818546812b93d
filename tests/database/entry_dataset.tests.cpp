// A CT entry's dataset, found through the catalog of a small tree laid out
// as chapter I describes it: dataset1 in two sequence archives (a 1 mm and
// a 3 mm sequence that overlap, Table 1), dataset2 in a third, another
// study; a femur (dataset1's bone) and a tibia (dataset2's). The fixture's
// CT is tests/imaging/synthetic_ct.h's: a cylinder of cortical bone (1500
// HU, 12 <= r <= 20 mm about the z axis) in air, so the values expected
// come from the construction, and the PNG is decoded with libpng.
#include "vakhum/database/entry_dataset.h"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>

#include "../imaging/synthetic_ct.h"
#include "../test_support/scratch.h"
#include "../surface/test_meshes.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/imaging/slice_overlay.h"
#include "vakhum/imaging/slice_preview.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_writer.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;

// Zips the files of `folder` (flat) into `archive`.
void zip_folder(const fs::path& folder, const fs::path& archive) {
  std::vector<ZipOutputMember> members;
  std::vector<fs::path> files;
  for (const auto& file : fs::directory_iterator(folder)) files.push_back(file.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) members.push_back({file.filename().string(), read_file(file)});
  fs::create_directories(archive.parent_path());
  write_zip_archive(archive, members, {.deflate_level = 1});
}

struct CtTree {
  ScratchDirectory scratch;
  fs::path root = scratch / "vakhum";
  std::unique_ptr<Catalog> catalog;

  CtTree() {
    const fs::path staging = scratch / "staging";
    const test::SyntheticStudy up = test::new_study(), low = test::new_study();
    test::write_synthetic_series(staging / "d1s1", up, {test::positions(0, 40, 1), 1.0, 1, "joint 1 mm"}, 7);
    test::write_synthetic_series(staging / "d1s2", up, {test::positions(36, 120, 3), 3.0, 2, "diaphysis 3 mm"}, 8);
    test::write_synthetic_series(staging / "d2s1", low, {test::positions(0, 10, 1), 1.0, 1, "knee 1 mm"}, 9);
    const fs::path dicom = root / "DATA/vakhum_dicom";
    zip_folder(staging / "d1s1", dicom / "subj006_dataset1_sequence1.zip");
    zip_folder(staging / "d1s2", dicom / "subj006_dataset1_sequence2.zip");
    zip_folder(staging / "d2s1", dicom / "subj006_dataset2_sequence1.zip");
    // The femur: a 60 mm square prism about the cylinder, z 10 to 100.
    fs::create_directories(staging / "femur");
    write_stl(test::box({-30, -30, 10}, {30, 30, 100}), staging / "femur" / "femur_r.stl");
    zip_folder(staging / "femur", root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
    fs::create_directories(staging / "tibia");
    write_stl(test::box({-5, -5, 0}, {5, 5, 8}), staging / "tibia" / "tibia_r.stl");
    zip_folder(staging / "tibia", root / "DATA/vakhum_stl/subj006_tibia_r_full.zip");
    index_repository(root);
    catalog = open_catalog(default_catalog_path(root).string(), true);
  }

  CatalogEntry first(const std::string& archive) const {
    for (const CatalogEntry& e : catalog->entries()) {
      if (e.archive == archive) return e;
    }
    ADD_FAILURE() << "no entry in " << archive;
    return {};
  }
};

const CtTree& tree() {
  static const CtTree t;
  return t;
}

// A PNG decoded by libpng as 8-bit RGB.
struct Decoded {
  unsigned width = 0, height = 0;
  bool colour = false;
  std::vector<unsigned char> rgb;
  Rgb at(unsigned column, unsigned row) const {
    const std::size_t i = 3 * (std::size_t{row} * width + column);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Decoded decode(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_memory(&image, png.data(), png.size())) << image.message;
  Decoded out;
  out.width = image.width;
  out.height = image.height;
  out.colour = (image.format & PNG_FORMAT_FLAG_COLOR) != 0;
  image.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) << image.message;
  return out;
}

TEST(EntryDataset, a_ct_entry_gives_every_sequence_of_its_dataset_and_the_meshes_of_that_datasets_bones) {
  const CtTree& t = tree();
  const EntryDataset d1 = entry_dataset(*t.catalog, t.first("DATA/vakhum_dicom/subj006_dataset1_sequence2.zip"));
  EXPECT_EQ(d1.subject, "subject006");
  EXPECT_EQ(d1.dataset, 1);
  EXPECT_EQ(d1.slices.size(), 41u + 29u);  // both sequences, all their files
  for (const CatalogEntry& e : d1.slices) EXPECT_NE(e.archive, "DATA/vakhum_dicom/subj006_dataset2_sequence1.zip");
  ASSERT_EQ(d1.overlays.size(), 1u);
  EXPECT_EQ(d1.overlays[0].path, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");

  const EntryDataset d2 = entry_dataset(*t.catalog, t.first("DATA/vakhum_dicom/subj006_dataset2_sequence1.zip"));
  EXPECT_EQ(d2.slices.size(), 11u);
  ASSERT_EQ(d2.overlays.size(), 1u);
  EXPECT_EQ(d2.overlays[0].path, "DATA/vakhum_stl/subj006_tibia_r_full.zip/tibia_r.stl");

  EXPECT_THROW(entry_dataset(*t.catalog, d1.overlays[0]), InputError);  // a mesh is not a CT entry
}

TEST(EntryDataset, the_volume_stacks_both_sequences_thinnest_first_and_the_description_gives_the_planes_ranges) {
  const CtTree& t = tree();
  const EntryDataset d1 = entry_dataset(*t.catalog, t.first("DATA/vakhum_dicom/subj006_dataset1_sequence1.zip"));
  std::vector<std::string> problems;
  const Volume volume = load_entry_dataset(t.root, d1, problems);
  // z 0..40 every 1 mm, then the 3 mm slices beyond 40.5 (42..120): 41 + 27.
  EXPECT_EQ(volume.slices, 68u);
  EXPECT_EQ(volume.columns, 84u);
  const nlohmann::json j = entry_dataset_json(d1, volume);
  EXPECT_EQ(j["size"], nlohmann::json({84, 84, 68}));
  EXPECT_EQ(j["subject"], "subject006");
  EXPECT_EQ(j["dataset"], 1);
  EXPECT_EQ(j["uniform"], false);
  EXPECT_NEAR(j["planes"]["axial"]["min"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["planes"]["axial"]["max"].get<double>(), 120.0, 1e-9);
  EXPECT_NEAR(j["planes"]["axial"]["step"].get<double>(), 1.0, 1e-9);
  const double corner = test::SyntheticStudy{}.corner();  // -33.2 mm
  EXPECT_NEAR(j["planes"]["sagittal"]["min"].get<double>(), corner, 1e-4);
  EXPECT_NEAR(j["planes"]["sagittal"]["max"].get<double>(), -corner, 1e-4);
  EXPECT_NEAR(j["planes"]["coronal"]["step"].get<double>(), 0.8, 1e-6);
  ASSERT_EQ(j["overlays"].size(), 1u);
  EXPECT_EQ(j["overlays"][0]["bone"], "femur");
  EXPECT_EQ(j["overlays"][0]["id"], d1.overlays[0].id);
}

TEST(EntryDataset, the_slice_png_is_bright_in_bone_with_the_bone_window_and_the_femur_contour_is_drawn) {
  const CtTree& t = tree();
  const EntryDataset d1 = entry_dataset(*t.catalog, t.first("DATA/vakhum_dicom/subj006_dataset1_sequence1.zip"));
  std::vector<std::string> problems;
  const Volume volume = load_entry_dataset(t.root, d1, problems);
  SlicePreviewOptions options;
  options.at = 60.0;  // axial, z = 60: the 3 mm sequence, inside the femur's prism
  const Decoded plain = decode(slice_preview_png(volume, options));
  // The axial image covers the 84 x 84 grid at its 0.8 mm pixels; pixel (c, r)
  // is at x = corner + 0.8 c, y = corner + 0.8 r.
  EXPECT_EQ(plain.width, 84u);
  EXPECT_EQ(plain.height, 84u);
  EXPECT_FALSE(plain.colour);
  const double corner = test::SyntheticStudy{}.corner();
  const auto column_of = [&](double x) { return static_cast<unsigned>(std::lround((x - corner) / 0.8)); };
  // Bone (x = 16 mm, 1500 HU) is white with the bone window (400, 1800), air black.
  EXPECT_EQ(plain.at(column_of(16), column_of(0))[0], 255);
  EXPECT_EQ(plain.at(column_of(-30), column_of(25))[0], 0);
  // The core at z = 60 is 200 + 2 z = 320 HU: (320 - (400 - 900)) / 1800 of full scale.
  EXPECT_NEAR(plain.at(column_of(0), column_of(0))[0], 255.0 * 820 / 1800, 1.0);

  const TriMesh femur = read_mesh(t.root / d1.overlays[0].path);
  const Decoded overlaid = decode(slice_preview_png(volume, options, {{"femur_r", &femur}}));
  EXPECT_TRUE(overlaid.colour);
  const Rgb red = overlay_colour(0);
  // The prism's section is the square |x|, |y| = 30 mm: its sides are drawn, the bone inside is not.
  for (const double y : {-20.0, 0.0, 20.0}) {
    EXPECT_EQ(overlaid.at(column_of(30), column_of(y)), red) << "x = 30, y = " << y;
    EXPECT_EQ(overlaid.at(column_of(-30), column_of(y)), red) << "x = -30, y = " << y;
    EXPECT_EQ(overlaid.at(column_of(y), column_of(30)), red) << "y = 30, x = " << y;
  }
  EXPECT_EQ(overlaid.at(column_of(16), column_of(0)), (Rgb{255, 255, 255}));
  // Below the prism (z = 5) the femur does not cross the plane: no red anywhere.
  options.at = 5.0;
  const Decoded below = decode(slice_preview_png(volume, options, {{"femur_r", &femur}}));
  bool any_red = false;
  for (unsigned row = 0; row < below.height; ++row) {
    for (unsigned column = 0; column < below.width; ++column) any_red = any_red || below.at(column, row) == red;
  }
  EXPECT_FALSE(any_red);
  // A plane outside the volume is refused.
  options.at = 500.0;
  EXPECT_THROW(slice_preview_png(volume, options), InputError);
}

}  // namespace
}  // namespace vakhum
