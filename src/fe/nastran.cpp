// NASTRAN bulk data reader and writer (guide chapter IV: meshes "in ...
// NASTRAN ... input format").
//
// Card layouts (MSC Nastran Quick Reference Guide, "Bulk Data Entry
// Format"): small field is 10 fields of 8 columns, field 1 the card name,
// fields 2-9 data, field 10 (columns 73-80) the continuation. Large field
// (name ending in '*') has 4 data fields of 16 columns in columns 9-72,
// and its continuation cards begin with '*'. Free field separates fields by
// commas. A continuation card begins with '+', '*', or a blank field 1.
// Reals may omit the E of their exponent ("2.9+7"). Solid cards: CHEXA
// EID PID G1..G20, CPENTA G1..G15, CTETRA G1..G10, CPYRAM G1..G13; PSOLID
// PID MID; MAT1 MID E G NU RHO; GRID ID CP X1 X2 X3 CD.
//
// The quadratic hexahedron and wedge list their mid-side nodes in another
// order than VTK: CHEXA G9-G12 are the bottom edges, G13-G16 the vertical
// edges, G17-G20 the top edges (VTK: bottom, top, vertical); CPENTA
// G7-G9 bottom, G10-G12 vertical, G13-G15 top. CTETRA and CPYRAM agree
// with VTK.
#include "vakhum/fe/nastran.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <unordered_map>

#include "fe_text.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

using fe_text::parse_integer;
using fe_text::parse_real;
using fe_text::strip;
using fe_text::upper;

constexpr int max_include_depth = 16;

// NASTRAN position k (0-based) of VTK mid-side node k, after the corners.
constexpr std::array<std::size_t, 12> hexa20_vtk_from_nastran = {8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15};
constexpr std::array<std::size_t, 9> wedge15_vtk_from_nastran = {6, 7, 8, 12, 13, 14, 9, 10, 11};

struct Card {
  std::string name;                 // upper case, without '*'
  std::vector<std::string> fields;  // data fields 2..9 of each card, blanks kept
  std::string text;                 // the lines, for FeMesh::extras
  std::size_t line = 0;
  std::string file;
};

