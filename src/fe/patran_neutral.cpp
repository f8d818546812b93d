// Patran 2.5 neutral file reader and writer (guide chapter IV: "NEUTRAL
// (Patran 2.5)", the format of BONEMAT's input and output meshes).
//
// Sources (docs/fe-formats.md): the Patran 2.5 neutral file layout as
// BONEMAT writes and reads it (MAF mmoBonemat.cpp, 2006) and WARP3D's
// ouneut.f. Every packet begins with a header card (I2,8I8):
//   IT  ID  IV  KC  N1..N5
// IT the packet type, ID the node/element/material id, IV a type-specific
// value (the element shape), KC the number of data cards that follow.
//   25 title      1 card (A80)
//   26 summary    1 card: date, time, version (the counts sit in N1..N5)
//    1 node       (3E16.9) X Y Z; (I1,1A1,I8,I8,I8,2X,6I1) ICF GTYPE NDF CONFIG CID PSPC
//    2 element    IV = shape (2 bar, 3 tri, 4 quad, 5 tet, 6 pyramid, 7 wedge, 8 hex);
//                 (4I8,3E16.9) NODES CONFIG PID CEID, 3 angles; then the nodes (10I8)
//    3 material   ID = material, KC = 20: 19 cards (5E16.9) and one E16.9, 96 values;
//                 BONEMAT: value 2 rho, 27-29 Ex Ey Ez, 30-32 nu, 33-35 G
//    4 property, 21 named component: kept verbatim
//   99 end
// Fields are taken by column, never split at blanks: HyperMesh abuts
// E16.9 numbers. The node cards of an element may hold more than 10 nodes
// on one line (BONEMAT writes all its nodes on one line): every 8 columns
// of them are read until the element has its NODES.
//
// The element's PID is its material when a packet 3 of that id exists
// (BONEMAT's convention), and its property in every case.
#include "vakhum/fe/patran_neutral.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <unordered_set>

#include "fe_text.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

using fe_text::parse_integer;
using fe_text::parse_real;

std::string_view field(std::string_view line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return {};
  return line.substr(start, width);
}

// Patran's mid-side node order for the quadratic solids is taken to be
// NASTRAN's (bottom edges, vertical edges, top edges): VTK position k
// after the corners <- Patran position.
constexpr std::size_t hexa20_from_patran[12] = {8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15};
constexpr std::size_t wedge15_from_patran[9] = {6, 7, 8, 12, 13, 14, 9, 10, 11};

std::optional<ElementType> shape_type(std::int64_t shape, std::int64_t nodes) {
  switch (shape) {
    case 2: return nodes == 2 ? std::optional(ElementType::line2) : std::nullopt;
    case 3: return nodes == 3 ? std::optional(ElementType::tri3) : nodes == 6 ? std::optional(ElementType::tri6) : std::nullopt;
    case 4:
      return nodes == 4 ? std::optional(ElementType::quad4)
             : nodes == 8 ? std::optional(ElementType::quad8)
             : nodes == 9 ? std::optional(ElementType::quad9)
                          : std::nullopt;
    case 5: return nodes == 4 ? std::optional(ElementType::tetra4) : nodes == 10 ? std::optional(ElementType::tetra10) : std::nullopt;
    case 6: return nodes == 5 ? std::optional(ElementType::pyramid5) : nodes == 13 ? std::optional(ElementType::pyramid13) : std::nullopt;
    case 7: return nodes == 6 ? std::optional(ElementType::wedge6) : nodes == 15 ? std::optional(ElementType::wedge15) : std::nullopt;
    case 8: return nodes == 8 ? std::optional(ElementType::hexa8) : nodes == 20 ? std::optional(ElementType::hexa20) : std::nullopt;
    default: return std::nullopt;
  }
}

int shape_code(ElementType type) {
  switch (type) {
    case ElementType::line2: return 2;
    case ElementType::tri3:
    case ElementType::tri6: return 3;
    case ElementType::quad4:
    case ElementType::quad8:
    case ElementType::quad9: return 4;
    case ElementType::tetra4:
    case ElementType::tetra10: return 5;
    case ElementType::pyramid5:
    case ElementType::pyramid13: return 6;
    case ElementType::wedge6:
    case ElementType::wedge15: return 7;
    case ElementType::hexa8:
    case ElementType::hexa20: return 8;
  }
  return 0;
}

