#include "vakhum/kinematics/joint_angles_csv.h"

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"

namespace vakhum {

std::string format_joint_angles_csv(const JointAngles& angles) {
  std::string text = "frame,time,side,joint,flexion,adduction,rotation\n";
  text.reserve(text.size() + angles.frames * angles.series.size() * 64);
  for (std::size_t n = 0; n < angles.frames; ++n) {
    std::string prefix = std::to_string(n + 1) + ",";
    append_fixed(prefix, static_cast<double>(n) * angles.interval, 6);
    for (const JointAngleSeries& series : angles.series) {
      text += prefix;
      text += ',';
      text += side_name(series.side);
      text += ',';
      text += joint_name(series.joint);
      for (const double value : {series.flexion[n], series.adduction[n], series.rotation[n]}) {
        text += ',';
        append_fixed(text, value, 6);
      }
      text += '\n';
    }
  }
  return text;
}

void write_joint_angles_csv(const std::filesystem::path& path, const JointAngles& angles) {
  write_file_atomically(path, format_joint_angles_csv(angles));
}

}  // namespace vakhum
