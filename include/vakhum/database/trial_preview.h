#pragma once
// The previews of a PGD trial of the catalog (guide chapter VI), as the
// website serves them (docs/api.md): the trial in motion as glTF 2.0 binary
// (skeleton/trial_animation.h, skeleton/gltf.h), its segments or the bones
// of its morphology, and its joint angles as JSON
// (kinematics/joint_angles_json.h).
//
// The bones (§6.4): those of the subject the trial is registered to
// (trial_morphology), found in the same tree with their Table 3
// registration (database/subject_inputs.h), one model per bone at the
// first resolution of small, medium, full that it has (Table 2's small
// models are the browser's size, and the guide's own bon simulations').
// A segment without URP or DOF record is not drawn, nor its bones: a preview
// shows what moves.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"

namespace vakhum {

/// Every entry the animation of a trial reads.
struct TrialPreviewInputs {
  CatalogEntry trial;
  std::string morphology;                   ///< the subject of the bones; empty without bones
  std::optional<CatalogEntry> registration; ///< its Table 3 entry, with bones
  std::vector<CatalogEntry> bones;          ///< its bone models, with bones
};

/// The resolutions tried for the animation's bones, in order.
const std::vector<std::string>& trial_bone_resolutions();

/// The inputs of the animation of `trial` (a pgd entry): the trial alone,
/// or with `bones` its morphology's registration and bone models. Throws
/// InputError when `trial` is no PGD entry, or, with `bones`, when its name
/// gives no subject, or the catalog has no registration holding that
/// subject, or no bone model of it (each message names the subject).
TrialPreviewInputs trial_preview_inputs(const Catalog& catalog, const std::filesystem::path& root,
                                        const CatalogEntry& trial, bool bones);

/// The animation as a .glb: segments, or bones when `inputs` has them;
/// smoothed first at `smooth_hz` when > 0 (order-2 Butterworth forward and
/// backward, kinematics/smoothing.h). Named after the trial's file stem.
/// Throws InputError/ParseError for an input that does not read.
std::string trial_animation_glb(const std::filesystem::path& root, const TrialPreviewInputs& inputs, double smooth_hz);

/// The joint angles of the trial (kinematics/joint_angles.h, both sides,
/// the thighs' hip centre their FH) as the JSON text of joint_angles_json,
/// with "file" (the entry's path) first and "not_computed": {"left": why}
/// for a side whose angles cannot be computed (a missing segment or CAL
/// landmark); InputError when neither side can be.
std::string trial_angles_json(const std::filesystem::path& root, const CatalogEntry& trial);

}  // namespace vakhum