class PatranReader {
 public:
  PatranReader(const std::filesystem::path& path, const std::string& text) : builder_(path.string()), lines_(text) {}

  FeMesh read() {
    std::string_view line;
    bool ended = false;
    while (!ended && next(line)) {
      if (fe_text::strip(line).empty()) continue;
      const std::size_t header_line = lines_.line_number();
      const auto it = integer(line, 0, 2, "IT, the packet type (I2)");
      const auto id = integer(line, 2, 8, "ID (I8)");
      const auto iv = integer(line, 10, 8, "IV (I8)");
      const auto kc = integer(line, 18, 8, "KC, the number of data cards (I8)");
      if (kc < 0) fail("KC is " + std::to_string(kc) + ", expected a card count of 0 or more");
      switch (it) {
        case 25:
          if (kc >= 1 && next_card(line, "the title card")) builder_.mesh().title = std::string(fe_text::strip(line));
          skip_cards(kc - 1);
          break;
        case 26: skip_cards(kc); break;  // the counts are recomputed
        case 1: read_node(id, kc, header_line); break;
        case 2: read_element(id, iv, kc, header_line); break;
        case 3: read_material(id, kc, header_line); break;
        case 99: ended = true; break;
        default: keep_packet(line, kc); break;
      }
    }
    if (!ended) throw ParseError(builder_.file(), lines_.line_number(), "expected packet 99 (the end), found the end of the file");
    // BONEMAT's convention: a PID that names a material is the element's material.
    FeMesh& mesh = builder_.mesh();
    std::unordered_set<std::int64_t> materials;
    for (const FeMaterial& material : mesh.materials) materials.insert(material.id);
    for (FeElement& element : mesh.elements) {
      if (materials.count(element.property)) element.material = element.property;
    }
    return builder_.finish();
  }

 private:
  bool next(std::string_view& line) { return lines_.next(line); }

  bool next_card(std::string_view& line, const std::string& what) {
    if (!next(line)) fail("expected " + what + ", found the end of the file");
    return true;
  }

  void skip_cards(std::int64_t count) {
    std::string_view line;
    for (std::int64_t k = 0; k < count; ++k) next_card(line, "a data card of the packet");
  }

  // The node cards KC still counts, unless the nodes were all on fewer
  // lines (BONEMAT's one-line form): then the next line is a packet header.
  void skip_node_cards(std::int64_t count) {
    for (std::int64_t k = 0; k < count; ++k) {
      const std::size_t position = lines_.position();
      const std::size_t number = lines_.line_number();
      std::string_view line;
      if (!next(line)) return;
      if (looks_like_header(line)) {
        lines_.resume_at(position, number);
        return;
      }
    }
  }

  // A header card (I2,8I8): an integer packet type in columns 1-2 and
  // integers in the next three fields.
  static bool looks_like_header(std::string_view line) {
    if (line.size() < 26 || fe_text::strip(line.substr(0, 2)).empty()) return false;
    for (std::size_t start : {std::size_t{0}, std::size_t{2}, std::size_t{10}, std::size_t{18}}) {
      const std::string_view f = line.substr(start, start == 0 ? 2 : 8);
      if (!fe_text::strip(f).empty() && !parse_integer(f)) return false;
    }
    return true;
  }

