#pragma once
// What the H-Anim VRML97 and X3D writers share: numbers rounded to a fixed
// number of decimals without trailing zeros, appended in place; the
// viewpoint, the interpolators' keys and the colours of the humanoid and the
// ground; the base of their two emitters (scene_walk.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene_walk.h"
#include "vakhum/io/number_format.h"
#include "vakhum/skeleton/animation.h"

namespace vakhum::scene_text {

/// Decimals of metres in the files: 1e-8 m = 1e-5 mm, well inside the
/// 0.01 mm the round trip must keep. Rotation axes and angles get as many.
inline constexpr int decimals = 8;

/// format_rounded(value, decimals) appended to `out`, without a temporary.
inline void append_number(std::string& out, double value, int max_decimals = decimals) {
  char buffer[max_fixed_chars];
  char* end = write_fixed(buffer, value, max_decimals);
  char* dot = buffer;
  while (dot != end && *dot != '.') ++dot;
  if (dot != end) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  if (end - buffer == 2 && buffer[0] == '-' && buffer[1] == '0') {
    out += '0';
    return;
  }
  out.append(buffer, end);
}

/// Numbers separated by single spaces.
template <class Vector>
void append_numbers(std::string& out, const Vector& values, int max_decimals = decimals) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) out += ' ';
    append_number(out, values[i], max_decimals);
  }
}

/// side_view (animation.h): from the right (+z, the default VRML/X3D view
/// direction -z, y up), framing the whole motion; position in metres.
inline Eigen::Vector3d side_viewpoint(const Animation& animation) {
  return side_view(animation).position * metres_per_mm;
}

/// The interpolators' key of 0-based frame n: n / (frames - 1), the
/// TimeSensor's fraction at the frame's time; 0 for a one-frame trial.
inline double key_fraction(const Animation& animation, std::size_t frame) {
  return animation.frames > 1 ? static_cast<double>(frame) / static_cast<double>(animation.frames - 1) : 0.0;
}

/// The ground's grey, and what of it the ground emits: lit by itself, as a
/// side view sees it at a grazing angle to the headlight.
inline Eigen::Vector3d ground_colour() { return {0.55, 0.57, 0.52}; }
inline Eigen::Vector3d ground_emissive_colour() { return 0.6 * ground_colour(); }

/// Diffuse colour of a joint's shapes: right side warm, left side cool,
/// pelvis and bones bone-white.
inline Eigen::Vector3d shape_colour(const AnimationJoint& joint, bool bones) {
  if (bones) return {0.89, 0.85, 0.74};
  if (!joint.segment_code.empty() && joint.segment_code[0] == 'R') return {0.85, 0.42, 0.36};
  if (!joint.segment_code.empty() && joint.segment_code[0] == 'L') return {0.36, 0.52, 0.85};
  return {0.85, 0.80, 0.65};
}

/// The state both text emitters keep: the file's text, the DEF names that
/// the Humanoid lists again (USE), the interpolators' key field, and the
/// ROUTEs, written after the interpolators they name.
class TextEmitter : public SceneEmitter {
 public:
  std::string take_text() { return std::move(out_); }

 protected:
  TextEmitter(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), bones_(style == AnimationStyle::bones), scene_(scene) {}

  /// ground_corners in metres, "x y z, x y z, x y z, x y z".
  void append_ground_points() {
    const auto corners = ground_corners(a_);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (i > 0) out_ += ", ";
      append_numbers(out_, Eigen::Vector3d(corners[i] * metres_per_mm));
    }
  }

  const Animation& a_;
  bool bones_;
  SceneOptions scene_;
  std::string out_;
  std::string keys_;
  std::string routes_;
  std::vector<std::string> joint_defs_;
  std::vector<std::string> segment_defs_;
  std::vector<std::string> site_defs_;
};

/// The text of an Emitter (a TextEmitter) walked over `animation`.
template <class Emitter>
std::string emitted_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  Emitter emitter(animation, style, scene);
  walk_scene(animation, emitter);
  return emitter.take_text();
}

}  // namespace vakhum::scene_text
