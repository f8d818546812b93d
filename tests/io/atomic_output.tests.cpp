#include "vakhum/io/atomic_output.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "../test_support/scratch.h"
#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& path) { return read_file(path); }

// Everything in `folder`, hidden names included: a run leaves no staging folder.
std::size_t entries_in(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++n;
  return n;
}

TEST(OutputSet, commit_moves_every_output_into_place_and_leaves_no_staging_folder) {
  ScratchDirectory dir;
  OutputSet outputs;
  const fs::path png = outputs.add(dir / "slice.png", {.extensions = {".png"}});
  const fs::path svg = outputs.add(dir / "slice.svg", {.extensions = {".svg"}});
  EXPECT_EQ(png.filename(), "slice.png");  // same name, so writers that read the extension work
  EXPECT_NE(png, dir / "slice.png");
  write_file_atomically(png, "png");
  write_file_atomically(svg, "svg");
  EXPECT_FALSE(fs::exists(dir / "slice.png"));  // nothing under the real names before commit
  outputs.commit();
  EXPECT_EQ(contents(dir / "slice.png"), "png");
  EXPECT_EQ(contents(dir / "slice.svg"), "svg");
  EXPECT_EQ(entries_in(dir / ""), 2u);
}

TEST(OutputSet, without_commit_nothing_is_written_and_an_existing_file_is_untouched) {
  ScratchDirectory dir;
  dir.write("keep.csv", "keep me");
  {
    OutputSet outputs;
    write_file_atomically(outputs.add(dir / "keep.csv"), "new");
    write_file_atomically(outputs.add(dir / "other.csv"), "new");
    // an exception, an early return: the destructor cleans up
  }
  EXPECT_EQ(contents(dir / "keep.csv"), "keep me");
  EXPECT_FALSE(fs::exists(dir / "other.csv"));
  EXPECT_EQ(entries_in(dir / ""), 1u);
}

TEST(OutputSet, commit_replaces_an_existing_file) {
  ScratchDirectory dir;
  dir.write("poses.csv", "old");
  OutputSet outputs;
  write_file_atomically(outputs.add(dir / "poses.csv"), "new");
  outputs.commit();
  EXPECT_EQ(contents(dir / "poses.csv"), "new");
  EXPECT_EQ(entries_in(dir / ""), 1u);
}

