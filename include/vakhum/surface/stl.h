#pragma once
// STL, ASCII and binary (guide §3.1).
// Binary and ASCII are told apart by the file size (84 + 50 n bytes for n
// facets in the count field), never by the word "solid": real binary files
// start with "solid" too. ASCII files may hold several solids (one patch
// each). Vertices are welded by exact position on read.

#include <filesystem>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

enum class StlEncoding { binary, ascii };

/// Reads an ASCII or binary STL. Throws ParseError (file, byte offset or
/// line, what was expected) on malformed input.
TriMesh read_stl(const std::filesystem::path& path);

/// Writes an STL atomically; facet normals are computed from the winding.
void write_stl(const TriMesh& mesh, const std::filesystem::path& path, StlEncoding encoding = StlEncoding::binary);

}  // namespace vakhum
