#pragma once
// The full lower-limb skeleton of a subject of the catalog (guide chapter
// V, §5.2) as glTF 2.0 binary: the website's
// /api/subjects/{subject}/skeleton.glb (docs/api.md). Its bone models
// (database/subject_inputs.h), those of D_low moved into D_up's CT frame by
// the subject's alignment C_low->up, in one still scene
// (skeleton/full_skeleton.h: y up, metres in the file). A subject without an
// alignment entry was scanned in one dataset: its bones are drawn as they are.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"

namespace vakhum {

/// Every entry the skeleton reads.
struct SkeletonPreviewInputs {
  std::string subject;                   ///< subject_key form: "subject901"
  std::optional<CatalogEntry> alignment; ///< C_low->up; none for one dataset
  std::vector<CatalogEntry> bones;       ///< one model per bone (subject_bone_meshes)
};

/// The inputs of `subject`'s skeleton (any spelling: "subj901", "901"),
/// its bones at the first of `resolutions` each has (small first by
/// default: the synthetic subject's skeleton is 0.6 MB small, 9.8 MB medium). InputError naming the
/// subject when the catalog has no bone model of it.
SkeletonPreviewInputs skeleton_preview_inputs(const Catalog& catalog, std::string_view subject,
                                              const std::vector<std::string>& resolutions = {"small", "medium", "full"});

/// The .glb (gltf_binary of full_skeleton), named "<subject> skeleton".
/// Throws InputError for a non-rigid alignment (rigid_alignment) and as the
/// readers do for a file that does not read.
std::string skeleton_glb(const std::filesystem::path& root, const SkeletonPreviewInputs& inputs);

}  // namespace vakhum
