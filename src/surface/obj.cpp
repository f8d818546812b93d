// Wavefront OBJ, geometry only.
//
// Read: `v x y z [w]` (w ignored), `f` with the corner forms i, i/t, i//n and
// i/t/n (only the vertex index i is used; a negative i counts back from the
// latest vertex), polygons triangulated as fans (0,1,2), (0,2,3), ...;
// `g` and `o` start a patch named by the rest of the line (a name seen
// before reuses its patch; faces before the first group go to a patch named
// ""). A file without g/o has no patches. vt, vn, usemtl, mtllib, s, l, p
// and comments are skipped.
// Write: vertices as the shortest text that reads back as the same double,
// 1-based faces, `g NAME` at each change of patch (facet order kept).
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/surface/obj.h"

namespace vakhum {
namespace {

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& name) : scanner_(text), name_(name) {}

  TriMesh parse() {
    std::string_view line;
    while (scanner_.next(line)) {
      const std::string_view content = trim(line);
      if (content.empty() || content.front() == '#') continue;
      const std::size_t blank = content.find_first_of(" \t");
      const std::string_view keyword = content.substr(0, blank);
      const std::string_view rest = blank == std::string_view::npos ? std::string_view() : trim(content.substr(blank));
      if (keyword == "v") {
        read_vertex(rest);
      } else if (keyword == "f") {
        read_face(rest);
      } else if (keyword == "g" || keyword == "o") {
        start_patch(std::string(rest));
      }
    }
    if (mesh_.vertices.empty() && mesh_.triangles.empty()) {
      throw ParseError(name_, 0, "no 'v' or 'f' line: expected a Wavefront OBJ mesh");
    }
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(name_, scanner_.line_number(), what); }

  void read_vertex(std::string_view rest) {
    std::string_view fields[4];
    const std::size_t n = split_fields(rest, fields, 4);
    if (n < 3 || n > 4) fail("'v' line: expected 3 coordinates (and an optional w), found " + std::to_string(n) + " fields");
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      if (!parse_number(fields[k], p[k])) fail("'v' line: coordinate '" + std::string(fields[k]) + "' is not a finite number");
    }
    if (mesh_.vertices.size() == std::numeric_limits<std::uint32_t>::max()) fail("more than 4294967295 vertices");
    mesh_.vertices.push_back(p);
  }

  std::uint32_t corner_index(std::string_view corner) {
    const std::string_view index_text = corner.substr(0, corner.find('/'));
    const bool negative = !index_text.empty() && index_text.front() == '-';
    std::size_t index = 0;
    if (!parse_count(negative ? index_text.substr(1) : index_text, index) || index == 0) {
      fail("'f' line: corner '" + std::string(corner) + "': expected a vertex index (1-based, or negative)");
    }
    const std::size_t count = mesh_.vertices.size();
    if (index > count) {
      fail("'f' line: vertex index " + std::string(index_text) + " is out of range: " + std::to_string(count) +
           " vertices are defined so far");
    }
    return static_cast<std::uint32_t>(negative ? count - index : index - 1);
  }

  void read_face(std::string_view rest) {
    corners_.clear();
    std::size_t i = 0;
    while (i < rest.size()) {
      while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
      const std::size_t begin = i;
      while (i < rest.size() && rest[i] != ' ' && rest[i] != '\t') ++i;
      if (i > begin) corners_.push_back(corner_index(rest.substr(begin, i - begin)));
    }
    if (corners_.size() < 3) fail("'f' line: expected at least 3 corners, found " + std::to_string(corners_.size()));
    for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {
      mesh_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
      if (current_patch_ != none) mesh_.triangle_patch.push_back(current_patch_);
    }
  }

  void start_patch(std::string patch_name) {
    if (mesh_.patches.empty() && !mesh_.triangles.empty()) {  // faces before the first group
      mesh_.patches.push_back(MeshPatch{});
      mesh_.triangle_patch.assign(mesh_.triangles.size(), 0);
      patch_by_name_.emplace("", 0);
    }
    const auto [it, added] = patch_by_name_.try_emplace(patch_name, static_cast<std::uint32_t>(mesh_.patches.size()));
    if (added) mesh_.patches.push_back(MeshPatch{std::move(patch_name), "", "", 0});
    current_patch_ = it->second;
  }

  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  LineScanner scanner_;
  const std::string& name_;
  TriMesh mesh_;
  std::vector<std::uint32_t> corners_;
  std::unordered_map<std::string, std::uint32_t> patch_by_name_;
  std::uint32_t current_patch_ = none;
};

}  // namespace

TriMesh read_obj(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return ObjParser(text, path.string()).parse();
}

void write_obj(const TriMesh& mesh, const std::filesystem::path& path) {
  check_tri_mesh(mesh, path.string());
  AtomicOutput out(path);
  std::string text = "# written by vakhum\n";
  const auto flush_if_full = [&] {
    if (text.size() >= (std::size_t{1} << 20)) {
      out.write(text);
      text.clear();
    }
  };
  for (const Eigen::Vector3d& v : mesh.vertices) {
    text += 'v';
    for (int k = 0; k < 3; ++k) {
      text += ' ';
      append_shortest(text, v[k]);
    }
    text += '\n';
    flush_if_full();
  }
  const bool grouped = !mesh.triangle_patch.empty();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (grouped && (t == 0 || mesh.triangle_patch[t] != mesh.triangle_patch[t - 1])) {
      const std::string& group = mesh.patches[mesh.triangle_patch[t]].name;
      text += group.empty() ? "g\n" : "g " + group + '\n';
    }
    const auto& triangle = mesh.triangles[t];
    text += "f " + std::to_string(triangle[0] + 1) + ' ' + std::to_string(triangle[1] + 1) + ' ' +
            std::to_string(triangle[2] + 1) + '\n';
    flush_if_full();
  }
  out.write(text);
  out.commit();
}

}  // namespace vakhum