// Tabs expanded to the next multiple of 8 columns.
std::string expand_tabs(std::string_view line) {
  std::string out;
  for (const char c : line) {
    if (c == '\t') {
      do out += ' ';
      while (out.size() % 8 != 0);
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

std::string column(const std::string& line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return {};
  return std::string(strip(std::string_view(line).substr(start, width)));
}

// The data fields of one line of a card (its first field, the name or the
// continuation marker, dropped).
std::vector<std::string> line_fields(const std::string& line) {
  std::vector<std::string> fields;
  if (line.find(',') != std::string::npos) {  // free field
    std::size_t start = 0;
    std::vector<std::string> all;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      all.emplace_back(strip(std::string_view(line).substr(start, comma == std::string::npos ? comma : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const bool large = !all.empty() && !all[0].empty() && (all[0].back() == '*' || all[0].front() == '*');
    const std::size_t data = large ? 4 : 8;
    for (std::size_t i = 1; i < all.size() && i <= data; ++i) fields.push_back(all[i]);
    fields.resize(data);
    return fields;
  }
  const std::string first = column(line, 0, 8);
  const bool large = !first.empty() && (first.back() == '*' || first.front() == '*');
  if (large) {
    for (std::size_t k = 0; k < 4; ++k) fields.push_back(column(line, 8 + 16 * k, 16));
  } else {
    for (std::size_t k = 0; k < 8; ++k) fields.push_back(column(line, 8 + 8 * k, 8));
  }
  return fields;
}

bool is_continuation(const std::string& line) {
  return !line.empty() && (line[0] == '+' || line[0] == '*' || line[0] == ',' || line[0] == ' ');
}

class NastranReader {
 public:
  explicit NastranReader(const std::filesystem::path& path) : builder_(path.string()) {}

  FeMesh read(const std::filesystem::path& path) {
    read_file_cards(path, 0);
    flush();
    resolve_properties();
    return builder_.finish();
  }

 private:
  void read_file_cards(const std::filesystem::path& path, int depth) {
    const std::string name = path.string();
    const std::string key = path.lexically_normal().string();
    if (std::find(open_files_.begin(), open_files_.end(), key) != open_files_.end()) {
      throw ParseError(including_file_, including_line_, "INCLUDE '" + name + "' includes itself: expected no cycle");
    }
    if (depth > max_include_depth) {
      throw ParseError(including_file_, including_line_,
                       "INCLUDE nested more than " + std::to_string(max_include_depth) + " deep");
    }
    open_files_.push_back(key);
    const std::string text = read_file(path);
    // A deck with BEGIN BULK has executive and case control before it.
    bool in_bulk = depth > 0 || !has_begin_bulk(text);
    LineScanner lines(text);
    std::string_view raw;
    while (lines.next(raw)) {
      const std::string line = expand_tabs(raw);
      if (!in_bulk) {
        header_ += line + '\n';
        const std::string statement = upper(strip(line));
        if (statement.rfind("TITLE", 0) == 0 && statement.find('=') != std::string::npos) {
          builder_.mesh().title = std::string(strip(std::string_view(line).substr(line.find('=') + 1)));
        }
        if (statement.rfind("BEGIN", 0) == 0 && statement.find("BULK") != std::string::npos) {
          in_bulk = true;
          builder_.mesh().extras.push_back({"nastran", header_});
          header_.clear();
        }
        continue;
      }
      if (strip(line).empty() || line[0] == '$') continue;
      if (fe_text::starts_with_word(line, "ENDDATA")) {
        flush();
        break;
      }
      if (fe_text::starts_with_word(line, "INCLUDE")) {
        flush();
        const std::size_t open = line.find('\'');
        const std::size_t close = open == std::string::npos ? open : line.find('\'', open + 1);
        if (close == std::string::npos) {
          throw ParseError(name, lines.line_number(), "INCLUDE: expected a file name in single quotes");
        }
        const std::filesystem::path included = path.parent_path() / line.substr(open + 1, close - open - 1);
        including_file_ = name;
        including_line_ = lines.line_number();
        if (!is_input_file(included)) {
          throw ParseError(name, lines.line_number(), "INCLUDE: " + included.string() + " is no readable file");
        }
        read_file_cards(included, depth + 1);
        continue;
      }
      if (is_continuation(line)) {
        if (card_.name.empty()) {
          throw ParseError(name, lines.line_number(), "a continuation card with no card before it");
        }
      } else {
        flush();
        card_.name = upper(strip(line.substr(0, std::min(line.find(','), std::min<std::size_t>(line.size(), 8)))));
        if (!card_.name.empty() && card_.name.back() == '*') card_.name.pop_back();
        card_.line = lines.line_number();
        card_.file = name;
      }
      std::vector<std::string> fields = line_fields(line);
      card_.fields.insert(card_.fields.end(), fields.begin(), fields.end());
      card_.text += line + '\n';
    }
    open_files_.pop_back();
  }

  static bool has_begin_bulk(const std::string& text) {
    LineScanner lines(text);
    std::string_view line;
    while (lines.next(line)) {
      const std::string statement = upper(strip(line));
      if (statement.rfind("BEGIN", 0) == 0 && statement.find("BULK") != std::string::npos) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(card_.file, card_.line, card_.name + ": " + what); }

  std::int64_t integer(std::size_t k, const char* what, bool required = true) const {
    const std::string field = k < card_.fields.size() ? card_.fields[k] : std::string();
    if (field.empty()) {
      if (required) fail(std::string("field ") + std::to_string(k + 2) + " (" + what + ") is blank, expected an integer");
      return 0;
    }
    const std::optional<std::int64_t> value = parse_integer(field);
    if (!value) fail(std::string("field ") + std::to_string(k + 2) + " (" + what + ") is '" + field + "', expected an integer");
    return *value;
  }

  std::optional<double> real(std::size_t k, const char* what) const {
    const std::string field = k < card_.fields.size() ? card_.fields[k] : std::string();
    if (field.empty()) return std::nullopt;
    const std::optional<double> value = parse_real(field);
    if (!value) fail(std::string("field ") + std::to_string(k + 2) + " (" + what + ") is '" + field + "', expected a real");
    return value;
  }

  // The card in card_, interpreted or kept.
  void flush() {
    if (card_.name.empty()) return;
    const std::string& n = card_.name;
    if (n == "GRID") {
      const std::int64_t id = integer(0, "ID");
      if (integer(1, "CP", false) != 0) fail("CP is not 0: expected coordinates in the basic frame");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = real(static_cast<std::size_t>(2 + k), "X").value_or(0.0);
      if (integer(5, "CD", false) != 0) fail("CD is not 0: expected displacements in the basic frame");
      builder_.add_node(id, p, card_.line);
    } else if (n == "CHEXA" || n == "CPENTA" || n == "CTETRA" || n == "CPYRAM") {
      add_solid();
    } else if (n == "PSOLID") {
      const std::int64_t pid = integer(0, "PID");
      psolids_[pid] = {integer(1, "MID"), card_.text};
    } else if (n == "MAT1") {
      const std::int64_t mid = integer(0, "MID");
      std::optional<double> e = real(1, "E");
      const std::optional<double> g = real(2, "G");
      std::optional<double> nu = real(3, "NU");
      if (!e && g && nu) e = 2 * *g * (1 + *nu);  // the MAT1 remarks: E = 2 (1 + NU) G
      if (!nu && e && g) nu = *e / (2 * *g) - 1;
      if (!e) fail("E and G are blank: expected Young's modulus");
      FeMaterial& material = builder_.material(mid, card_.line);
      material.youngs_modulus = *e;
      material.poisson_ratio = nu.value_or(0.0);
      material.density = real(4, "RHO");
    } else {
      builder_.mesh().extras.push_back({"nastran", card_.text});
    }
    card_ = Card{};
  }

  void add_solid() {
    const std::string& n = card_.name;
    const std::int64_t eid = integer(0, "EID");
    const std::int64_t pid = integer(1, "PID");
    std::vector<std::int64_t> nodes;
    std::size_t last = 0;  // the number of node fields up to the last one given
    for (std::size_t k = 2; k < card_.fields.size(); ++k) {
      nodes.push_back(integer(k, "G", false));
      if (nodes.back() != 0) last = nodes.size();
    }
    nodes.resize(last);
    ElementType type;
    std::size_t linear = 0;
    std::size_t quadratic = 0;
    if (n == "CHEXA") {
      linear = 8, quadratic = 20;
    } else if (n == "CPENTA") {
      linear = 6, quadratic = 15;
    } else if (n == "CTETRA") {
      linear = 4, quadratic = 10;
    } else {
      linear = 5, quadratic = 13;
    }
    if (last == linear) {
      type = n == "CHEXA" ? ElementType::hexa8 : n == "CPENTA" ? ElementType::wedge6 : n == "CTETRA" ? ElementType::tetra4 : ElementType::pyramid5;
    } else if (last > linear && last <= quadratic) {
      type = n == "CHEXA" ? ElementType::hexa20 : n == "CPENTA" ? ElementType::wedge15 : n == "CTETRA" ? ElementType::tetra10 : ElementType::pyramid13;
      nodes.resize(quadratic);  // blank mid-side nodes: missing
    } else {
      fail(std::to_string(last) + " nodes, expected " + std::to_string(linear) + " or " + std::to_string(quadratic));
    }
    for (std::size_t k = 0; k < linear; ++k) {
      if (nodes[k] == 0) fail("corner node " + std::to_string(k + 1) + " is blank");
    }
    if (type == ElementType::hexa20 || type == ElementType::wedge15) {
      std::vector<std::int64_t> vtk(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(linear));
      const std::size_t* order = type == ElementType::hexa20 ? hexa20_vtk_from_nastran.data() : wedge15_vtk_from_nastran.data();
      for (std::size_t k = 0; k < quadratic - linear; ++k) vtk.push_back(nodes[order[k]]);
      nodes = std::move(vtk);
    }
    builder_.add_element(eid, type, std::move(nodes), 0, pid, card_.line);
  }

  // Elements take the MAT1 of their PSOLID; a PSOLID whose material is no
  // MAT1 (MAT9, MATT1, ... kept as extras) stays a card of its own.
  void resolve_properties() {
    FeMesh& mesh = builder_.mesh();
    std::unordered_map<std::int64_t, bool> mat1;
    for (const FeMaterial& m : mesh.materials) mat1[m.id] = true;
    for (const auto& [pid, psolid] : psolids_) {
      if (!mat1.count(psolid.first)) mesh.extras.push_back({"nastran", psolid.second});
    }
    for (FeElement& element : mesh.elements) {
      const auto it = psolids_.find(element.property);
      if (it != psolids_.end() && mat1.count(it->second.first)) element.material = it->second.first;
    }
  }

  fe_text::FeMeshBuilder builder_;
  Card card_;
  std::string header_;
  std::map<std::int64_t, std::pair<std::int64_t, std::string>> psolids_;  // PID -> MID, card text
  std::vector<std::string> open_files_;
  std::string including_file_;
  std::size_t including_line_ = 0;
};

// ---- writer ------------------------------------------------------------------

// `value` in at most `width` columns: the shortest exact text when it fits,
// else the closer of two roundings: fixed notation with as many decimals as
// fit, without the leading 0 of "0.", and NASTRAN's implicit exponent
// ("1.2345678901+5"); at least 14 significant digits in 16 columns.
std::string real_field(double value, std::size_t width) {
  std::string text;
  fe_text::append_real(text, value);
  if (text.size() <= width) return text;
  std::string best;
  double best_error = std::numeric_limits<double>::infinity();
  const auto consider = [&](std::string candidate) {
    if (candidate.size() > width) return;
    const std::optional<double> back = parse_real(candidate);
    if (!back) return;
    const double error = std::abs(*back - value);
    if (error < best_error) best = std::move(candidate), best_error = error;
  };
  char buffer[400];
  for (int decimals = static_cast<int>(width); decimals >= 0 && best.empty(); --decimals) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string fixed(buffer);
    const std::size_t zero = fixed[0] == '-' ? 1 : 0;
    if (fixed.compare(zero, 2, "0.") == 0) fixed.erase(zero, 1);
    consider(fixed);
  }
  for (int digits = 17; digits >= 1; --digits) {
    std::snprintf(buffer, sizeof buffer, "%.*E", digits - 1, value);
    std::string s(buffer);
    const std::size_t e = s.find('E');
    const int exponent = std::stoi(s.substr(e + 1));
    std::string mantissa = s.substr(0, e);
    if (mantissa.find('.') == std::string::npos) mantissa += '.';
    s = mantissa + (exponent < 0 ? "-" : "+") + std::to_string(exponent < 0 ? -exponent : exponent);
    if (s.size() <= width) {
      consider(s);
      break;
    }
  }
  return best;  // never empty: "1.+300" fits 8 columns
}

// One card, small field (8 columns) or large field (16 columns, name with
// '*'), continued with '+' or '*' cards.
void append_card(std::string& out, const std::string& name, const std::vector<std::string>& fields, bool large) {
  const std::size_t width = large ? 16 : 8;
  const std::size_t per_line = large ? 4 : 8;
  for (const std::string& field : fields) {
    if (field.size() <= width) continue;
    if (large) throw InputError(name + " " + fields[0] + ": an id of more than 16 digits, which no NASTRAN field holds");
    return append_card(out, name, fields, true);  // an id wider than 8 columns
  }
  std::string head = large ? name + '*' : name;
  head.resize(8, ' ');
  out += head;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0 && k % per_line == 0) {
      out += large ? "\n*       " : "\n+       ";
    }
    std::string field = fields[k];
    field.insert(0, width - field.size(), ' ');
    out += field;
  }
  out += '\n';
}

}  // namespace

FeMesh read_nastran(const std::filesystem::path& path) { return NastranReader(path).read(path); }

void write_nastran(const FeMesh& mesh, const std::filesystem::path& path, NastranField field) {
  check_fe_mesh(mesh, path.string());
  const bool large = field == NastranField::large;
  const std::size_t width = large ? 16 : 8;
  // Element PIDs: the elements' properties when each names one material,
  // else the material ids (a BONEMAT mapping gives elements of one PID
  // several materials).
  std::map<std::int64_t, std::int64_t> property_material;
  bool by_property = true;
  for (const FeElement& e : mesh.elements) {
    if (e.property == 0) by_property = false;
    const auto [it, added] = property_material.emplace(e.property, e.material);
    if (!added && it->second != e.material) by_property = false;
  }
  const auto pid = [&](const FeElement& e) {
    if (by_property) return e.property;
    return e.material != 0 ? e.material : (e.property != 0 ? e.property : std::int64_t{1});
  };
  std::map<std::int64_t, std::int64_t> psolids;  // PID -> MID
  for (const FeElement& e : mesh.elements) {
    if (e.material != 0) psolids[pid(e)] = e.material;
  }

  std::string out;
  bool begin_bulk = false;
  for (const FeExtra& extra : mesh.extras) {
    if (extra.format != "nastran") continue;
    const std::string u = upper(extra.text);
    if (u.find("BEGIN BULK") != std::string::npos) begin_bulk = true;
  }
  if (!begin_bulk) out += "BEGIN BULK\n";
  if (!mesh.title.empty() && !begin_bulk) out += "$ " + mesh.title + '\n';
  for (const FeExtra& extra : mesh.extras) {
    if (extra.format == "nastran") out += extra.text;
  }
  for (const FeMaterial& m : mesh.materials) {
    std::vector<std::string> fields = {std::to_string(m.id), real_field(m.youngs_modulus, width), "",
                                       real_field(m.poisson_ratio, width)};
    if (m.density) fields.push_back(real_field(*m.density, width));
    append_card(out, "MAT1", fields, large);
  }
  for (const auto& [p, m] : psolids) append_card(out, "PSOLID", {std::to_string(p), std::to_string(m)}, false);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    append_card(out, "GRID",
                {std::to_string(mesh.node_ids[n]), "", real_field(mesh.nodes[n].x(), width),
                 real_field(mesh.nodes[n].y(), width), real_field(mesh.nodes[n].z(), width)},
                large);
  }
  for (const FeElement& e : mesh.elements) {
    const char* name = nullptr;
    switch (e.type) {
      case ElementType::hexa8:
      case ElementType::hexa20: name = "CHEXA"; break;
      case ElementType::wedge6:
      case ElementType::wedge15: name = "CPENTA"; break;
      case ElementType::tetra4:
      case ElementType::tetra10: name = "CTETRA"; break;
      case ElementType::pyramid5:
      case ElementType::pyramid13: name = "CPYRAM"; break;
      default:
        throw InputError(path.string() + ": element " + std::to_string(e.id) + " is a " +
                         std::string(element_type_name(e.type)) + ": the NASTRAN writer has cards for the solids only");
    }
    std::vector<std::int64_t> ids;
    for (std::size_t k = 0; k < e.nodes.size(); ++k) ids.push_back(fe_text::node_id(mesh, e, k));
    if (e.type == ElementType::hexa20 || e.type == ElementType::wedge15) {
      const std::size_t corners = corner_count(e.type);
      const std::size_t* order = e.type == ElementType::hexa20 ? hexa20_vtk_from_nastran.data() : wedge15_vtk_from_nastran.data();
      std::vector<std::int64_t> nastran = ids;
      for (std::size_t k = 0; k < ids.size() - corners; ++k) nastran[order[k]] = ids[corners + k];
      ids = std::move(nastran);
    }
    std::vector<std::string> fields = {std::to_string(e.id), std::to_string(pid(e))};
    for (const std::int64_t id : ids) fields.push_back(id == 0 ? std::string() : std::to_string(id));
    append_card(out, name, fields, false);
  }
  out += "ENDDATA\n";
  AtomicOutput file(path);
  file.write(out);
  file.commit();
}

}  // namespace vakhum
