// Amira HyperSurface writer (.surf, guide §3.1): the layout Amira itself
// writes (header, Parameters, Vertices, NBranchingPoints, NVerticesOnCurves,
// BoundaryCurves, Patches with InnerRegion, OuterRegion, BoundaryID,
// BranchingPoints, Triangles). ASCII numbers are the shortest text that
// reads back as the same double; BINARY stores big-endian float32 and int32.
#include <algorithm>
#include <bit>
#include <limits>
#include <stdexcept>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/number_format.h"
#include "vakhum/surface/surf.h"

namespace vakhum {
namespace {

struct SurfPatch {
  std::string inner, outer;
  int boundary_id = 0;
  std::vector<std::size_t> triangles;
};

// Region names are single words in the file.
std::string region_word(const std::string& name, const char* fallback) {
  if (name.empty()) return fallback;
  std::string out = name;
  for (char& c : out) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '{' || c == '}' || c == '#') c = '_';
  }
  return out;
}

std::vector<SurfPatch> surf_patches(const TriMesh& mesh) {
  std::vector<SurfPatch> patches;
  if (mesh.triangle_patch.empty()) {
    patches.push_back({"Inside", "Exterior", 0, {}});
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) patches.back().triangles.push_back(t);
    return patches;
  }
  for (const MeshPatch& p : mesh.patches) {
    patches.push_back({region_word(p.inner_region.empty() ? p.name : p.inner_region, "Inside"),
                       region_word(p.outer_region, "Exterior"), p.boundary_id, {}});
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) patches[mesh.triangle_patch[t]].triangles.push_back(t);
  return patches;
}

// Without a Parameters block of its own, the mesh gets one listing the
// regions its patches name, as Amira expects.
std::string default_parameters(const std::vector<SurfPatch>& patches) {
  std::vector<std::string> regions;
  for (const SurfPatch& p : patches) {
    for (const std::string* region : {&p.outer, &p.inner}) {
      if (std::find(regions.begin(), regions.end(), *region) == regions.end()) regions.push_back(*region);
    }
  }
  std::string out = "\n    Materials {\n";
  for (std::size_t i = 0; i < regions.size(); ++i) {
    out += "        " + regions[i] + " {\n            Id " + std::to_string(i + 1) + "\n        }\n";
  }
  out += "    }\n";
  return out;
}

void append_big_endian(std::string& out, std::uint32_t value) {
  unsigned char bytes[4];
  store_be32(bytes, value);
  out.append(reinterpret_cast<const char*>(bytes), 4);
}

void check_binary_limits(const TriMesh& mesh, const std::filesystem::path& path) {
  if (mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw InputError(path.string() + ": cannot write mesh: more vertices than a 32-bit index can number");
  }
  constexpr double float_max = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (mesh.vertices[i].cwiseAbs().maxCoeff() > float_max) {
      throw InputError(path.string() + ": cannot write mesh: vertex " + std::to_string(i) +
                       " exceeds the float32 range of binary SURF");
    }
  }
}

}  // namespace

void write_surf(const TriMesh& mesh, const std::filesystem::path& path, SurfEncoding encoding) {
  check_tri_mesh(mesh, path.string());
  const bool binary = encoding == SurfEncoding::binary;
  if (binary) check_binary_limits(mesh, path);
  const std::vector<SurfPatch> patches = surf_patches(mesh);

  std::string out = binary ? "# HyperSurface 0.1 BINARY\n\n" : "# HyperSurface 0.1 ASCII\n\n";
  out += "Parameters {";
  out += mesh.amira_parameters.empty() ? default_parameters(patches) : mesh.amira_parameters;
  out += "}\n\n";

  out += "Vertices " + std::to_string(mesh.vertices.size()) + "\n";
  for (const Eigen::Vector3d& p : mesh.vertices) {
    if (binary) {
      for (int k = 0; k < 3; ++k) append_big_endian(out, std::bit_cast<std::uint32_t>(static_cast<float>(p[k])));
    } else {
      for (int k = 0; k < 3; ++k) {
        out += k == 0 ? '\t' : ' ';
        append_shortest(out, p[k]);
      }
      out += '\n';
    }
  }
  if (binary) out += '\n';
  out += "NBranchingPoints 0\nNVerticesOnCurves 0\nBoundaryCurves 0\n";
  out += "Patches " + std::to_string(patches.size()) + "\n";
  for (const SurfPatch& patch : patches) {
    out += "{\n";
    out += "InnerRegion " + patch.inner + "\n";
    out += "OuterRegion " + patch.outer + "\n";
    out += "BoundaryID " + std::to_string(patch.boundary_id) + "\n";
    out += "BranchingPoints 0\n\n";
    out += "Triangles " + std::to_string(patch.triangles.size()) + "\n";
    for (const std::size_t t : patch.triangles) {
      const auto& c = mesh.triangles[t];
      if (binary) {
        for (const std::uint32_t v : c) append_big_endian(out, v + 1);
      } else {
        out += "  " + std::to_string(c[0] + 1) + ' ' + std::to_string(c[1] + 1) + ' ' + std::to_string(c[2] + 1) + '\n';
      }
    }
    if (binary) out += '\n';
    out += "}\n";
  }
  write_file_atomically(path, out);
}

}  // namespace vakhum
