#pragma once
// The animation as glTF 2.0 binary (.glb; Khronos glTF 2.0 specification,
// §4.4 GLB file format), for today's viewers (three.js, Blender, ...).
//
// Layout:
//   - one node per joint, named after it, in the joint hierarchy (the
//     scene's root is HumanoidRoot); a joint that carries shapes has a mesh
//     (named after its H-Anim segment) with one triangle primitive per shape,
//     positions in the reference posture (float32, metres), uint32 indices,
//     one material per side (segments) or a bone-white one (bones);
//   - node TRS: translation t and rotation R of joint_local_motion (glTF
//     nodes have no centre: p -> R p + t directly), frame 1 as the rest value;
//   - one animation "<name>": for each moving joint a rotation channel
//     (quaternion x y z w, signs made continuous frame to frame) and a
//     translation channel (metres), LINEAR samplers sharing one time
//     accessor t = (n - 1) * interval, s.
// Accessors of POSITION and of animation input carry min/max, as the
// specification requires; buffer views are 4-byte aligned.

#include <filesystem>
#include <string>

#include "vakhum/skeleton/animation.h"

namespace vakhum {

/// Writes the .glb (atomically).
void write_gltf_binary(const Animation& animation, AnimationStyle style, const std::filesystem::path& path);

/// The .glb bytes, as write_gltf_binary writes them.
std::string gltf_binary(const Animation& animation, AnimationStyle style);

}  // namespace vakhum