  void keep_packet(std::string_view header, std::int64_t count) {
    std::string text(header);
    text += '\n';
    std::string_view line;
    for (std::int64_t k = 0; k < count; ++k) {
      next_card(line, "a data card of the packet");
      text.append(line);
      text += '\n';
    }
    builder_.mesh().extras.push_back({"patran", text});
  }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(builder_.file(), lines_.line_number(), what); }

  std::int64_t integer(std::string_view line, std::size_t start, std::size_t width, const char* what) const {
    const std::string_view text = field(line, start, width);
    if (fe_text::strip(text).empty()) return 0;
    const auto value = parse_integer(text);
    if (!value) fail("columns " + std::to_string(start + 1) + "-" + std::to_string(start + width) + ": expected " + what + ", found '" + std::string(text) + "'");
    return *value;
  }

  double real(std::string_view line, std::size_t start, const char* what) const {
    const std::string_view text = field(line, start, 16);
    const auto value = parse_real(text);
    if (!value) fail("columns " + std::to_string(start + 1) + "-" + std::to_string(start + 16) + ": expected " + what + " (E16.9), found '" + std::string(text) + "'");
    return *value;
  }

  void read_node(std::int64_t id, std::int64_t kc, std::size_t header_line) {
    if (kc < 1) fail("node packet with KC " + std::to_string(kc) + ", expected 2 cards");
    std::string_view line;
    next_card(line, "the node coordinates (3E16.9)");
    Eigen::Vector3d p;  // one by one: the order of a constructor's arguments is unspecified
    p.x() = real(line, 0, "X");
    p.y() = real(line, 16, "Y");
    p.z() = real(line, 32, "Z");
    skip_cards(kc - 1);
    builder_.add_node(id, p, header_line);
  }

  void read_element(std::int64_t id, std::int64_t shape, std::int64_t kc, std::size_t header_line) {
    if (kc < 1) fail("element packet with KC " + std::to_string(kc) + ", expected at least 2 cards");
    std::string_view line;
    next_card(line, "the element card (4I8,3E16.9)");
    const std::int64_t count = integer(line, 0, 8, "NODES");
    const std::int64_t pid = integer(line, 16, 8, "PID");
    const std::optional<ElementType> type = shape_type(shape, count);
    if (!type) {
      fail("element " + std::to_string(id) + ": shape " + std::to_string(shape) + " with " + std::to_string(count) +
           " nodes, expected bar 2, tri 3/6, quad 4/8/9, tet 4/10, pyramid 5/13, wedge 6/15 or hex 8/20");
    }
    std::vector<std::int64_t> nodes;
    std::int64_t cards = 1;
    while (static_cast<std::int64_t>(nodes.size()) < count) {
      next_card(line, "the node card of element " + std::to_string(id) + " (10I8)");
      ++cards;
      for (std::size_t start = 0; start < line.size() && static_cast<std::int64_t>(nodes.size()) < count; start += 8) {
        nodes.push_back(integer(line, start, 8, "a node id (I8)"));
      }
      if (fe_text::strip(line).empty()) fail("element " + std::to_string(id) + ": a blank node card, expected node ids");
    }
    skip_node_cards(kc - cards);
    if (*type == ElementType::hexa20 || *type == ElementType::wedge15) {
      const std::size_t corners = corner_count(*type);
      const std::size_t* order = *type == ElementType::hexa20 ? hexa20_from_patran : wedge15_from_patran;
      std::vector<std::int64_t> vtk(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(corners));
      for (std::size_t k = 0; k < nodes.size() - corners; ++k) vtk.push_back(nodes[order[k]]);
      nodes = std::move(vtk);
    }
    builder_.add_element(id, *type, std::move(nodes), 0, pid, header_line);
  }

  void read_material(std::int64_t id, std::int64_t kc, std::size_t header_line) {
    std::vector<double> values;
    std::string_view line;
    for (std::int64_t k = 0; k < kc; ++k) {
      next_card(line, "a material card (5E16.9)");
      for (std::size_t start = 0; start + 1 < line.size() && values.size() < 96; start += 16) {
        if (fe_text::strip(field(line, start, 16)).empty()) break;
        values.push_back(real(line, start, "a material value"));
      }
    }
    if (values.size() < 30) fail("material " + std::to_string(id) + ": " + std::to_string(values.size()) + " values, expected 96 (rho at 2, E at 27, nu at 30)");
    FeMaterial& material = builder_.material(id, header_line);
    if (values[1] != 0) material.density = values[1];  // 0: none given (the writer's convention)
    material.youngs_modulus = values[26];
    material.poisson_ratio = values[29];
  }

  fe_text::FeMeshBuilder builder_;
  LineScanner lines_;
};

void append_header(std::string& out, int it, std::int64_t id, std::int64_t iv, std::int64_t kc,
                   std::array<std::int64_t, 5> n = {0, 0, 0, 0, 0}) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%2d%8lld%8lld%8lld%8lld%8lld%8lld%8lld%8lld\n", it, static_cast<long long>(id),
                static_cast<long long>(iv), static_cast<long long>(kc), static_cast<long long>(n[0]),
                static_cast<long long>(n[1]), static_cast<long long>(n[2]), static_cast<long long>(n[3]),
                static_cast<long long>(n[4]));
  out += buffer;
}

