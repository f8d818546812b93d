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
//   - a camera (cameras[0], perspective, yfov pi/4) on a root node
//     "right_side_view" at side_view's position: from the right side,
//     looking along -z, framing the whole motion (glTF cameras look along
//     their node's -z with +y up, as VRML's Viewpoint does);
//   - with SceneOptions::ground, a root node "ground" with a one-quad mesh
//     (ground_corners) and a double-sided grey material.
// Accessors of POSITION and of animation input carry min/max, as the
// specification requires; buffer views are 4-byte aligned. The JSON is a
// nlohmann::ordered_json document (io/glb_writer.h: floats as the doubles of
// their float32 values); the H-Anim VRML and X3D writers walk the same
// scene (src/skeleton/scene_walk.h) in the same order.

#include <filesystem>
#include <string>

#include "vakhum/skeleton/animation.h"

namespace vakhum {

/// Writes the .glb (atomically).
void write_gltf_binary(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                       const SceneOptions& scene = {});

/// The .glb bytes, as write_gltf_binary writes them.
std::string gltf_binary(const Animation& animation, AnimationStyle style, const SceneOptions& scene = {});

}  // namespace vakhum
