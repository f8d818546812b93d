#pragma once
// The files `vakhum pgd angles -o` writes, chosen by the extension:
//   .csv        the CSV table of kinematics/joint_angles_csv.h;
//   .mot, .sto  an OpenSim storage file (kinematics/joint_angles_storage.h),
//               named after the file (its first header line).

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/joint_angles_storage.h"

namespace vakhum {

enum class JointAnglesFormat { csv, opensim_storage };

/// The endings joint_angles_format knows, for checking an output path before
/// any work (io/atomic_output.h OutputRules::extensions).
inline const std::vector<std::string> joint_angles_extensions = {".csv", ".mot", ".sto"};

/// The format an output path asks for, from its extension (any case);
/// InputError (io/parse_error.h) for any other.
JointAnglesFormat joint_angles_format(const std::filesystem::path& path);

struct JointAnglesFileOptions {
  KneeFlexion knee = KneeFlexion::positive;  ///< the knee_angle sign of .mot/.sto (the CSV keeps ours)
};

/// Writes the angles atomically in the format of the path's extension.
void write_joint_angles(const std::filesystem::path& path, const JointAngles& angles,
                        const JointAnglesFileOptions& options = {});

}  // namespace vakhum
