#pragma once
// Wavefront OBJ (geometry only: v, f, g/o groups as patches).

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

TriMesh read_obj(const std::filesystem::path& path);
void write_obj(const TriMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
