// The simulation of a PGD trial (skeleton/trial_animation.h): guide §6.4.
#include "vakhum/skeleton/trial_animation.h"

#include <algorithm>

#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/smoothing.h"

namespace vakhum {

std::vector<MissingMotion> humanoid_segments_without_motion(const Trial& trial) {
  std::vector<MissingMotion> missing = segments_without_motion(trial);
  std::erase_if(missing, [](const MissingMotion& m) {
    return std::find(segment_codes.begin(), segment_codes.end(), m.segment) == segment_codes.end();
  });
  return missing;
}

TrialAnimation trial_animation(Trial trial, std::string name, std::vector<PosedBone> bones, double smooth_hz) {
  TrialAnimation result;
  result.missing = humanoid_segments_without_motion(trial);
  result.trial = smooth_hz > 0.0 ? smooth_trial(trial, smooth_hz) : std::move(trial);
  result.style = bones.empty() ? AnimationStyle::segments : AnimationStyle::bones;
  for (PosedBone& bone : bones) {
    const bool left_out = std::any_of(result.missing.begin(), result.missing.end(),
                                      [&](const MissingMotion& m) { return m.segment == bone.segment; });
    (left_out ? result.bones_not_drawn : result.bones).push_back(std::move(bone));
  }
  result.animation = result.style == AnimationStyle::bones
                         ? bone_animation(result.trial, std::move(name), result.bones)
                         : segment_animation(result.trial, std::move(name));
  return result;
}

std::string simulation_file_name(std::string_view trial, AnimationStyle style, bool smoothed,
                                 std::string_view extension) {
  return std::string(trial) + (style == AnimationStyle::bones ? "_bon" : "_seg") + (smoothed ? "_sm" : "") + "." +
         std::string(extension);
}

}  // namespace vakhum
