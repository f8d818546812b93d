#pragma once
// Bones into the kinematics reference posture (guide §6.4, Eq. 9):
//   A_s = R_CT A_CT + d_CT,
// R_CT = R(theta_CT) by Eq. 2, theta_CT and d_CT from the Table 3 row of the
// segment that carries the bone (bone_names.h).

#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/skeleton/bone_names.h"
#include "vakhum/skeleton/posed_bone.h"
#include "vakhum/skeleton/registration_table.h"

namespace vakhum {

/// Eq. 9 for one subject and Table 3 segment: CT frame -> kinematics
/// reference. Throws InputError when the table has no such row, naming the
/// subject, the segment and the subjects the table has.
RigidTransform ct_to_kinematics(const RegistrationTable& table, std::string_view subject,
                                std::string_view table3_segment);

/// One bone file, what it is and where Eq. 9 puts it; no mesh read.
struct BonePlan {
  std::filesystem::path file;
  std::string name;            ///< the file's stem: "femur_r"
  std::string table3_segment;  ///< "right_thigh"
  std::string pgd_segment;     ///< "RTH"
  RigidTransform ct_to_kinematics;
};

/// The plan for every file: its segment (override or name) and its Eq. 9.
/// Every file is checked before any is read, so that a bad name or a
/// missing Table 3 row fails at once (InputError naming the file).
std::vector<BonePlan> plan_bone_registration(const RegistrationTable& table, std::string_view subject,
                                             const std::vector<std::filesystem::path>& meshes,
                                             const BoneAssignment& overrides = {});

/// Reads each mesh (any surface format, read_mesh) and applies Eq. 9;
/// `progress` (may be empty) is called with the bones done and the total
/// after each bone.
std::vector<PosedBone> register_bones(const RegistrationTable& table, std::string_view subject,
                                      const std::vector<std::filesystem::path>& meshes,
                                      const BoneAssignment& overrides = {},
                                      const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace vakhum
