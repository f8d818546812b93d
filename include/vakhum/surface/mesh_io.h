#pragma once
// Reading and writing any surface format, chosen from the extension, and
// from the content where the extension lies or is missing.

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

enum class MeshFormat { stl, surf, vrml, obj, ply };

/// The format of an existing file: content sniffing first (gzip, "#VRML",
/// "# HyperSurface", "ply", STL size rule), the extension otherwise.
MeshFormat detect_mesh_format(const std::filesystem::path& path);

/// The format an output path asks for, from its extension (.stl .surf .wrl
/// .wrl.gz .obj .ply); InputError (io/parse_error.h) for anything else.
MeshFormat mesh_format_from_extension(const std::filesystem::path& path);

/// The endings mesh_format_from_extension knows, for checking an output
/// path before any work (io/atomic_output.h OutputRules::extensions).
inline const std::vector<std::string> surface_extensions = {".stl", ".surf", ".wrl", ".vrml", ".wrl.gz", ".obj", ".ply"};

TriMesh read_mesh(const std::filesystem::path& path);

/// The surface files named by `inputs`: a file as it is; a folder, a zip
/// archive or a folder inside one (io/input_file.h) replaced by the files
/// under it whose extension is a surface format, in path order (guide
/// chapter I: vakhum_stl/subj006_femur_r_full.zip). Throws InputError for a
/// folder that holds none.
std::vector<std::filesystem::path> mesh_files(const std::vector<std::filesystem::path>& inputs);

struct MeshWriteOptions {
  bool ascii = false;  ///< ASCII STL / SURF / PLY instead of binary
};
void write_mesh(const TriMesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

}  // namespace vakhum
