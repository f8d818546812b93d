// Grood & Suntay JCS, order z-x-y: the decomposition and the clinical signs
// of include/vakhum/kinematics/jcs_angles.h.
#include "vakhum/kinematics/jcs_angles.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/number_format.h"

namespace vakhum {

std::string_view side_name(Side side) { return side == Side::right ? "right" : "left"; }

std::string_view joint_name(Joint joint) {
  switch (joint) {
    case Joint::hip: return "hip";
    case Joint::knee: return "knee";
    case Joint::ankle: return "ankle";
  }
  return "";
}

JcsRotation jcs_decompose(const Eigen::Matrix3d& r) {
  // Rz(a) Rx(b) Ry(c) =
  //   [ ca cc - sa sb sc   -sa cb   ca sc + sa sb cc ]
  //   [ sa cc + ca sb sc    ca cb   sa sc - ca sb cc ]
  //   [ -cb sc              sb      cb cc            ]
  const double cos_b = std::hypot(r(0, 1), r(1, 1));
  if (!(cos_b >= jcs_gimbal_cosine)) {
    throw InputError("gimbal lock: the floating axis is undefined (JCS angle b = " +
                     format_rounded(radians_to_degrees(std::asin(std::clamp(r(2, 1), -1.0, 1.0))), 4) +
                     " deg, the proximal z axis parallel to the distal y axis)");
  }
  JcsRotation jcs;
  jcs.b = std::atan2(r(2, 1), cos_b);
  jcs.a = std::atan2(-r(0, 1), r(1, 1));
  jcs.c = std::atan2(-r(2, 0), r(2, 2));
  return jcs;
}

ClinicalAngles clinical_angles(Joint joint, Side side, const JcsRotation& jcs) {
  const double flexion_sign = joint == Joint::knee ? -1.0 : 1.0;
  const double side_sign = side == Side::right ? 1.0 : -1.0;
  return {flexion_sign * radians_to_degrees(jcs.a), side_sign * radians_to_degrees(jcs.b),
          side_sign * radians_to_degrees(jcs.c)};
}

}  // namespace vakhum
