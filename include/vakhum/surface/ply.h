#pragma once
// Stanford PLY, ASCII and binary (little- and big-endian on read).

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

enum class PlyEncoding { binary_little_endian, ascii };

TriMesh read_ply(const std::filesystem::path& path);
void write_ply(const TriMesh& mesh, const std::filesystem::path& path,
               PlyEncoding encoding = PlyEncoding::binary_little_endian);

}  // namespace vakhum
