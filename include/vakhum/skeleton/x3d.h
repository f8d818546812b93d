#pragma once
// The humanoid of an animation in X3D, XML encoding (ISO/IEC 19775-1 X3D
// 3.3, Immersive profile plus the H-Anim component, ISO/IEC 19774:2006):
// the same tree as the H-Anim VRML97 file (hanim_vrml.h) with
// HAnimHumanoid (version 2.0), HAnimJoint, HAnimSegment and HAnimSite,
// one TimeSensor and an Orientation- and a PositionInterpolator per moving
// joint, ROUTEd to it. Units: metres.

#include <filesystem>
#include <string>

#include "vakhum/skeleton/animation.h"

namespace vakhum {

/// Writes the X3D file (atomically). A Viewpoint frames the whole motion
/// from the right side (side_view); scene.ground adds the ground plane
/// (ground_corners) as a Shape DEF vakhum_ground.
void write_x3d(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
               const SceneOptions& scene = {});

/// The file's text, as write_x3d writes it.
std::string x3d_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene = {});

}  // namespace vakhum
