#include "vakhum/skeleton/animation_file.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/skeleton/trial_animation.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;

// The guide's names (chapter I, vakhum_simulation): HANIMsimulation/<trial>_seg.wrl, _bon, _sm.
TEST(SimulationOutputPath, a_folder_gets_the_guides_name_inside_hanimsimulation) {
  const ScratchDirectory dir;
  EXPECT_EQ(simulation_output_path(dir.path(), "walking3", AnimationStyle::bones, true, "wrl"),
            dir / "HANIMsimulation/walking3_bon_sm.wrl");
  EXPECT_EQ(simulation_output_path("out/", "walking3", AnimationStyle::segments, false, "glb"),
            fs::path("out/") / "HANIMsimulation/walking3_seg.glb");
  EXPECT_EQ(simulation_output_path("out", "walking3", AnimationStyle::segments, true, "x3d"),
            fs::path("out/HANIMsimulation/walking3_seg_sm.x3d"));
}

TEST(SimulationOutputPath, a_file_is_itself_when_its_extension_names_a_writer) {
  EXPECT_EQ(simulation_output_path("a/walk.glb", "walking3", AnimationStyle::bones, false, "wrl"), fs::path("a/walk.glb"));
  EXPECT_EQ(simulation_output_path("walk.x3d", "t", AnimationStyle::bones, false, "wrl"), fs::path("walk.x3d"));
  try {
    simulation_output_path("walk.obj", "t", AnimationStyle::bones, false, "wrl");
    FAIL() << "no OutputPathError";
  } catch (const OutputPathError& error) {
    EXPECT_EQ(std::string(error.what()), "walk.obj: expected a .wrl, .x3d or .glb file, or a folder");
  }
}

TEST(WriteAnimationFile, the_format_follows_the_extension_and_another_is_refused_before_writing) {
  const ScratchDirectory dir;
  const TrialAnimation made = trial_animation(example_trial(), "walk", {});
  write_animation_file(made.animation, made.style, dir / "a.glb");
  write_animation_file(made.animation, made.style, dir / "a.x3d");
  write_animation_file(made.animation, made.style, dir / "a.wrl");
  EXPECT_EQ(read_file_head(dir / "a.glb", 4), "glTF");  // GLB magic (glTF 2.0 §4.4.2)
  EXPECT_EQ(read_file_head(dir / "a.x3d", 5), "<?xml");
  EXPECT_EQ(read_file_head(dir / "a.wrl", 15), "#VRML V2.0 utf8");
  EXPECT_THROW(write_animation_file(made.animation, made.style, dir / "a.obj"), OutputPathError);
  EXPECT_FALSE(fs::exists(dir / "a.obj"));
}

}  // namespace
}  // namespace vakhum
