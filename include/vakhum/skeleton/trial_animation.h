#pragma once
// The simulation of a PGD trial (guide chapter VI, §6.4; chapter I,
// vakhum_simulation): what `vakhum animate` writes and the website's trial
// preview shows. The trial, smoothed first when asked (kinematics/
// smoothing.h), moves the §6.1 segments ("seg") or bone models registered by
// Eq. 9 ("bon") on the H-Anim humanoid of skeleton/animation.h.
//
// A segment of the humanoid without URP or DOF record cannot move (Eq. 4-5
// need both): it is not drawn, nor are the bones it carries; the caller
// decides beforehand whether to go on without it
// (humanoid_segments_without_motion).
//
// The guide's names (chapter I, vakhum_simulation): HANIMsimulation/
// <trial>_seg.wrl, _bon, and _sm after smoothing: simulation_file_name.

#include <string>
#include <string_view>
#include <vector>

#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/trial.h"
#include "vakhum/skeleton/animation.h"
#include "vakhum/skeleton/posed_bone.h"

namespace vakhum {

/// The segments of the humanoid (segment_codes: IPE RTH RSH RFO LTH LSH LFO)
/// that the trial names but cannot move (segments_without_motion, other
/// codes left out): what an animation of it would not draw.
std::vector<MissingMotion> humanoid_segments_without_motion(const Trial& trial);

struct TrialAnimation {
  Trial trial;                      ///< the trial as animated: smoothed when asked (what a bake reads)
  std::vector<MissingMotion> missing;       ///< humanoid_segments_without_motion: not drawn
  std::vector<PosedBone> bones;             ///< the bones drawn
  std::vector<PosedBone> bones_not_drawn;   ///< bones moving with a segment of `missing`
  AnimationStyle style = AnimationStyle::segments;
  Animation animation;
};

/// The animation of `trial` called `name` (the PGD file's stem): its
/// segments when `bones` is empty (segment_animation), else those bones
/// (bone_animation). `smooth_hz` > 0 low-passes the kinematics first
/// (smooth_trial at that cut-off); 0 animates them as they are. Throws
/// InputError as segment_animation and smooth_trial do.
TrialAnimation trial_animation(Trial trial, std::string name, std::vector<PosedBone> bones, double smooth_hz = 0.0);

/// The guide's name of a simulation file (chapter I, vakhum_simulation):
/// "<trial>_seg" for the segments, "<trial>_bon" for the bones, "_sm" added
/// after smoothing, then "." and the extension: ("walking3", bones,
/// smoothed, "wrl") -> "walking3_bon_sm.wrl". Inside HANIMsimulation/.
std::string simulation_file_name(std::string_view trial, AnimationStyle style, bool smoothed,
                                 std::string_view extension);

}  // namespace vakhum
