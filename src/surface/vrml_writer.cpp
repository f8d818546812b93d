// VRML97 mesh writer (ISO/IEC 14772-1:1997): one Shape per patch, all
// sharing one Coordinate node (DEF in the first Shape, USE after), so that
// read_vrml gives back the same vertices, in the same order, exactly.
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {

// A valid VRML node name (§5.6 IdFirstChar, IdRestChars): characters that
// are not allowed become '_', a leading digit, '+' or '-' gets a '_' first.
std::string vrml_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    const bool bad = u <= 0x20 || u == 0x7f || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' ||
                     c == '[' || c == '\\' || c == ']' || c == '{' || c == '}';
    out += bad ? '_' : c;
  }
  if (!out.empty() && ((out[0] >= '0' && out[0] <= '9') || out[0] == '+' || out[0] == '-')) out.insert(out.begin(), '_');
  static const char* const reserved[] = {"DEF", "EXTERNPROTO", "FALSE", "IS",   "NULL", "PROTO",
                                         "ROUTE", "TO",        "TRUE",  "USE", "eventIn", "eventOut",
                                         "exposedField", "field"};
  for (const char* word : reserved) {
    if (out == word) out.insert(out.begin(), '_');
  }
  return out;
}

void append_points(std::string& out, const TriMesh& mesh) {
  for (const Eigen::Vector3d& p : mesh.vertices) {
    out += "        ";
    for (int k = 0; k < 3; ++k) {
      if (k > 0) out += ' ';
      append_shortest(out, p[k]);
    }
    out += ",\n";
  }
}

void append_shape(std::string& out, const TriMesh& mesh, const std::string& name, bool first_shape, bool shared,
                  const std::vector<std::size_t>& triangles) {
  out += name.empty() ? "Shape {\n" : "DEF " + name + " Shape {\n";
  out += "  appearance Appearance { material Material { diffuseColor 0.8 0.8 0.8 } }\n";
  out += "  geometry IndexedFaceSet {\n";
  out += "    solid TRUE\n";
  out += "    ccw TRUE\n";
  if (first_shape) {
    out += shared ? "    coord DEF vakhum_points Coordinate {\n" : "    coord Coordinate {\n";
    out += "      point [\n";
    append_points(out, mesh);
    out += "      ]\n";
    out += "    }\n";
  } else {
    out += "    coord USE vakhum_points\n";
  }
  out += "    coordIndex [\n";
  for (const std::size_t t : triangles) {
    const auto& corners = mesh.triangles[t];
    out += "      " + std::to_string(corners[0]) + ' ' + std::to_string(corners[1]) + ' ' + std::to_string(corners[2]) +
           " -1,\n";
  }
  out += "    ]\n";
  out += "  }\n";
  out += "}\n";
}

}  // namespace

void write_vrml(const TriMesh& mesh, const std::filesystem::path& path) {
  check_tri_mesh(mesh, path.string());
  // Triangles of each Shape: one group per non-empty patch, or all of them.
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::string> names;
  if (mesh.triangle_patch.empty()) {
    groups.emplace_back(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) groups.back()[t] = t;
    names.emplace_back();
  } else {
    std::vector<std::vector<std::size_t>> by_patch(mesh.patches.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) by_patch[mesh.triangle_patch[t]].push_back(t);
    for (std::size_t p = 0; p < by_patch.size(); ++p) {
      if (by_patch[p].empty()) continue;
      groups.push_back(std::move(by_patch[p]));
      names.push_back(vrml_name(mesh.patches[p].name));
    }
  }

  if (groups.empty()) {  // no triangles: the vertices still go out
    groups.emplace_back();
    names.emplace_back();
  }

  std::string out = "#VRML V2.0 utf8\n# written by vakhum\n";
  for (std::size_t g = 0; g < groups.size(); ++g) append_shape(out, mesh, names[g], g == 0, groups.size() > 1, groups[g]);
  write_file_atomically(path, out);
}

}  // namespace vakhum
