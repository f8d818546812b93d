#pragma once
// The H-Anim 1.1 humanoid of an animation in VRML97 (the HANIMsimulation
// files of vakhum_simulation, guide Chapter II "vakhum_simulation" and
// chapter VI). The file is standalone: it declares the four H-Anim 1.1
// PROTOs (Humanoid, Joint, Segment, Site) itself, no EXTERNPROTO, no Inline.
//
// Layout:
//   - PROTO Humanoid/Joint/Segment/Site (H-Anim 1.1 interfaces, bodies as
//     the specification's: Joint and Site a Transform, Segment a Group);
//   - Viewpoint from the right side framing the whole motion (side_view:
//     the box of every frame), bound first;
//   - with SceneOptions::ground, the ground plane (ground_corners) as
//     DEF vakhum_ground Shape, an IndexedFaceSet drawn from both sides;
//   - DEF hanim_<name> Humanoid { humanoidBody [ the joint tree ] joints [...]
//     segments [...] sites [...] }: each Joint (DEF hanim_<joint>) has its
//     centre in the reference posture; each Segment (DEF hanim_<segment>)
//     carries its shapes as IndexedFaceSets in the reference posture and a
//     Site (DEF hanim_<landmark>_pt) at each landmark; every Joint's
//     rotation/translation fields hold frame 1;
//   - DEF hanim_clock TimeSensor { cycleInterval = Animation::duration(), loop };
//   - for each joint that moves (joint_moves): DEF <joint>_rotation
//     OrientationInterpolator and DEF <joint>_translation PositionInterpolator,
//     key (n - 1) / (frames - 1) for frame n, values transform_fields of
//     joint_local_motion, ROUTEd from the clock to the joint's set_rotation
//     and set_translation.
// Units: metres (H-Anim 1.1), 8 decimals; geometry 7 decimals (1e-4 mm).

#include <filesystem>

#include "vakhum/skeleton/animation.h"

namespace vakhum {

/// Writes the humanoid (atomically: a temporary file renamed at the end).
void write_hanim_vrml(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                      const SceneOptions& scene = {});

/// The file's text, as write_hanim_vrml writes it.
std::string hanim_vrml_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene = {});

}  // namespace vakhum
