#pragma once
// Text pieces the H-Anim VRML97 and X3D writers share: numbers rounded to a
// fixed number of decimals without trailing zeros, appended in place; the
// viewpoint, the interpolators' keys and the colours of the humanoid.

#include <Eigen/Core>
#include <string>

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

/// The ground's grey.
inline Eigen::Vector3d ground_colour() { return {0.55, 0.57, 0.52}; }

/// Diffuse colour of a joint's shapes: right side warm, left side cool,
/// pelvis and bones bone-white.
inline Eigen::Vector3d shape_colour(const AnimationJoint& joint, bool bones) {
  if (bones) return {0.89, 0.85, 0.74};
  if (!joint.segment_code.empty() && joint.segment_code[0] == 'R') return {0.85, 0.42, 0.36};
  if (!joint.segment_code.empty() && joint.segment_code[0] == 'L') return {0.36, 0.52, 0.85};
  return {0.85, 0.80, 0.65};
}

}  // namespace vakhum::scene_text
