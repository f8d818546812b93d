#pragma once
// Reading and writing any surface format, chosen from the extension, and
// from the content where the extension lies or is missing.

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

enum class MeshFormat { stl, surf, vrml, obj, ply };

/// The format of an existing file: content sniffing first (gzip, "#VRML",
/// "# HyperSurface", "ply", STL size rule), the extension otherwise.
MeshFormat detect_mesh_format(const std::filesystem::path& path);

/// The format an output path asks for, from its extension (.stl .surf .wrl
/// .wrl.gz .obj .ply); std::invalid_argument for anything else.
MeshFormat mesh_format_from_extension(const std::filesystem::path& path);

TriMesh read_mesh(const std::filesystem::path& path);

struct MeshWriteOptions {
  bool ascii = false;  ///< ASCII STL / SURF / PLY instead of binary
};
void write_mesh(const TriMesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

}  // namespace vakhum
