#include "vakhum/kinematics/joint_angles_storage.h"

#include <array>
#include <string_view>

namespace vakhum {
namespace {

// The names of a joint's flexion, adduction and rotation columns, before the side's suffix.
std::array<std::string_view, 3> coordinate_names(Joint joint) {
  switch (joint) {
    case Joint::hip: return {"hip_flexion", "hip_adduction", "hip_rotation"};
    case Joint::knee: return {"knee_angle", "knee_adduction", "knee_rotation"};
    case Joint::ankle: return {"ankle_angle", "ankle_inversion", "ankle_rotation"};
  }
  return {};
}

}  // namespace

OpenSimStorage joint_angles_storage(const JointAngles& angles, std::string name, KneeFlexion knee) {
  OpenSimStorage storage;
  storage.name = std::move(name);
  storage.in_degrees = true;
  for (const JointAngleSeries& series : angles.series) {
    const std::string suffix = series.side == Side::right ? "_r" : "_l";
    for (const std::string_view column : coordinate_names(series.joint)) storage.columns.push_back(std::string(column) + suffix);
  }
  storage.values.reserve(angles.frames * storage.columns.size());
  for (std::size_t n = 0; n < angles.frames; ++n) {
    storage.time.push_back(static_cast<double>(n) * angles.interval);
    for (const JointAngleSeries& series : angles.series) {
      const double flexion_sign = series.joint == Joint::knee && knee == KneeFlexion::negative ? -1.0 : 1.0;
      storage.values.push_back(flexion_sign * series.flexion[n]);
      storage.values.push_back(series.adduction[n]);
      storage.values.push_back(series.rotation[n]);
    }
  }
  return storage;
}

}  // namespace vakhum
