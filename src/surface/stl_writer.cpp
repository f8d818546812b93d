// STL writer, binary (default) and ASCII (guide §3.1).
//
// Facet normals come from the winding: n = (v1 - v0) x (v2 - v0), normalised,
// zero for a degenerate facet. Binary corners are float32, the format's
// precision. ASCII corners are the shortest text that reads back as the same
// double, so that any mesh (float32 corners included) reads back bit for bit.
// ASCII writes one solid per run of consecutive triangles of one patch, so
// the facet order is kept; the solid takes the patch name.
#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/number_format.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

constexpr std::size_t flush_bytes = std::size_t{1} << 20;

Eigen::Vector3d facet_normal(const TriMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
  const double length = n.norm();
  return length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

void write_binary(const TriMesh& mesh, AtomicOutput& out) {
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError(out.destination().string() + ": " + std::to_string(mesh.triangles.size()) +
                     " triangles do not fit a binary STL's 32-bit count");
  }
  // Not "solid ...": naive readers take that for ASCII.
  unsigned char header[84];
  std::memset(header, ' ', 80);
  const char title[] = "binary STL written by vakhum";
  std::memcpy(header, title, sizeof title - 1);
  store_le32(header + 80, static_cast<std::uint32_t>(mesh.triangles.size()));
  out.write(std::string_view(reinterpret_cast<const char*>(header), sizeof header));

  std::vector<unsigned char> buffer;
  buffer.reserve(flush_bytes + 50);
  for (const auto& t : mesh.triangles) {
    unsigned char record[50] = {};  // attribute bytes stay 0
    const Eigen::Vector3d n = facet_normal(mesh, t);
    for (int k = 0; k < 3; ++k) store_le_float(record + 4 * k, static_cast<float>(n[k]));
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& v = mesh.vertices[t[c]];
      for (int k = 0; k < 3; ++k) store_le_float(record + 12 + 12 * c + 4 * k, static_cast<float>(v[k]));
    }
    buffer.insert(buffer.end(), record, record + sizeof record);
    if (buffer.size() >= flush_bytes) {
      out.write(std::string_view(reinterpret_cast<const char*>(buffer.data()), buffer.size()));
      buffer.clear();
    }
  }
  out.write(std::string_view(reinterpret_cast<const char*>(buffer.data()), buffer.size()));
}

void write_ascii(const TriMesh& mesh, AtomicOutput& out) {
  std::string text;
  text.reserve(flush_bytes + 1024);
  const std::size_t count = mesh.triangles.size();
  std::size_t t = 0;
  do {  // one solid per run of one patch; one (empty) solid for an empty mesh
    const std::uint32_t patch = mesh.triangle_patch.empty() ? 0 : mesh.triangle_patch[t < count ? t : 0];
    const std::string name = patch < mesh.patches.size() ? mesh.patches[patch].name : std::string();
    text += name.empty() ? "solid\n" : "solid " + name + "\n";
    for (; t < count && (mesh.triangle_patch.empty() || mesh.triangle_patch[t] == patch); ++t) {
      const auto& triangle = mesh.triangles[t];
      const Eigen::Vector3d n = facet_normal(mesh, triangle);
      text += " facet normal ";
      for (int k = 0; k < 3; ++k) {
        append_shortest(text, static_cast<float>(n[k]));  // recomputed on read: float precision is plenty
        text += k < 2 ? ' ' : '\n';
      }
      text += "  outer loop\n";
      for (const std::uint32_t corner : triangle) {
        text += "   vertex ";
        for (int k = 0; k < 3; ++k) {
          append_shortest(text, mesh.vertices[corner][k]);
          text += k < 2 ? ' ' : '\n';
        }
      }
      text += "  endloop\n endfacet\n";
      if (text.size() >= flush_bytes) {
        out.write(text);
        text.clear();
      }
    }
    text += name.empty() ? "endsolid\n" : "endsolid " + name + "\n";
  } while (t < count);
  out.write(text);
}

}  // namespace

void write_stl(const TriMesh& mesh, const std::filesystem::path& path, StlEncoding encoding) {
  check_tri_mesh(mesh, path.string());
  AtomicOutput out(path);
  if (encoding == StlEncoding::binary) {
    write_binary(mesh, out);
  } else {
    write_ascii(mesh, out);
  }
  out.commit();
}

}  // namespace vakhum
