// The full lower-limb skeleton (skeleton/full_skeleton.h): guide chapter V.
#include "vakhum/skeleton/full_skeleton.h"

#include <Eigen/Geometry>

#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/alignment.h"

namespace vakhum {

bool in_upper_dataset(const BoneIdentity& bone) {
  const std::string segment = table3_segment_of(bone);
  return segment == "pelvis" || segment.ends_with("_thigh") || segment.ends_with("_patella");
}

RigidTransform ct_to_scene() {
  RigidTransform t;
  t.rotation << 0, -1, 0,  //
      0, 0, 1,             //
      -1, 0, 0;
  return t;
}

Animation full_skeleton(std::vector<AnimationShape> up, std::vector<AnimationShape> low,
                        const Eigen::Matrix4d& low_to_up, std::string name) {
  if (up.empty() && low.empty()) throw InputError(name + ": no bone to draw");
  for (AnimationShape& bone : low) bone.mesh = align_mesh(bone.mesh, low_to_up);  // D_low->up = C . D_low
  Animation skeleton;
  skeleton.name = std::move(name);
  skeleton.frames = 1;
  skeleton.interval = 1.0;
  AnimationJoint root;
  root.name = "HumanoidRoot";
  root.global = {RigidTransform{}};
  skeleton.joints.push_back(root);
  const RigidTransform turn = ct_to_scene();
  Eigen::AlignedBox3d all;
  for (std::vector<AnimationShape>* bones : {&up, &low}) {
    for (AnimationShape& bone : *bones) {
      Eigen::AlignedBox3d box;
      for (Eigen::Vector3d& v : bone.mesh.vertices) box.extend(v = turn(v));
      all.extend(box);
      AnimationJoint joint;
      joint.name = bone.name;
      joint.parent = 0;
      joint.segment_name = bone.name;
      if (!box.isEmpty()) joint.center = box.center();
      joint.global = {RigidTransform{}};
      joint.shapes.push_back(std::move(bone));
      skeleton.joints.push_back(std::move(joint));
    }
  }
  if (!all.isEmpty()) skeleton.joints[0].center = all.center();
  return skeleton;
}

}  // namespace vakhum
