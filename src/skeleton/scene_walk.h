#pragma once
// The one walk over an animation (skeleton/animation.h) that every
// simulation writer makes: H-Anim VRML97 (hanim_vrml.h), X3D (x3d.h) and
// glTF (gltf.h) are three SceneEmitters of the same walk, so that the three
// files hold the same joints, segments, shapes, sites and motions in the
// same order. walk_scene calls the emitter in this order:
//
//   begin_scene
//   each root joint, then depth first (children in index order):
//     begin_joint(j, depth, rest)      depth 0 for a root; rest: frame 1's
//                                      joint_local_motion when joint_moves
//       begin_segment(j, depth)        a joint that carries an H-Anim segment
//         shape(j, s, depth) ...       each of the segment's shapes
//         site(j, i, depth) ...        each of its landmarks (H-Anim Sites)
//       end_segment(j, depth)
//       the children, at depth + 1
//     end_joint(j, depth)
//   end_skeleton
//   motion(j, local) ...               each joint that moves, in index order:
//                                      joint_local_motion at every frame
//   end_scene
//
// The camera (side_view) and the ground (ground_corners) are the emitters'
// own, at the place their format wants them.

#include <cstddef>
#include <optional>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/skeleton/animation.h"

namespace vakhum {

class SceneEmitter {
 public:
  virtual ~SceneEmitter() = default;
  virtual void begin_scene() {}
  virtual void begin_joint(std::size_t joint, std::size_t depth, const std::optional<RigidTransform>& rest) = 0;
  virtual void begin_segment(std::size_t joint, std::size_t depth) = 0;
  virtual void shape(std::size_t joint, const AnimationShape& shape, std::size_t depth) = 0;
  virtual void site(std::size_t /*joint*/, std::size_t /*site*/, std::size_t /*depth*/) {}
  virtual void end_segment(std::size_t joint, std::size_t depth) = 0;
  virtual void end_joint(std::size_t /*joint*/, std::size_t /*depth*/) {}
  virtual void end_skeleton() = 0;
  virtual void motion(std::size_t joint, const std::vector<RigidTransform>& local) = 0;
  virtual void end_scene() = 0;
};

/// The joints whose parent is `joint`, in index order.
std::vector<std::size_t> joint_children(const Animation& animation, std::size_t joint);

/// Calls `emitter` over `animation` in the order above.
void walk_scene(const Animation& animation, SceneEmitter& emitter);

}  // namespace vakhum
