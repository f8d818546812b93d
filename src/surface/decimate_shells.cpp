// Per-shell decimation of multi-bone files (guide §3.3, Table 2 per bone).
#include "vakhum/surface/decimate_shells.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {
namespace {

// The Table 2 bone a patch names, or "".
std::string patch_bone(const MeshPatch& patch) {
  for (const std::string* name : {&patch.name, &patch.inner_region}) {
    if (name->empty()) continue;
    try {
      return std::string(find_bone_resolutions(*name).bone);
    } catch (const InputError&) {
      // "Inside", "Exterior", "Material1": not a bone.
    }
  }
  return "";
}

// The facets of one shell as a mesh of its own: vertices renumbered in
// order of first use, every patch kept so that the labels stay valid.
TriMesh shell_mesh(const TriMesh& mesh, const MeshComponents& components, std::uint32_t shell) {
  TriMesh part;
  part.patches = mesh.patches;
  part.amira_parameters = mesh.amira_parameters;
  std::vector<std::uint32_t> renumbered(mesh.vertices.size(), UINT32_MAX);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (components.triangle_component[f] != shell) continue;
    std::array<std::uint32_t, 3> corners{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& v = renumbered[mesh.triangles[f][static_cast<std::size_t>(k)]];
      if (v == UINT32_MAX) {
        v = static_cast<std::uint32_t>(part.vertices.size());
        part.vertices.push_back(mesh.vertices[mesh.triangles[f][static_cast<std::size_t>(k)]]);
      }
      corners[static_cast<std::size_t>(k)] = v;
    }
    part.triangles.push_back(corners);
    if (!mesh.triangle_patch.empty()) part.triangle_patch.push_back(mesh.triangle_patch[f]);
  }
  return part;
}

}  // namespace

std::vector<ShellTarget> shell_targets(const TriMesh& mesh, std::optional<std::size_t> file_target,
                                       ModelResolution resolution) {
  check_tri_mesh(mesh, "shell_targets");
  const MeshComponents components = connected_components(mesh);
  std::vector<ShellTarget> targets(components.count);
  // The bone of each shell: one bone named by all its facets' patches.
  std::vector<std::string> bones(components.count);
  std::vector<bool> unnamed(components.count, false);
  std::vector<std::string> patch_bones(mesh.patches.size());
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) patch_bones[p] = patch_bone(mesh.patches[p]);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::uint32_t shell = components.triangle_component[f];
    ++targets[shell].facets;
    const std::string bone = mesh.triangle_patch.empty() ? std::string() : patch_bones[mesh.triangle_patch[f]];
    if (bone.empty() || (!bones[shell].empty() && bones[shell] != bone)) unnamed[shell] = true;
    if (bones[shell].empty()) bones[shell] = bone;
  }
  for (std::size_t s = 0; s < components.count; ++s) {
    if (!unnamed[s] && !bones[s].empty()) {
      targets[s].bone = bones[s];
      try {
        targets[s].target_facets = model_resolution_facets(bones[s], resolution);
      } catch (const InputError& error) {
        throw InputError("shell " + std::to_string(s + 1) + " (patch naming " + bones[s] + "): " + error.what());
      }
      continue;
    }
    if (!file_target) {
      throw InputError("shell " + std::to_string(s + 1) + " of " + std::to_string(components.count) + " (" +
                       std::to_string(targets[s].facets) +
                       " facets) has no patch naming a Table 2 bone, and the file names none: give --bone");
    }
    const double share = static_cast<double>(targets[s].facets) / static_cast<double>(mesh.triangles.size());
    const auto target = static_cast<std::size_t>(std::llround(static_cast<double>(*file_target) * share));
    // A closed shell keeps at least 4 facets (decimate.h): a small shell's share is not below that.
    targets[s].target_facets = std::max(target, std::min<std::size_t>(4, targets[s].facets));
  }
  return targets;
}

ShellDecimation decimate_shells(const TriMesh& mesh, const std::vector<ShellTarget>& targets,
                                const DecimateOptions& options) {
  check_tri_mesh(mesh, "decimate_shells");
  const MeshComponents components = connected_components(mesh);
  if (targets.size() != components.count) {
    throw std::invalid_argument("decimate_shells: " + std::to_string(targets.size()) + " targets for " +
                                std::to_string(components.count) + " shells");
  }
  ShellDecimation out;
  if (components.count <= 1) {
    DecimateOptions one = options;
    one.target_facets = targets.empty() ? 0 : targets[0].target_facets;
    out.result = decimate(mesh, one);
    out.shell_facets.push_back(out.result.mesh.triangles.size());
    return out;
  }
  // Progress over the facets that all the shells remove.
  std::size_t to_remove = 0;
  for (const ShellTarget& t : targets) to_remove += t.facets > t.target_facets ? t.facets - t.target_facets : 0;
  std::size_t removed_before = 0;
  out.result.mesh.patches = mesh.patches;
  out.result.mesh.amira_parameters = mesh.amira_parameters;
  for (std::uint32_t s = 0; s < components.count; ++s) {
    DecimateOptions one = options;
    one.target_facets = targets[s].target_facets;
    if (options.progress) {
      one.progress = [&, removed_before](std::size_t done, std::size_t) { options.progress(removed_before + done, to_remove); };
    }
    const DecimateResult shell = decimate(shell_mesh(mesh, components, s), one);
    removed_before += targets[s].facets > targets[s].target_facets ? targets[s].facets - targets[s].target_facets : 0;
    // Join: vertices after those of the previous shells.
    TriMesh& joined = out.result.mesh;
    const auto offset = static_cast<std::uint32_t>(joined.vertices.size());
    joined.vertices.insert(joined.vertices.end(), shell.mesh.vertices.begin(), shell.mesh.vertices.end());
    for (const auto& t : shell.mesh.triangles) joined.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    joined.triangle_patch.insert(joined.triangle_patch.end(), shell.mesh.triangle_patch.begin(),
                                 shell.mesh.triangle_patch.end());
    out.result.input_facets += shell.input_facets;
    out.result.target_facets += targets[s].target_facets;
    out.result.target_reached = out.result.target_reached && shell.target_reached;
    out.shell_facets.push_back(shell.mesh.triangles.size());
  }
  if (options.progress) options.progress(to_remove, to_remove);
  return out;
}

}  // namespace vakhum
