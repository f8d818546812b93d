#include "vakhum/skeleton/animation_file.h"

#include <algorithm>

#include "vakhum/io/atomic_output.h"
#include "vakhum/skeleton/gltf.h"
#include "vakhum/skeleton/hanim_vrml.h"
#include "vakhum/skeleton/trial_animation.h"
#include "vakhum/skeleton/x3d.h"

namespace vakhum {

namespace fs = std::filesystem;

namespace {

void check_animation_extension(const fs::path& path, const char* or_else) {
  const std::string extension = path.extension().string();
  if (std::find(animation_extensions.begin(), animation_extensions.end(), extension) == animation_extensions.end()) {
    throw OutputPathError(path.string() + ": expected a .wrl, .x3d or .glb file" + or_else);
  }
}

}  // namespace

void write_animation_file(const Animation& animation, AnimationStyle style, const fs::path& path,
                          const SceneOptions& scene) {
  check_animation_extension(path, "");
  const fs::path extension = path.extension();
  if (extension == ".glb") {
    write_gltf_binary(animation, style, path, scene);
  } else if (extension == ".x3d") {
    write_x3d(animation, style, path, scene);
  } else {
    write_hanim_vrml(animation, style, path, scene);
  }
}

fs::path simulation_output_path(const fs::path& output, std::string_view trial, AnimationStyle style, bool smoothed,
                                std::string_view extension) {
  const std::string text = output.string();
  const bool folder = text.ends_with('/') || fs::is_directory(output) || output.extension().empty();
  if (!folder) {
    check_animation_extension(output, ", or a folder");
    return output;
  }
  return output / "HANIMsimulation" / simulation_file_name(trial, style, smoothed, extension);
}

}  // namespace vakhum
