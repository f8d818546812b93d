#include "vakhum/surface/tri_mesh.h"

#include <cmath>
#include "vakhum/io/parse_error.h"

namespace vakhum {

void check_tri_mesh(const TriMesh& mesh, const std::string& context) {
  const std::size_t vertex_count = mesh.vertices.size();
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw InputError(context + ": vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t corner : mesh.triangles[t]) {
      if (corner >= vertex_count) {
        throw InputError(context + ": triangle " + std::to_string(t) + " refers to vertex " + std::to_string(corner) +
                         ", but the mesh has " + std::to_string(vertex_count) + " vertices");
      }
    }
  }
  if (mesh.triangle_patch.empty()) return;
  if (mesh.triangle_patch.size() != mesh.triangles.size()) {
    throw InputError(context + ": " + std::to_string(mesh.triangle_patch.size()) + " patch labels for " +
                     std::to_string(mesh.triangles.size()) + " triangles");
  }
  for (std::size_t t = 0; t < mesh.triangle_patch.size(); ++t) {
    if (mesh.triangle_patch[t] >= mesh.patches.size()) {
      throw InputError(context + ": triangle " + std::to_string(t) + " is in patch " +
                       std::to_string(mesh.triangle_patch[t]) + ", but the mesh has " +
                       std::to_string(mesh.patches.size()) + " patches");
    }
  }
}

}  // namespace vakhum
