// The previews of a PGD trial (database/trial_preview.h): guide chapter VI.
#include "vakhum/database/trial_preview.h"

#include "vakhum/database/subject_inputs.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/joint_angles_json.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/gltf.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/skeleton/trial_animation.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;

void check_pgd(const CatalogEntry& trial) {
  if (trial.kind != "pgd") throw InputError(trial.path + ": not a PGD trial (its kind is " + trial.kind + ")");
}

}  // namespace

const std::vector<std::string>& trial_bone_resolutions() {
  static const std::vector<std::string> order = {"small", "medium", "full"};
  return order;
}

TrialPreviewInputs trial_preview_inputs(const Catalog& catalog, const fs::path& root, const CatalogEntry& trial,
                                        bool bones) {
  check_pgd(trial);
  TrialPreviewInputs inputs{trial, {}, {}, {}};
  if (!bones) return inputs;
  const std::optional<std::string> morphology = trial_morphology(trial);
  if (!morphology) throw InputError(trial.path + ": the name gives no subject whose bones it would move");
  inputs.morphology = *morphology;
  inputs.registration = subject_registration(catalog, root, *morphology);
  if (!inputs.registration) {
    throw InputError(trial.path + ": no registration table (Table 3) of " + *morphology +
                     " in the catalog, to put its bones into the trial's reference posture (Eq. 9)");
  }
  inputs.bones = subject_bone_meshes(catalog, *morphology, trial_bone_resolutions());
  if (inputs.bones.empty()) throw InputError(trial.path + ": no bone model of " + *morphology + " in the catalog");
  return inputs;
}

std::string trial_animation_glb(const fs::path& root, const TrialPreviewInputs& inputs, double smooth_hz) {
  check_pgd(inputs.trial);
  const fs::path file = entry_input(root, inputs.trial);
  Trial trial = read_pgd(file);
  std::vector<PosedBone> posed;
  if (!inputs.bones.empty() && inputs.registration) {
    const RegistrationTable table = read_registration_table(entry_input(root, *inputs.registration));
    std::vector<fs::path> meshes;
    BoneAssignment segments;  // from the catalog's facts: the whole path's, not the member's name alone
    for (const CatalogEntry& bone : inputs.bones) {
      meshes.push_back(entry_input(root, bone));
      if (const std::optional<BoneIdentity> identity = entry_bone(bone)) {
        segments[meshes.back().string()] = table3_segment_of(*identity);
      }
    }
    posed = register_bones(table, choose_subject(table, inputs.morphology, inputs.registration->path), meshes, segments);
  }
  const TrialAnimation made = trial_animation(std::move(trial), file.stem().string(), std::move(posed), smooth_hz);
  check_animation_meshes(made.animation, file);
  return gltf_binary(made.animation, made.style);
}

std::string trial_angles_json(const fs::path& root, const CatalogEntry& trial) {
  check_pgd(trial);
  const Trial pgd = read_pgd(entry_input(root, trial));
  JointAngles angles;
  nlohmann::ordered_json not_computed = nlohmann::ordered_json::object();
  std::string first_error;
  for (const Side side : {Side::right, Side::left}) {
    try {
      JointAngles one = joint_angles(pgd, {side});
      angles.frames = one.frames;
      angles.interval = one.interval;
      for (JointAngleSeries& s : one.series) angles.series.push_back(std::move(s));
    } catch (const InputError& error) {
      not_computed[std::string(side_name(side))] = error.what();
      if (first_error.empty()) first_error = error.what();
    }
  }
  if (angles.series.empty()) throw InputError(trial.path + ": " + first_error);
  nlohmann::ordered_json out = {{"file", trial.path}};
  out.update(joint_angles_json(angles));
  out["not_computed"] = not_computed;
  return out.dump();
}

}  // namespace vakhum