TEST(OutputSet, refuses_a_destination_before_any_work_with_the_reason) {
  ScratchDirectory dir;
  OutputSet outputs;
  const auto refused = [&](const fs::path& path, const OutputRules& rules, const std::string& why) {
    try {
      outputs.add(path, rules);
      ADD_FAILURE() << path << " was accepted";
    } catch (const OutputPathError& error) {
      EXPECT_NE(std::string(error.what()).find(why), std::string::npos) << error.what();
      EXPECT_EQ(std::string(error.what()).rfind(path.string(), 0), 0u) << "the message begins with the path";
    }
  };
  refused(dir / "missing" / "x.glb", {}, "no such folder");
  refused(dir / "x.jpg", {.extensions = {".png"}}, "unknown output format '.jpg': expected .png");
  refused(dir / "x", {.extensions = {".nii", ".nii.gz"}}, "no file extension");
  refused(dir / "", {}, "is a folder");
  refused(dir.write("file", "x") / "x.png", {}, "is not a folder");
  outputs.add(dir / "a.png");
  refused(dir / "." / "a.png", {}, "given twice");
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(OutputSet, refuses_a_member_of_a_zip_archive) {
  ScratchDirectory dir;
  int error = 0;
  zip_t* zip = zip_open((dir / "a.zip").c_str(), ZIP_CREATE, &error);
  ASSERT_NE(zip, nullptr);
  zip_source_t* source = zip_source_buffer(zip, "x", 1, 0);
  ASSERT_GE(zip_file_add(zip, "m.stl", source, 0), 0);
  ASSERT_EQ(zip_close(zip), 0);
  OutputSet outputs;
  EXPECT_THROW(outputs.add(dir / "a.zip" / "out.stl"), OutputPathError);
  EXPECT_THROW(check_output_path(dir / "a.zip" / "out.stl"), OutputPathError);
}

TEST(OutputSet, accepts_extensions_in_any_case_and_double_extensions) {
  ScratchDirectory dir;
  EXPECT_NO_THROW(check_output_path(dir / "x.PNG", {.extensions = {".png"}}));
  EXPECT_NO_THROW(check_output_path(dir / "x.nii.gz", {.extensions = {".nii", ".nii.gz"}}));
  EXPECT_THROW(check_output_path(dir / ".png", {.extensions = {".png"}}), OutputPathError);
}

TEST(OutputSet, create_parents_makes_the_folders_at_commit_only) {
  ScratchDirectory dir;
  {
    OutputSet outputs;
    write_file_atomically(outputs.add(dir / "a" / "b" / "x.csv", {.create_parents = true}), "x");
    EXPECT_FALSE(fs::exists(dir / "a"));
  }
  EXPECT_FALSE(fs::exists(dir / "a"));  // a failed run leaves no folder
  OutputSet outputs;
  write_file_atomically(outputs.add(dir / "a" / "b" / "x.csv", {.create_parents = true}), "x");
  outputs.commit();
  EXPECT_EQ(contents(dir / "a" / "b" / "x.csv"), "x");
  EXPECT_EQ(entries_in(dir / ""), 1u);
}

TEST(OutputSet, an_output_never_written_is_skipped) {
  ScratchDirectory dir;
  OutputSet outputs;
  write_file_atomically(outputs.add(dir / "written.txt"), "x");
  outputs.add(dir / "optional.txt");
  outputs.commit();
  EXPECT_TRUE(fs::exists(dir / "written.txt"));
  EXPECT_FALSE(fs::exists(dir / "optional.txt"));
}

TEST(OutputSet, a_folder_output_replaces_an_earlier_one_that_holds_its_marker) {
  ScratchDirectory dir;
  fs::create_directories(dir / "bake");
  dir.write("bake/bake.pvd", "old");
  dir.write("bake/frame_000009.vtp", "old");
  OutputSet outputs;
  const fs::path staged = outputs.add(dir / "bake/", {.folder = true, .folder_marker = "bake.pvd"});
  fs::create_directories(staged);
  write_file_atomically(staged / "bake.pvd", "new");
  outputs.commit();
  EXPECT_EQ(contents(dir / "bake" / "bake.pvd"), "new");
  EXPECT_FALSE(fs::exists(dir / "bake" / "frame_000009.vtp"));  // replaced whole
  fs::create_directories(dir / "photos");
  OutputSet again;
  EXPECT_THROW(again.add(dir / "photos", {.folder = true, .folder_marker = "photos.pvd"}), OutputPathError);
}

TEST(OutputSet, a_failed_commit_puts_every_destination_back) {
  ScratchDirectory dir;
  dir.write("a.txt", "old a");
  OutputSet outputs;
  write_file_atomically(outputs.add(dir / "a.txt"), "new a");
  write_file_atomically(outputs.add(dir / "new" / "b.txt", {.create_parents = true}), "new b");
  write_file_atomically(outputs.add(dir / "c.txt"), "new c");
  // Between the checks and the commit, c.txt became a folder: the commit
  // fails there, after a.txt and b.txt were moved into place.
  fs::create_directories(dir / "c.txt");
  dir.write("c.txt/inside", "keep");
  EXPECT_THROW(outputs.commit(), std::runtime_error);
  EXPECT_EQ(contents(dir / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(contents(dir / "c.txt" / "inside"), "keep");
}

TEST(OutputSet, check_output_folder_accepts_a_folder_to_be_made_in_an_existing_one) {
  ScratchDirectory dir;
  EXPECT_NO_THROW(check_output_folder(dir / "aligned"));
  EXPECT_NO_THROW(check_output_folder(dir / ""));
  EXPECT_THROW(check_output_folder(dir / "no" / "aligned"), OutputPathError);
  EXPECT_NO_THROW(check_output_folder(dir / "no" / "aligned", true));
  EXPECT_THROW(check_output_folder(dir.write("file", "x")), OutputPathError);
  EXPECT_FALSE(fs::exists(dir / "aligned"));
}

TEST(AtomicOutput, a_missing_folder_is_an_output_path_error) {
  ScratchDirectory dir;
  EXPECT_THROW(write_file_atomically(dir / "missing" / "x.csv", "x"), OutputPathError);
}

}  // namespace
}  // namespace vakhum
