#pragma once
// Decimation of a file that holds several bones, one closed shell each (a
// tibia and its fibula in one STL, the bones of a foot in one SURF): each
// shell (connected component) is decimated on its own to its own target,
// so that the small bone is not decimated by the large one's Table 2 count
// (guide §3.3, Table 2: the counts are per bone).
//
// The target of a shell: the Table 2 count of the bone its patch names
// (an Amira SURF patch "Fibula", an STL solid, an OBJ group), else its share
// of the file's target in proportion to its facets.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vakhum/surface/decimate.h"
#include "vakhum/surface/model_resolution.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// One shell of a mesh and the facets wanted for it.
struct ShellTarget {
  std::size_t facets = 0;         ///< the shell's facets in the input
  std::size_t target_facets = 0;  ///< facets wanted
  /// The Table 2 bone its patch names ("Fibula"); empty when the target is
  /// the shell's share of the file's target.
  std::string bone;
};

/// The targets of the shells of `mesh` at `resolution`, in the order of
/// connected_components (mesh_topology.h: order of first facet):
///  - a shell whose facets all lie in patches naming one Table 2 bone (the
///    patch name or its InnerRegion, find_bone_resolutions) gets that
///    bone's count;
///  - every other shell gets round(file_target * shell facets / mesh facets),
///    at least 4 (a closed shell's least) unless it has fewer.
/// Throws InputError when a shell needs `file_target` and it is empty (no
/// bone for the file), or when a patch's bone has no model at `resolution`
/// (NA in Table 2), naming the patch.
std::vector<ShellTarget> shell_targets(const TriMesh& mesh, std::optional<std::size_t> file_target,
                                       ModelResolution resolution);

/// What decimate_shells made.
struct ShellDecimation {
  DecimateResult result;                  ///< the shells joined: input_facets and target_facets are the sums
  std::vector<std::size_t> shell_facets;  ///< facets of each shell after decimation, in the targets' order
};

/// decimate() on each shell alone to its ShellTarget::target_facets
/// (options.target_facets is ignored; options.progress sees the facets
/// removed in all the shells), the shells joined in their order: vertices
/// renumbered, each shell's facets in their input order, patch labels kept.
/// result.target_reached is true when every shell reached its target. A
/// mesh of one shell is decimate(mesh) itself. Throws std::invalid_argument
/// when `targets` is not one per shell, and what decimate() throws.
ShellDecimation decimate_shells(const TriMesh& mesh, const std::vector<ShellTarget>& targets,
                                const DecimateOptions& options);

}  // namespace vakhum
