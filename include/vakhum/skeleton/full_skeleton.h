#pragma once
// The full lower-limb skeleton of a subject (guide chapter V, §5.2), as one
// still scene for the writers of skeleton/animation.h (gltf_binary, x3d,
// hanim_vrml): the bones of the upper CT dataset D_up as they are, those of
// the lower one D_low moved into the upper CT frame by C_low->up,
//   D_low->up = C_low->up . D_low                                   (§5.2)
// (align_mesh), the transform `skeleton assemble` applies to its files.
//
// Frame of the scene: the upper CT frame, DICOM patient coordinates (LPS: x
// to the patient's left, y posterior, z to the head), turned into the
// axes of the animations (y up, x anterior, z right) so that a glTF viewer
// (+y up) shows the subject standing:
//   (x, y, z)_scene = (-y, z, -x)_CT,  a rotation (det +1), mm.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/skeleton/animation.h"
#include "vakhum/skeleton/bone_names.h"

namespace vakhum {

/// Whether a bone was scanned in D_up: the iliac bone, femur and patella of
/// chapter V's Figure 6, with the other bones of their Table 3 segments
/// (pelvis: sacrum, L4, L5, coccyx; thigh: the fabella); else D_low (the
/// shank's tibia and fibula, the foot).
bool in_upper_dataset(const BoneIdentity& bone);

/// The rotation from the upper CT frame (LPS) into the scene's axes above.
RigidTransform ct_to_scene();

/// The skeleton named `name` as a one-frame Animation: HumanoidRoot, then
/// one still joint per bone (named after its shape, `up` first, then
/// `low`), each carrying its bone as its one shape; `low` moved by
/// `low_to_up` (align_mesh: a general 4x4, a mirroring one keeps the
/// triangles outward), then every bone by ct_to_scene. Joint centres are the
/// centres of the bones' boxes (the root's, of the whole skeleton).
/// InputError when there is no bone at all.
Animation full_skeleton(std::vector<AnimationShape> up, std::vector<AnimationShape> low,
                        const Eigen::Matrix4d& low_to_up, std::string name);

}  // namespace vakhum
