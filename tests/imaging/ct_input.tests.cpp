#include "vakhum/imaging/ct_input.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "synthetic_ct.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

bool any_contains(const std::vector<std::string>& notes, const std::string& text) {
  return std::any_of(notes.begin(), notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

// Two datasets in one folder (synthetic_ct.h).
struct TwoDatasets {
  ScratchDirectory scratch;
  TwoDatasets() { test::write_two_pixel_grids(scratch / "ct"); }
};

TEST(CtInput, a_dataset_is_chosen_by_its_number_from_1_or_its_uid_and_a_bad_choice_names_the_count) {
  const TwoDatasets two;
  const CtInput input = open_ct(two.scratch / "ct");
  ASSERT_EQ(input.dataset_count(), 2u);
  EXPECT_EQ(ct_dataset_index(input, std::size_t{1}), 0u);
  EXPECT_EQ(ct_dataset_index(input, std::size_t{2}), 1u);
  EXPECT_EQ(ct_dataset_index(input, input.datasets[0].frame_of_reference_uid), 0u);
  for (const CtDatasetChoice& bad : {CtDatasetChoice(std::size_t{0}), CtDatasetChoice(std::size_t{3})}) {
    try {
      ct_dataset_index(input, bad);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(": there are 2 dataset(s) in " + (two.scratch / "ct").string()),
                std::string::npos)
          << error.what();
    }
  }
  EXPECT_THROW(ct_dataset_index(input, std::string("1.2.3")), InputError);
}

TEST(CtInput, load_ct_stacks_the_chosen_dataset_and_says_which_of_several_it_is) {
  const TwoDatasets two;
  CtInput input = open_ct(two.scratch / "ct");
  const std::size_t coarse = input.datasets[0].series[0].slices[0].column_spacing > 1.5 ? 0 : 1;
  const std::size_t slices = stack_slices(input.datasets[coarse]).size();
  const Volume volume = load_ct(input, coarse);
  EXPECT_EQ(volume.slices, 6u);
  EXPECT_EQ(volume.slices, slices);
  EXPECT_DOUBLE_EQ(volume.column_spacing, 1.6);
  EXPECT_TRUE(any_contains(input.notes, "holds 2 datasets; using dataset " + std::to_string(coarse + 1)));
}

TEST(CtInput, a_volume_file_is_dataset_1_and_only_that) {
  const ScratchDirectory scratch;
  Volume written;
  written.columns = 3;
  written.rows = 2;
  written.slices = 2;
  written.slice_offsets = {0, 1.5};
  written.voxels = {-1000, -500, 0, 100, 200, 300, 400, 500, 600, 700, 800, 3071};
  write_nrrd(written, scratch / "v.nrrd");
  std::vector<std::string> notes;
  const Volume volume = read_ct(scratch / "v.nrrd", std::size_t{1}, notes);
  EXPECT_EQ(volume.voxels, written.voxels);
  EXPECT_TRUE(notes.empty());
  EXPECT_THROW(read_ct(scratch / "v.nrrd", std::size_t{2}, notes), InputError);
}

TEST(CtInput, a_folder_without_ct_images_says_how_many_files_it_looked_at) {
  const ScratchDirectory scratch;
  std::filesystem::create_directories(scratch / "notes");
  scratch.write("notes/readme.txt", "not DICOM");
  try {
    open_ct(scratch / "notes");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              (scratch / "notes").string() + ": no DICOM CT image found (1 file(s) looked at)");
  }
}

}  // namespace
}  // namespace vakhum
