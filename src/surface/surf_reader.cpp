// Amira HyperSurface reader (.surf, guide §3.1), ASCII and BINARY.
//
//   # HyperSurface 0.1 ASCII            (or BINARY)
//   Parameters { ... }                  kept verbatim
//   Vertices N                          N x 3 numbers, or N x 3 big-endian float32
//   NBranchingPoints n / NVerticesOnCurves n / BoundaryCurves n { } ...
//   Patches P
//   { InnerRegion a  OuterRegion b  BoundaryID k  BranchingPoints n
//     Triangles M  M x 3 indices (1-based), or M x 3 big-endian int32 }
//   Surfaces S { } ...                  skipped
//
// The reader works on tokens, not lines: real files put "{ InnerRegion"
// on one line and "} {" between patches. Binary data starts on the line
// after its count.
#include <bit>
#include <cmath>
#include <cstring>

#include "vakhum/io/input_file.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/surface/surf.h"

namespace vakhum {
namespace {

// Smallest ASCII record: "0 0 0\n" for a vertex or a triangle.
constexpr std::size_t min_ascii_record_bytes = 6;
constexpr std::size_t binary_record_bytes = 12;

class SurfParser {
 public:
  SurfParser(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  TriMesh parse() {
    read_header();
    TriMesh mesh;
    bool have_vertices = false;
    bool have_patches = false;
    while (true) {
      const std::string_view key = word();
      if (key.empty()) break;
      const std::size_t key_line = token_line_;
      if (key == "Parameters") {
        mesh.amira_parameters = parameters_block();
      } else if (key == "Vertices") {
        read_vertices(mesh, key_line);
        have_vertices = true;
      } else if (key == "Patches") {
        if (!have_vertices) fail(key_line, "Patches before Vertices (expected 'Vertices N' first)");
        read_patches(mesh, key_line);
        have_patches = true;
      } else if (key == "{" || key == "}") {
        fail(key_line, "unexpected '" + std::string(key) + "' (expected a section name such as Vertices or Patches)");
      } else {
        skip_section();  // NBranchingPoints, NVerticesOnCurves, BoundaryCurves, Surfaces, Materials, ...
      }
    }
    if (!have_vertices) fail(0, "no 'Vertices N' section");
    if (!have_patches) fail(0, "no 'Patches N' section");
    return mesh;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw ParseError(name_, line, what); }
  [[noreturn]] void fail_at_byte(std::size_t offset, const std::string& what) const {
    throw ParseError(name_, 0, "byte " + std::to_string(offset) + ": " + what);
  }

  void read_header() {
    LineScanner scanner(text_);
    std::string_view first;
    scanner.next(first);
    std::string_view fields[4];
    const std::size_t n = split_fields(first, fields, 4);
    if (n != 4 || fields[0] != "#" || fields[1] != "HyperSurface" || (fields[3] != "ASCII" && fields[3] != "BINARY")) {
      fail(1, "expected the header '# HyperSurface 0.1 ASCII' or '# HyperSurface 0.1 BINARY'");
    }
    binary_ = fields[3] == "BINARY";
    position_ = first.size();
  }

  // Skips blanks, line ends and '#' comments, counting lines.
  void skip_blank() {
    while (position_ < text_.size()) {
      const char c = text_[position_];
      if (c == '\n' || c == '\r') {
        ++position_;
        if (c == '\r' && position_ < text_.size() && text_[position_] == '\n') ++position_;
        ++line_;
      } else if (c == ' ' || c == '\t') {
        ++position_;
      } else if (c == '#') {
        while (position_ < text_.size() && text_[position_] != '\n' && text_[position_] != '\r') ++position_;
      } else {
        break;
      }
    }
  }

  // The next token: "{", "}", or a run of other non-blank characters;
  // empty at the end of the text. Sets token_line_.
  std::string_view word() {
    skip_blank();
    token_line_ = line_;
    if (position_ >= text_.size()) return {};
    const std::size_t begin = position_;
    if (text_[position_] == '{' || text_[position_] == '}') {
      ++position_;
    } else {
      while (position_ < text_.size() && std::strchr(" \t\r\n{}", text_[position_]) == nullptr) ++position_;
    }
    return text_.substr(begin, position_ - begin);
  }

  std::string_view peek() {
    const std::size_t saved_position = position_, saved_line = line_;
    const std::string_view token = word();
    position_ = saved_position;
    line_ = saved_line;
    return token;
  }

  std::size_t count(const std::string& what) {
    const std::string_view token = word();
    std::size_t value = 0;
    if (!parse_count(token, value)) {
      fail(token_line_, "expected the count after '" + what + "', found '" + std::string(token) + "'");
    }
    return value;
  }

  // Never trust a count beyond what the rest of the file can hold.
  void check_fits(std::size_t records, std::size_t record_bytes, const std::string& what, std::size_t line) const {
    const std::size_t left = text_.size() - position_;
    if (records > left / record_bytes) {
      const std::string message = what + " " + std::to_string(records) + " declared, but the " + std::to_string(left) +
                                  " bytes left in the file cannot hold them (truncated file or wrong count)";
      if (binary_) fail_at_byte(position_, message);
      fail(line, message);
    }
  }

  // Moves past the next '{' or '}' outside "strings" and returns it; '\0'
  // at the end of the text.
  char next_brace() {
    bool in_string = false;
    while (position_ < text_.size()) {
      const char c = text_[position_++];
      if (c == '\n') ++line_;
      if (c == '"') in_string = !in_string;
      if (!in_string && (c == '{' || c == '}')) return c;
    }
    return '\0';
  }

  // Skips a { } block whose '{' is the next token.
  void skip_block() {
    word();
    const std::size_t open_line = token_line_;
    for (std::size_t depth = 1; depth > 0;) {
      const char brace = next_brace();
      if (brace == '\0') fail(open_line, "block opened here is never closed (expected '}')");
      depth = brace == '{' ? depth + 1 : depth - 1;
    }
  }

  static bool is_section_name(std::string_view word) {
    return word.empty() || word == "Vertices" || word == "Patches" || word == "NBranchingPoints" ||
           word == "NVerticesOnCurves" || word == "BoundaryCurves" || word == "Surfaces" || word == "Materials";
  }

  // The Parameters block, verbatim. A material line that lost its '{'
  // (natverse's malformed_labels.surf: "DL1" alone) balances the braces too
  // early; the block therefore ends where its braces balance *and* a
  // section name follows, or at a '}' beyond the balance, or else (the end
  // of the file reached) where they first balance.
  std::string parameters_block() {
    if (word() != "{") fail(token_line_, "expected '{' after Parameters");
    const std::size_t open_line = token_line_;
    const std::size_t begin = position_;
    std::size_t first_end = 0, first_end_line = 0;
    for (long depth = 1;;) {
      const char brace = next_brace();
      if (brace == '\0') {
        if (first_end == 0) fail(open_line, "Parameters block opened here is never closed (expected '}')");
        position_ = first_end;
        line_ = first_end_line;
        return std::string(text_.substr(begin, first_end - 1 - begin));
      }
      depth += brace == '{' ? 1 : -1;
      if (depth == 0 && first_end == 0) {
        first_end = position_;
        first_end_line = line_;
      }
      if (depth < 0 || (depth == 0 && is_section_name(peek()))) {
        return std::string(text_.substr(begin, position_ - 1 - begin));
      }
    }
  }

  // An unknown section: an optional count, then any number of { } blocks.
  void skip_section() {
    std::size_t ignored = 0;
    if (parse_count(peek(), ignored)) word();
    while (peek() == "{") skip_block();
  }

  // Binary data begins after the end of the line that holds its count.
  void start_binary(const std::string& what) {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\t')) ++position_;
    if (position_ < text_.size() && text_[position_] == '\r') ++position_;
    if (position_ >= text_.size() || text_[position_] != '\n') {
      fail_at_byte(position_, "expected the end of the '" + what + "' line before its binary data");
    }
    ++position_;
    ++line_;
  }

  std::uint32_t big_endian_u32(std::size_t offset) const {
    return load_be32(reinterpret_cast<const unsigned char*>(text_.data() + offset));
  }

  double number() {
    const std::string_view token = word();
    double value = 0.0;
    if (!parse_number(token, value)) {
      fail(token_line_, "expected a vertex coordinate (a finite number), found '" + std::string(token) + "'");
    }
    return value;
  }

  void read_vertices(TriMesh& mesh, std::size_t line) {
    const std::size_t n = count("Vertices");
    if (!mesh.vertices.empty()) fail(line, "a second Vertices section");
    if (binary_) {
      start_binary("Vertices");
      check_fits(n, binary_record_bytes, "Vertices", line);
      mesh.vertices.reserve(n);
      for (std::size_t i = 0; i < n; ++i) {
        double xyz[3];
        for (int k = 0; k < 3; ++k) {
          const float value = std::bit_cast<float>(big_endian_u32(position_));
          if (!std::isfinite(value)) fail_at_byte(position_, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
          xyz[k] = static_cast<double>(value);
          position_ += 4;
        }
        mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
      return;
    }
    check_fits(n, min_ascii_record_bytes, "Vertices", line);
    mesh.vertices.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = number(), y = number(), z = number();
      mesh.vertices.emplace_back(x, y, z);
    }
  }

  std::uint32_t ascii_index(std::size_t vertex_count) {
    const std::string_view token = word();
    std::size_t value = 0;
    if (!parse_count(token, value) || value < 1 || value > vertex_count) {
      fail(token_line_, "triangle corner '" + std::string(token) + "': expected a vertex index from 1 to " +
                            std::to_string(vertex_count));
    }
    return static_cast<std::uint32_t>(value - 1);
  }

  void read_triangles(TriMesh& mesh, std::size_t line) {
    const std::size_t n = count("Triangles");
    const std::size_t vertex_count = mesh.vertices.size();
    const auto patch = static_cast<std::uint32_t>(mesh.patches.size() - 1);
    if (binary_) {
      start_binary("Triangles");
      check_fits(n, binary_record_bytes, "Triangles", line);
    } else {
      check_fits(n, min_ascii_record_bytes, "Triangles", line);
    }
    mesh.triangles.reserve(mesh.triangles.size() + n);
    mesh.triangle_patch.reserve(mesh.triangle_patch.size() + n);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<std::uint32_t, 3> t;
      for (auto& corner : t) {
        if (!binary_) {
          corner = ascii_index(vertex_count);
          continue;
        }
        const auto value = static_cast<std::int32_t>(big_endian_u32(position_));
        if (value < 1 || static_cast<std::size_t>(value) > vertex_count) {
          fail_at_byte(position_, "triangle corner " + std::to_string(value) + ": expected a vertex index from 1 to " +
                                      std::to_string(vertex_count));
        }
        corner = static_cast<std::uint32_t>(value - 1);
        position_ += 4;
      }
      mesh.triangles.push_back(t);
      mesh.triangle_patch.push_back(patch);
    }
  }

  // `n` integers of a list we do not keep (BranchingPoints, BoundaryCurves).
  void skip_integers(std::size_t n) {
    check_fits(n, 2, "list of", token_line_);
    for (std::size_t i = 0; i < n; ++i) word();
  }

  void read_patches(TriMesh& mesh, std::size_t line) {
    const std::size_t n = count("Patches");
    check_fits(n, 4, "Patches", line);  // at least "{\n}\n" each
    for (std::size_t p = 0; p < n; ++p) {
      if (word() != "{") fail(token_line_, "expected '{' to open patch " + std::to_string(p + 1) + " of " + std::to_string(n));
      const std::size_t open_line = token_line_;
      mesh.patches.emplace_back();
      MeshPatch& patch = mesh.patches.back();
      bool have_triangles = false;
      while (true) {
        const std::string_view key = word();
        if (key.empty()) fail(open_line, "patch " + std::to_string(p + 1) + " opened here is never closed (expected '}')");
        if (key == "}") break;
        if (key == "InnerRegion" || key == "OuterRegion") {
          const std::string_view region = word();
          if (region.empty() || region == "{" || region == "}") fail(token_line_, "expected a region name after " + std::string(key));
          (key == "InnerRegion" ? patch.inner_region : patch.outer_region) = std::string(region);
        } else if (key == "BoundaryID") {
          const std::string_view id = word();
          double value = 0.0;
          if (!parse_number(id, value) || value != static_cast<int>(value)) {
            fail(token_line_, "expected an integer after BoundaryID, found '" + std::string(id) + "'");
          }
          patch.boundary_id = static_cast<int>(value);
        } else if (key == "Triangles") {
          if (have_triangles) fail(token_line_, "patch " + std::to_string(p + 1) + " has a second Triangles section");
          read_triangles(mesh, token_line_);
          have_triangles = true;
        } else if (key == "BranchingPoints" || key == "BoundaryCurves") {
          skip_integers(count(std::string(key)));
        } else {
          fail(token_line_, "unknown key '" + std::string(key) + "' in patch " + std::to_string(p + 1) +
                                " (expected InnerRegion, OuterRegion, BoundaryID, BranchingPoints, BoundaryCurves, "
                                "Triangles or '}')");
        }
      }
      if (!have_triangles) {
        fail(open_line, "patch " + std::to_string(p + 1) + " has no Triangles section");
      }
    }
  }

  std::string_view text_;
  std::string name_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;
  std::size_t token_line_ = 1;
  bool binary_ = false;
};

}  // namespace

TriMesh read_surf(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  return SurfParser(bytes, path.string()).parse();
}

}  // namespace vakhum
