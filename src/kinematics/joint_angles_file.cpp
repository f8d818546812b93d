#include "vakhum/kinematics/joint_angles_file.h"

#include <algorithm>
#include <cctype>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/joint_angles_csv.h"

namespace vakhum {

JointAnglesFormat joint_angles_format(const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".csv") return JointAnglesFormat::csv;
  if (extension == ".mot" || extension == ".sto") return JointAnglesFormat::opensim_storage;
  throw InputError(path.string() + ": unknown joint angles format '" + extension + "': expected .csv, .mot or .sto");
}

void write_joint_angles(const std::filesystem::path& path, const JointAngles& angles,
                        const JointAnglesFileOptions& options) {
  switch (joint_angles_format(path)) {
    case JointAnglesFormat::csv:
      write_joint_angles_csv(path, angles);
      return;
    case JointAnglesFormat::opensim_storage:
      write_opensim_storage(path, joint_angles_storage(angles, path.filename().string(), options.knee));
      return;
  }
}

}  // namespace vakhum
