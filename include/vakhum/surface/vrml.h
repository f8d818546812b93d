#pragma once
// VRML97 (.wrl, also gzip-compressed .wrl.gz / gzip content) (guide §3.1).
// Reads IndexedFaceSet geometry anywhere inside Transform/Group/Shape/
// Inline hierarchies, applying transforms and resolving DEF/USE; polygons
// with more than 3 corners are triangulated. Writes clean VRML97, one
// Shape per patch.

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

TriMesh read_vrml(const std::filesystem::path& path);
void write_vrml(const TriMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
