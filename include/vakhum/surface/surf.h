#pragma once
// Amira HyperSurface (.surf), ASCII and BINARY (guide §3.1).
// Binary: vertices big-endian float32, triangles big-endian int32, 1-based.
// The Parameters block, patches (InnerRegion, OuterRegion, BoundaryID) and
// their triangles are kept and written back.

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

enum class SurfEncoding { ascii, binary };

TriMesh read_surf(const std::filesystem::path& path);
void write_surf(const TriMesh& mesh, const std::filesystem::path& path, SurfEncoding encoding = SurfEncoding::binary);

}  // namespace vakhum
