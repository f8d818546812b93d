// The full skeleton of a subject (database/skeleton_preview.h): guide chapter V.
#include "vakhum/database/skeleton_preview.h"

#include "vakhum/database/subject_inputs.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/full_skeleton.h"
#include "vakhum/skeleton/gltf.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {

SkeletonPreviewInputs skeleton_preview_inputs(const Catalog& catalog, std::string_view subject,
                                              const std::vector<std::string>& resolutions) {
  SkeletonPreviewInputs inputs;
  inputs.subject = subject_key(subject);
  inputs.bones = subject_bone_meshes(catalog, inputs.subject, resolutions);
  if (inputs.bones.empty()) throw InputError(inputs.subject + ": no bone model in the catalog");
  inputs.alignment = subject_alignment(catalog, inputs.subject);
  return inputs;
}

std::string skeleton_glb(const std::filesystem::path& root, const SkeletonPreviewInputs& inputs) {
  Eigen::Matrix4d low_to_up = Eigen::Matrix4d::Identity();
  if (inputs.alignment) {
    const std::filesystem::path file = entry_input(root, *inputs.alignment);
    low_to_up = read_alignment(file).matrix;
    rigid_alignment(low_to_up, file.string());  // throws, with the numbers, for a non-rigid C
  }
  std::vector<AnimationShape> up, low;
  for (const CatalogEntry& entry : inputs.bones) {
    const std::filesystem::path file = entry_input(root, entry);
    AnimationShape bone{file.stem().string(), read_mesh(file)};
    (in_upper_dataset(*entry_bone(entry)) ? up : low).push_back(std::move(bone));
  }
  const Animation skeleton = full_skeleton(std::move(up), std::move(low), low_to_up, inputs.subject + " skeleton");
  check_animation_meshes(skeleton, inputs.subject);
  return gltf_binary(skeleton, AnimationStyle::bones);
}

}  // namespace vakhum
