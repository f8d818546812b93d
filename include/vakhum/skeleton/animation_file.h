#pragma once
// An animation file in the format its name asks for, and where a
// simulation goes: what `vakhum animate` and the Python module share.
//   .wrl  H-Anim 1.1 VRML97 (hanim_vrml.h)
//   .x3d  X3D 3.3 with H-Anim (x3d.h)
//   .glb  glTF 2.0 binary (gltf.h)
// The guide keeps its simulations as HANIMsimulation/<trial>_seg.wrl,
// _bon and _sm (chapter I, vakhum_simulation; trial_animation.h).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/skeleton/animation.h"

namespace vakhum {

/// The endings of the animation formats, for OutputRules::extensions.
inline const std::vector<std::string> animation_extensions = {".wrl", ".x3d", ".glb"};

/// Writes `animation` (atomically) in the format of `path`'s extension;
/// OutputPathError (io/atomic_output.h) for any other extension, before
/// anything is written.
void write_animation_file(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                          const SceneOptions& scene = {});

/// Where the simulation of `trial` (the PGD file's stem) goes for an
/// output `output`: `output` itself when it names an animation file;
/// OUTPUT/HANIMsimulation/<simulation_file_name> with `extension` (wrl,
/// x3d, glb) when it is a folder (an existing one, a name ending in '/', or
/// a name without extension). OutputPathError for a file of another format.
std::filesystem::path simulation_output_path(const std::filesystem::path& output, std::string_view trial,
                                             AnimationStyle style, bool smoothed, std::string_view extension);

}  // namespace vakhum
