// Format dispatch for the surface readers and writers (guide chapter III:
// STL, SURF, VRML; also OBJ and PLY).
//
// An existing file's content decides first, because extensions lie (a .stl
// that is a VRML export, a .wrl that is gzip-compressed): gzip magic or
// "#VRML" -> VRML, "# HyperSurface" -> SURF, "ply" -> PLY, the binary STL
// size rule or a first word "solid" -> STL. OBJ has no signature: it is
// taken from the extension only.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "vakhum/io/byte_order.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/obj.h"
#include "vakhum/surface/ply.h"
#include "vakhum/surface/stl.h"
#include "vakhum/surface/surf.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {

}  // namespace

MeshFormat mesh_format_from_extension(const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".stl") return MeshFormat::stl;
  if (extension == ".surf") return MeshFormat::surf;
  if (extension == ".wrl" || extension == ".vrml") return MeshFormat::vrml;
  if (extension == ".gz" && lower_extension(path.stem()) == ".wrl") return MeshFormat::vrml;
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".ply") return MeshFormat::ply;
  throw InputError(path.string() + ": unknown surface format '" + extension +
                   "': expected .stl, .surf, .wrl, .wrl.gz, .obj or .ply");
}

MeshFormat detect_mesh_format(const std::filesystem::path& path) {
  const std::string head = read_file_head(path, 84);
  if (head.starts_with("\x1f\x8b") || head.starts_with("#VRML")) return MeshFormat::vrml;
  if (head.starts_with("# HyperSurface")) return MeshFormat::surf;
  if (head.starts_with("ply\n") || head.starts_with("ply\r\n")) return MeshFormat::ply;
  const std::optional<std::uintmax_t> size = input_file_size(path);
  if (size && head.size() == 84) {  // the binary STL size rule (stl_reader.cpp)
    const std::uint64_t binary_size = 84 + std::uint64_t{load_le32(reinterpret_cast<const unsigned char*>(head.data()) + 80)} * 50;
    if (*size >= binary_size && *size - binary_size < 50) return MeshFormat::stl;
  }
  const std::size_t word = head.find_first_not_of(" \t\r\n");
  if (word != std::string::npos && ascii_lower(head.substr(word, 5)) == "solid") return MeshFormat::stl;
  return mesh_format_from_extension(path);
}

std::vector<std::filesystem::path> mesh_files(const std::vector<std::filesystem::path>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path& input : inputs) {
    if (is_input_file(input)) {
      files.push_back(input);
      continue;
    }
    const std::size_t before = files.size();
    for (const std::filesystem::path& file : list_input_files(input).files) {
      try {
        mesh_format_from_extension(file);
        files.push_back(file);
      } catch (const InputError&) {  // not a surface file
      }
    }
    if (files.size() == before) {
      throw InputError(input.string() + ": no surface file (.stl .surf .wrl .wrl.gz .obj .ply) in this folder");
    }
  }
  return files;
}

TriMesh read_mesh(const std::filesystem::path& path) {
  switch (detect_mesh_format(path)) {
    case MeshFormat::stl: return read_stl(path);
    case MeshFormat::surf: return read_surf(path);
    case MeshFormat::vrml: return read_vrml(path);
    case MeshFormat::obj: return read_obj(path);
    case MeshFormat::ply: return read_ply(path);
  }
  throw std::logic_error("read_mesh: unhandled format");
}

void write_mesh(const TriMesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  switch (mesh_format_from_extension(path)) {
    case MeshFormat::stl: return write_stl(mesh, path, options.ascii ? StlEncoding::ascii : StlEncoding::binary);
    case MeshFormat::surf: return write_surf(mesh, path, options.ascii ? SurfEncoding::ascii : SurfEncoding::binary);
    case MeshFormat::vrml: return write_vrml(mesh, path);
    case MeshFormat::obj: return write_obj(mesh, path);
    case MeshFormat::ply: return write_ply(mesh, path, options.ascii ? PlyEncoding::ascii : PlyEncoding::binary_little_endian);
  }
  throw std::logic_error("write_mesh: unhandled format");
}

}  // namespace vakhum