void append_e16(std::string& out, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%16.9E", value);
  out += buffer;
}

}  // namespace

FeMesh read_patran_neutral(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return PatranReader(path, text).read();
}

void write_patran_neutral(const FeMesh& mesh, const std::filesystem::path& path) {
  check_fe_mesh(mesh, path.string());
  // Ids go into I8 fields.
  const auto check_id = [&](std::int64_t id, const char* what) {
    if (id > 99'999'999) throw InputError(path.string() + ": " + what + " id " + std::to_string(id) + " has more than the 8 digits of Patran's I8 fields");
  };
  for (const std::int64_t id : mesh.node_ids) check_id(id, "node");
  for (const FeElement& e : mesh.elements) check_id(std::max(e.id, std::max(e.material, e.property)), "element, material or property");
  for (const FeMaterial& m : mesh.materials) check_id(m.id, "material");
  std::string out;
  append_header(out, 25, 0, 0, 1);
  out += (mesh.title.empty() ? std::string("vakhum") : mesh.title.substr(0, 80)) + '\n';
  append_header(out, 26, 0, 0, 1,
                {static_cast<std::int64_t>(mesh.nodes.size()), static_cast<std::int64_t>(mesh.elements.size()),
                 static_cast<std::int64_t>(mesh.materials.size()), 0, 0});
  out += "01-Jan-70   00:00:00         2.5\n";  // a fixed date: the same mesh gives the same file
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    append_header(out, 1, mesh.node_ids[n], 0, 2);
    for (int k = 0; k < 3; ++k) append_e16(out, mesh.nodes[n][k]);
    out += "\n1G       6       0       0  000000\n";
  }
  for (const FeElement& e : mesh.elements) {
    if (std::find(e.nodes.begin(), e.nodes.end(), FeElement::missing_node) != e.nodes.end()) {
      throw InputError(path.string() + ": element " + std::to_string(e.id) + " has a missing mid-side node, which Patran cannot hold");
    }
    std::vector<std::int64_t> ids;
    for (std::size_t k = 0; k < e.nodes.size(); ++k) ids.push_back(fe_text::node_id(mesh, e, k));
    if (e.type == ElementType::hexa20 || e.type == ElementType::wedge15) {
      const std::size_t corners = corner_count(e.type);
      const std::size_t* order = e.type == ElementType::hexa20 ? hexa20_from_patran : wedge15_from_patran;
      std::vector<std::int64_t> patran = ids;
      for (std::size_t k = 0; k < ids.size() - corners; ++k) patran[order[k]] = ids[corners + k];
      ids = std::move(patran);
    }
    const std::int64_t cards = 1 + static_cast<std::int64_t>((ids.size() + 9) / 10);  // KC = 1 + ceil(n / 10)
    append_header(out, 2, e.id, shape_code(e.type), cards);
    const std::int64_t pid = e.material != 0 ? e.material : e.property;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%8zu%8d%8lld%8d", ids.size(), 0, static_cast<long long>(pid), 0);
    out += buffer;
    for (int k = 0; k < 3; ++k) append_e16(out, 0.0);
    out += '\n';
    for (std::size_t k = 0; k < ids.size(); ++k) {
      std::snprintf(buffer, sizeof buffer, "%8lld", static_cast<long long>(ids[k]));
      out += buffer;
      if (k % 10 == 9 || k + 1 == ids.size()) out += '\n';
    }
  }
  for (const FeMaterial& m : mesh.materials) {
    append_header(out, 3, m.id, 1, 20);
    std::array<double, 96> values{};
    values[1] = m.density.value_or(0.0);
    const double g = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
    for (int k = 0; k < 3; ++k) {
      values[26 + k] = m.youngs_modulus;
      values[29 + k] = m.poisson_ratio;
      values[32 + k] = g;
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      append_e16(out, values[k]);
      if (k % 5 == 4 || k + 1 == values.size()) out += '\n';
    }
  }
  for (const FeExtra& extra : mesh.extras) {
    if (extra.format == "patran") out += extra.text;
  }
  append_header(out, 99, 0, 0, 1);
  AtomicOutput file(path);
  file.write(out);
  file.commit();
}

}  // namespace vakhum
