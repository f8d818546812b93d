// Eq. 9 of the guide (§6.4): bone models from their CT frame into the
// reference posture of the kinematics, with the Table 3 registration.
#include "vakhum/skeleton/bone_registration.h"

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {

RigidTransform ct_to_kinematics(const RegistrationTable& table, std::string_view subject,
                                std::string_view table3_segment) {
  const SegmentRegistration* entry = find_registration(table, subject, table3_segment);
  if (entry == nullptr) {
    std::string subjects;
    for (const std::string& s : table_subjects(table)) subjects += " " + s;
    throw InputError("the registration table has no row for subject " + subject_key(subject) + ", segment " +
                     std::string(table3_segment) + " (its subjects:" + subjects + ")");
  }
  const Eigen::Vector3d theta = entry->theta * degrees_to_radians(1.0);
  return rigid_transform_from_vector(theta, entry->translation);  // Eq. 2 and Eq. 9
}

std::vector<BonePlan> plan_bone_registration(const RegistrationTable& table, std::string_view subject,
                                             const std::vector<std::filesystem::path>& meshes,
                                             const BoneAssignment& overrides) {
  std::vector<BonePlan> plans;
  for (const std::filesystem::path& file : meshes) {
    BonePlan plan;
    plan.file = file;
    const std::string filename = file.filename().string();
    plan.name = filename.substr(0, filename.find('.'));
    plan.table3_segment = table3_segment_of_file(file, overrides);
    plan.pgd_segment = pgd_segment_of(plan.table3_segment);
    try {
      plan.ct_to_kinematics = ct_to_kinematics(table, subject, plan.table3_segment);
    } catch (const InputError& error) {
      throw InputError(file.string() + ": " + error.what());
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::vector<PosedBone> register_bones(const RegistrationTable& table, std::string_view subject,
                                      const std::vector<std::filesystem::path>& meshes,
                                      const BoneAssignment& overrides,
                                      const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<PosedBone> bones;
  const std::vector<BonePlan> plans = plan_bone_registration(table, subject, meshes, overrides);
  if (progress) progress(0, plans.size());
  for (const BonePlan& plan : plans) {
    PosedBone bone;
    bone.name = plan.name;
    bone.segment = plan.pgd_segment;
    bone.mesh = read_mesh(plan.file);
    for (Eigen::Vector3d& p : bone.mesh.vertices) p = plan.ct_to_kinematics(p);  // Eq. 9
    bones.push_back(std::move(bone));
    if (progress) progress(bones.size(), plans.size());
  }
  return bones;
}

}  // namespace vakhum
