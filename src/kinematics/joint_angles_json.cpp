// The joint angles as JSON (kinematics/joint_angles_json.h).
#include "vakhum/kinematics/joint_angles_json.h"

#include <cmath>

namespace vakhum {
namespace {

// 6 decimals, as format_joint_angles_csv prints them.
double six_decimals(double value) { return std::round(value * 1e6) / 1e6; }

nlohmann::ordered_json values_json(const std::vector<double>& values) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const double v : values) list.push_back(six_decimals(v));
  return list;
}

}  // namespace

nlohmann::ordered_json joint_angles_json(const JointAngles& angles) {
  nlohmann::ordered_json time = nlohmann::ordered_json::array();
  for (std::size_t n = 0; n < angles.frames; ++n) time.push_back(six_decimals(static_cast<double>(n) * angles.interval));
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  for (const JointAngleSeries& s : angles.series) {
    joints[std::string(joint_name(s.joint)) + (s.side == Side::right ? "_r" : "_l")] = {
        {"side", side_name(s.side)},
        {"joint", joint_name(s.joint)},
        {"flexion", values_json(s.flexion)},
        {"adduction", values_json(s.adduction)},
        {"rotation", values_json(s.rotation)}};
  }
  return {{"frames", angles.frames},
          {"interval_s", angles.interval},
          {"units", "degrees"},
          {"convention",
           "joint coordinate system (Grood & Suntay), R_proximal^T R_distal = Rz(a) Rx(b) Ry(c): flexion +, "
           "adduction +, internal rotation + on both sides (ankle: dorsiflexion +, inversion +); docs/joint-angles.md"},
          {"components", {"flexion", "adduction", "rotation"}},
          {"time_s", time},
          {"joints", joints}};
}

}  // namespace vakhum
