// The scene walk of the simulation writers (scene_walk.h).
#include "scene_walk.h"

namespace vakhum {
namespace {

void walk_joint(const Animation& animation, std::size_t j, std::size_t depth, SceneEmitter& emitter) {
  const AnimationJoint& joint = animation.joints[j];
  emitter.begin_joint(j, depth,
                      joint_moves(animation, j) ? std::optional(joint_local_motion(animation, j, 0)) : std::nullopt);
  if (!joint.segment_name.empty()) {
    emitter.begin_segment(j, depth);
    for (const AnimationShape& shape : joint.shapes) emitter.shape(j, shape, depth);
    for (std::size_t i = 0; i < joint.sites.names.size(); ++i) emitter.site(j, i, depth);
    emitter.end_segment(j, depth);
  }
  for (const std::size_t child : joint_children(animation, j)) walk_joint(animation, child, depth + 1, emitter);
  emitter.end_joint(j, depth);
}

}  // namespace

std::vector<std::size_t> joint_children(const Animation& animation, std::size_t joint) {
  std::vector<std::size_t> children;
  for (std::size_t c = joint + 1; c < animation.joints.size(); ++c) {  // parents come first
    if (animation.joints[c].parent == joint) children.push_back(c);
  }
  return children;
}

void walk_scene(const Animation& animation, SceneEmitter& emitter) {
  emitter.begin_scene();
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    if (animation.joints[j].parent == AnimationJoint::no_parent) walk_joint(animation, j, 0, emitter);
  }
  emitter.end_skeleton();
  std::vector<RigidTransform> local(animation.frames);
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    if (!joint_moves(animation, j)) continue;
    for (std::size_t n = 0; n < animation.frames; ++n) local[n] = joint_local_motion(animation, j, n);
    emitter.motion(j, local);
  }
  emitter.end_scene();
}

}  // namespace vakhum
