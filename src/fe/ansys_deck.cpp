// The ANSYS deck reader shared by read_ansys_apdl and read_ansys_cdb, and
// the ET mapping of their writers.
//
// Sources (docs/fe-formats.md): the ANSYS command reference for N, E, EN,
// EMORE, ET, TYPE, MAT, REAL, MP, MPDATA, NBLOCK, EBLOCK; the layouts as
// the ALBA exporters albaOpExporterAnsysInputFile.cpp and
// albaOpExporterAnsysCDBFile.cpp write them.
//
// NBLOCK,NUMFIELD,SOLID[,NDMAX,NDSEL] is followed by a Fortran format line
// ("(3i8,6e16.9)") and one row per node: NODE, solid-model entity, line
// location, X, Y, Z (trailing zero coordinates may be left out), up to a
// line "N,R5.3,LOC,-1," (or "-1"). EBLOCK,NUM_NODES,SOLID[,NDMAX,NDSEL],
// format "(19i8)", rows: MAT TYPE REAL SECNUM ESYS DEATH SOLIDMODEL SHAPE
// NNODES EXCLUDE ELEMENT, then the nodes, 8 on the first line and the rest
// on the lines below; "-1" ends the block. Both are read by the columns of
// their format line, never split at blanks.
//
// Element shapes (ANSYS element reference): SOLID185/45 and SOLID186/95
// are hexahedra whose degenerate forms repeat nodes: K = L and M = N = O =
// P is a tetrahedron, M = N = O = P a pyramid, K = L and O = P a wedge.
// SOLID187/92 are 10-node tetrahedra, SOLID285 a 4-node tetrahedron.
// Surface elements (SHELL181/281, SURF154, MESH200, PLANE182/183, ...)
// go by their node count: 3 or 4 with K = L a triangle, 4 a
// quadrilateral, 6 or 8 with K = L a 6-node triangle, 8 a quadrilateral.
// For an element number the reader does not know, the node count decides
// as for the solids (4 tetra4, 8 hexa8, 10 tetra10, 20 hexa20, 2 a line).
// A record with fewer nodes than its type (SOLID92 listing 9 of 10) has
// its last mid-side nodes missing.
#include "ansys_deck.h"

#include "vakhum/io/atomic_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "fe_text.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum::ansys {
namespace {

using fe_text::parse_integer;
using fe_text::parse_real;
using fe_text::strip;
using fe_text::upper;

enum class Family { hexa, tetra4, tetra10, hexa20, surface, line, unknown };

Family family(int number) {
  switch (number) {
    case 45: case 185: case 5: case 164: case 70: return Family::hexa;
    case 285: return Family::tetra4;
    case 92: case 187: case 227: return Family::tetra10;
    case 95: case 186: case 90: return Family::hexa20;
    case 42: case 82: case 181: case 281: case 154: case 200: case 63: case 93: case 182: case 183: case 152:
    case 153: case 156: case 41: case 43: case 57: case 77: case 55: case 35:
      return Family::surface;
    case 180: case 188: case 189: case 1: case 3: case 4: case 8: case 14: case 33: case 34: return Family::line;
    default: return Family::unknown;
  }
}

std::vector<std::int64_t> pick(const std::vector<std::int64_t>& ids, std::initializer_list<std::size_t> order) {
  std::vector<std::int64_t> out;
  for (const std::size_t k : order) out.push_back(ids[k]);
  return out;
}

bool same(const std::vector<std::int64_t>& ids, std::initializer_list<std::size_t> slots) {
  for (const std::size_t k : slots) {
    if (ids[k] != ids[*slots.begin()]) return false;
  }
  return true;
}

// The ANSYS hexahedron (8 nodes I..P) or its degenerate forms.
std::pair<ElementType, std::vector<std::int64_t>> hexa8(const std::vector<std::int64_t>& ids) {
  const bool kl = ids[2] == ids[3];
  const bool top = same(ids, {4, 5, 6, 7});
  if (kl && top) return {ElementType::tetra4, pick(ids, {0, 1, 2, 4})};
  if (top) return {ElementType::pyramid5, pick(ids, {0, 1, 2, 3, 4})};
  if (kl && ids[6] == ids[7]) return {ElementType::wedge6, pick(ids, {0, 1, 2, 4, 5, 6})};
  return {ElementType::hexa8, ids};
}

// The ANSYS 20-node hexahedron (I..P, then Q R S T on IJ JK KL LI, U V W X
// on MN NO OP PM, Y Z A B on IM JN KO LP) or its degenerate forms.
std::pair<ElementType, std::vector<std::int64_t>> hexa20(const std::vector<std::int64_t>& ids) {
  const bool kl = ids[2] == ids[3];
  const bool top = same(ids, {4, 5, 6, 7});
  if (kl && top) return {ElementType::tetra10, pick(ids, {0, 1, 2, 4, 8, 9, 11, 16, 17, 18})};
  if (top) return {ElementType::pyramid13, pick(ids, {0, 1, 2, 3, 4, 8, 9, 10, 11, 16, 17, 18, 19})};
  if (kl && ids[6] == ids[7]) {
    return {ElementType::wedge15, pick(ids, {0, 1, 2, 4, 5, 6, 8, 9, 11, 12, 13, 15, 16, 17, 18})};
  }
  return {ElementType::hexa20, ids};
}

std::optional<std::pair<ElementType, std::vector<std::int64_t>>> surface(std::vector<std::int64_t> ids) {
  if (ids.size() == 3) return std::pair{ElementType::tri3, ids};
  if (ids.size() == 4) {
    if (ids[2] == ids[3]) return std::pair{ElementType::tri3, pick(ids, {0, 1, 2})};
    return std::pair{ElementType::quad4, ids};
  }
  if (ids.size() == 6) return std::pair{ElementType::tri6, ids};
  if (ids.size() == 7) ids.resize(8);  // a quadrilateral with its last mid-side node left out
  if (ids.size() == 8) {
    if (ids[2] == ids[3]) return std::pair{ElementType::tri6, pick(ids, {0, 1, 2, 4, 5, 7})};
    return std::pair{ElementType::quad8, ids};
  }
  if (ids.size() == 2) return std::pair{ElementType::line2, ids};
  return std::nullopt;
}

// `ids` as listed (trailing missing nodes already dropped by the caller).
std::optional<std::pair<ElementType, std::vector<std::int64_t>>> classify(int number, std::vector<std::int64_t> ids) {
  const auto padded = [&](std::size_t n) {
    if (ids.size() > n) return false;
    ids.resize(n);
    return true;
  };
  switch (family(number)) {
    case Family::hexa:
      if (ids.size() == 8) return hexa8(ids);
      break;
    case Family::tetra4:
      if (ids.size() == 4) return std::pair{ElementType::tetra4, ids};
      if (ids.size() == 8) return hexa8(ids);
      break;
    case Family::tetra10:
      if (ids.size() >= 4 && padded(10)) return std::pair{ElementType::tetra10, ids};
      break;
    case Family::hexa20:
      if (ids.size() >= 8 && padded(20)) return hexa20(ids);
      break;
    case Family::surface: return surface(ids);
    case Family::line:
      if (ids.size() >= 2) return std::pair{ElementType::line2, pick(ids, {0, 1})};
      break;
    case Family::unknown:
      if (ids.size() == 2) return std::pair{ElementType::line2, ids};
      if (ids.size() == 4) return std::pair{ElementType::tetra4, ids};
      if (ids.size() == 8) return hexa8(ids);
      if (ids.size() == 10) return std::pair{ElementType::tetra10, ids};
      if (ids.size() == 20) return hexa20(ids);
      break;
  }
  return std::nullopt;
}

// A Fortran format line: "(3i8,6e16.9)" -> 3 integer fields of 8 columns,
// 6 real fields of 16.
struct FormatField {
  char kind;  // 'i', 'e' (any real), 'a', 'x'
  std::size_t width;
};

std::optional<std::vector<FormatField>> parse_format(std::string_view line) {
  line = strip(line);
  if (line.size() < 2 || line.front() != '(' || line.back() != ')') return std::nullopt;
  line = line.substr(1, line.size() - 2);
  std::vector<FormatField> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    std::size_t repeat = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') repeat = repeat * 10 + static_cast<std::size_t>(line[i++] - '0');
    if (repeat == 0) repeat = 1;
    if (i >= line.size()) return std::nullopt;
    char kind = static_cast<char>(line[i] | 0x20);
    ++i;
    std::size_t width = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') width = width * 10 + static_cast<std::size_t>(line[i++] - '0');
    while (i < line.size() && line[i] != ',') ++i;  // ".9", "e3"
    ++i;
    if (kind == 'x') std::swap(repeat, width), kind = 'x';
    if (kind == 'd' || kind == 'f' || kind == 'g') kind = 'e';
    if ((kind != 'i' && kind != 'e' && kind != 'a' && kind != 'x') || width == 0 || width > 64 || repeat > 64) {
      return std::nullopt;
    }
    if (kind == 'x') {
      fields.push_back({'x', width * repeat});
      continue;
    }
    for (std::size_t k = 0; k < repeat; ++k) fields.push_back({kind, width});
  }
  if (fields.empty()) return std::nullopt;
  return fields;
}

// The fields of `line` by the columns of `format` (those the line reaches).
std::vector<std::string_view> columns(std::string_view line, const std::vector<FormatField>& format) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (const FormatField& f : format) {
    if (start >= line.size()) break;
    if (f.kind != 'x') out.push_back(line.substr(start, f.width));
    start += f.width;
  }
  return out;
}

struct Pending {
  std::int64_t id = 0;
  std::vector<std::int64_t> nodes;
  int type_number = 0;
  std::int64_t material = 0;
  std::int64_t real = 0;
  std::size_t line = 0;
  std::string text;  // the commands, kept if the element is no shape we know
};

class DeckReader {
 public:
  DeckReader(const std::filesystem::path& path, std::string extras_format, const std::string& text)
      : builder_(path.string()), format_(std::move(extras_format)), lines_(text) {}

  FeMesh read() {
    std::string_view raw;
    while (lines_.next(raw)) {
      line_ = raw;
      if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
      const std::string_view body = strip(line_.substr(0, line_.find('!')));
      if (body.empty()) {
        if (strip(line_).size() > 0) keep(line_);  // a comment line
        continue;
      }
      const std::string word = upper(body.substr(0, std::min(body.find(','), body.size())));
      if (word == "NBLOCK") {
        flush();
        read_nblock();
      } else if (word == "EBLOCK") {
        flush();
        read_eblock();
      } else if (word == "ETBLOCK") {
        flush();
        read_etblock();
      } else {
        // "TYPE, 50  $ MAT, 440  $ REAL, 2": commands separated by '$'
        std::string_view rest = body;
        bool kept = false;
        while (!rest.empty()) {
          const std::size_t dollar = rest.find('$');
          const std::string_view command = strip(rest.substr(0, dollar));
          if (!command.empty() && !interpret(command) && !kept) {
            keep(line_);
            kept = true;
          }
          rest = dollar == std::string_view::npos ? std::string_view() : rest.substr(dollar + 1);
        }
      }
    }
    flush();
    // A MAT with no MP data is no material of the mesh.
    std::set<std::int64_t> defined;
    for (const FeMaterial& m : builder_.mesh().materials) defined.insert(m.id);
    for (FeElement& e : builder_.mesh().elements) {
      if (!defined.count(e.material)) e.material = 0;
    }
    return builder_.finish();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(builder_.file(), lines_.line_number(), what); }

  void keep(std::string_view line) { builder_.mesh().extras.push_back({format_, std::string(line) + '\n'}); }

  static std::vector<std::string_view> split_commas(std::string_view command) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = command.find(',', start);
      fields.push_back(strip(command.substr(start, comma == std::string_view::npos ? comma : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return fields;
  }

  std::int64_t integer(const std::vector<std::string_view>& f, std::size_t k, const char* what) const {
    if (k >= f.size() || f[k].empty()) return 0;
    const auto value = parse_integer(f[k]);
    if (!value) {
      // "1.0" is an integer to ANSYS too
      const auto real = parse_real(f[k]);
      if (real && std::abs(*real) < 9e15 && *real == std::floor(*real)) return static_cast<std::int64_t>(*real);
      fail(upper(f[0]) + ": field " + std::to_string(k + 1) + " (" + what + ") is '" + std::string(f[k]) + "', expected an integer");
    }
    return *value;
  }

  double real(const std::vector<std::string_view>& f, std::size_t k, const char* what) const {
    if (k >= f.size() || f[k].empty()) return 0;
    const auto value = parse_real(f[k]);
    if (!value) fail(upper(f[0]) + ": field " + std::to_string(k + 1) + " (" + what + ") is '" + std::string(f[k]) + "', expected a number");
    return *value;
  }

  // One command; false if it is none the mesh holds (kept verbatim).
  bool interpret(std::string_view command) {
    const std::vector<std::string_view> f = split_commas(command);
    const std::string name = upper(f[0]);
    if (name != "EMORE") flush();
    if (name == "/PREP7" || name == "FINISH" || name == "MPTEMP") return true;  // the writers put them back
    if (name == "/TITLE") {
      builder_.mesh().title = std::string(strip(command.substr(std::min(command.find(',') + 1, command.size()))));
      return true;
    }
    if (name == "N") {
      const auto id = f.size() > 1 ? parse_integer(f[1]) : std::nullopt;
      if (!id) return false;  // "N,UNBL,LOC,-1," outside a block
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = real(f, static_cast<std::size_t>(2 + k), "a coordinate");
      builder_.add_node(*id, p, lines_.line_number());
      return true;
    }
    if (name == "ET") {
      const std::int64_t itype = integer(f, 1, "ITYPE");
      std::string ename = f.size() > 2 ? upper(f[2]) : std::string();
      while (!ename.empty() && (ename.front() < '0' || ename.front() > '9')) ename.erase(0, 1);  // SOLID187 -> 187
      const auto number = parse_integer(ename);
      if (!number) fail("ET: field 3 (Ename) is '" + std::string(f.size() > 2 ? f[2] : "") + "', expected an element number or name");
      element_types_[itype] = static_cast<int>(*number);
      return true;  // the writers number their own ITYPEs (KEYOPTs are not kept)
    }
    if (name == "TYPE") return (type_ = integer(f, 1, "ITYPE")), true;
    if (name == "MAT") return (material_ = integer(f, 1, "MAT")), true;
    if (name == "REAL") return (real_ = integer(f, 1, "NSET")), true;
    if (name == "MP" || name == "MPDATA") {
      // MP,Lab,MAT,C0 | MPDATA,Lab,MAT,STLOC,C1 | CDWRITE's MPDATA,R5.0,1,Lab,MAT,STLOC,C1
      const bool r5 = name == "MPDATA" && f.size() > 1 && fe_text::starts_with_word(f[1], "R5");
      const std::size_t at = r5 ? 3 : 1;
      const std::string label = f.size() > at ? upper(f[at]) : std::string();
      const std::size_t value_at = name == "MP" ? at + 2 : at + 3;
      if (label != "EX" && label != "NUXY" && label != "PRXY" && label != "DENS") return false;
      FeMaterial& m = builder_.material(integer(f, at + 1, "MAT"), lines_.line_number());
      const double value = real(f, value_at, "the value");
      if (label == "EX") m.youngs_modulus = value;
      else if (label == "DENS") m.density = value;
      else m.poisson_ratio = value;
      return true;
    }
    if (name == "E" || name == "EN") {
      pending_ = Pending{};
      std::size_t first = 1;
      if (name == "EN") {
        pending_.id = integer(f, 1, "IEL");
        first = 2;
      } else {
        pending_.id = std::max(builder_.max_element_id(), last_id_) + 1;
      }
      for (std::size_t k = first; k < f.size() && k < first + 8; ++k) pending_.nodes.push_back(integer(f, k, "a node"));
      start_pending(command);
      return true;
    }
    if (name == "EMORE") {
      if (!has_pending_) fail("EMORE with no E or EN before it");
      for (std::size_t k = 1; k < f.size() && k < 9; ++k) pending_.nodes.push_back(integer(f, k, "a node"));
      pending_.text += std::string(command) + '\n';
      return true;
    }
    return false;
  }

  void start_pending(std::string_view command) {
    pending_.line = lines_.line_number();
    pending_.material = material_;
    pending_.real = real_;
    const auto it = element_types_.find(type_);
    pending_.type_number = it == element_types_.end() ? 0 : it->second;
    pending_.text = std::string(command) + '\n';
    has_pending_ = true;
  }

  // The element of E/EN (+ EMORE) in pending_, now that it has all its nodes.
  void flush() {
    if (!has_pending_) return;
    has_pending_ = false;
    add(pending_, [&] { builder_.mesh().extras.push_back({format_, pending_.text}); });
  }

  template <class Keep>
  void add(Pending& p, Keep keep_it) {
    while (!p.nodes.empty() && p.nodes.back() == 0) p.nodes.pop_back();  // trailing blanks and missing nodes
    last_id_ = std::max(last_id_, p.id);
    auto shape = classify(p.type_number, p.nodes);
    if (!shape) {
      keep_it();
      return;
    }
    builder_.add_element(p.id, shape->first, std::move(shape->second), p.material, p.real, p.line);
  }

  std::vector<FormatField> format_line(const char* block) {
    std::string_view line;
    if (!lines_.next(line)) fail(std::string(block) + ": expected its format line, found the end of the file");
    const auto format = parse_format(line);
    if (!format) fail(std::string(block) + ": expected a Fortran format line such as (3i8,6e16.9), found '" + std::string(strip(line)) + "'");
    return *format;
  }

  void read_nblock() {
    const std::vector<FormatField> format = format_line("NBLOCK");
    std::string_view line;
    while (lines_.next(line)) {
      const std::string_view body = strip(line);
      if (body.empty()) continue;
      if (body.front() == 'N' || body.front() == 'n' || body.rfind("-1", 0) == 0) return;  // N,R5.3,LOC,-1,
      const std::vector<std::string_view> f = columns(line, format);
      const auto id = f.empty() ? std::nullopt : parse_integer(f[0]);
      if (!id) fail("NBLOCK: expected a node row (" + std::to_string(format.size()) + " fields by the format line) or N,R5.3,LOC,-1, found '" + std::string(body.substr(0, 40)) + "'");
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      std::size_t coordinate = 0;
      for (std::size_t k = 0; k < f.size() && coordinate < 3; ++k) {
        if (format[k].kind != 'e') continue;
        if (!strip(f[k]).empty()) {
          const auto value = parse_real(f[k]);
          if (!value) fail("NBLOCK: node " + std::to_string(*id) + ": field " + std::to_string(k + 1) + " is '" + std::string(f[k]) + "', expected a coordinate");
          p[static_cast<Eigen::Index>(coordinate)] = *value;
        }
        ++coordinate;
      }
      builder_.add_node(*id, p, lines_.line_number());
    }
    fail("NBLOCK: expected N,R5.3,LOC,-1, found the end of the file");
  }

  void read_eblock() {
    const std::vector<std::string_view> header = split_commas(strip(line_));
    const bool solid = header.size() > 2 && upper(header[2]) == "SOLID";
    const std::size_t header_line = lines_.line_number();
    const std::vector<FormatField> format = format_line("EBLOCK");
    std::string kept = std::string(line_) + '\n';
    std::string_view line;
    const auto integers = [&](std::string_view row) {
      std::vector<std::int64_t> values;
      for (const std::string_view field : columns(row, format)) {
        if (strip(field).empty()) {
          values.push_back(0);
          continue;
        }
        const auto v = parse_integer(field);
        if (!v) fail("EBLOCK: field '" + std::string(field) + "' is not an integer (format line " + std::to_string(header_line + 1) + ")");
        values.push_back(*v);
      }
      return values;
    };
    std::string unknown;  // records of no shape we know, kept as an EBLOCK of their own
    while (lines_.next(line)) {
      const std::string_view body = strip(line);
      if (body.empty()) continue;
      if (body.rfind("-1", 0) == 0) {
        if (!unknown.empty()) builder_.mesh().extras.push_back({format_, kept + unknown + "-1\n"});
        return;
      }
      if (!solid) {  // the non-solid layout: kept whole
        unknown += std::string(line) + '\n';
        continue;
      }
      const std::vector<std::int64_t> v = integers(line);
      if (v.size() < 11) fail("EBLOCK: a record of " + std::to_string(v.size()) + " fields, expected 11 (MAT ... ELEMENT) and the nodes");
      const std::int64_t count = v[8];
      if (count < 1 || count > 64) fail("EBLOCK: NNODES is " + std::to_string(count) + ", expected 1 to 64");
      Pending p;
      p.material = v[0];
      const auto it = element_types_.find(v[1]);
      p.type_number = it == element_types_.end() ? 0 : it->second;
      p.real = v[2];
      p.id = v[10];
      p.line = lines_.line_number();
      std::string record = std::string(line) + '\n';
      p.nodes.assign(v.begin() + 11, v.end());
      while (static_cast<std::int64_t>(p.nodes.size()) < count) {
        if (!lines_.next(line)) fail("EBLOCK: element " + std::to_string(p.id) + ": expected its remaining nodes, found the end of the file");
        const std::vector<std::int64_t> more = integers(line);
        if (more.empty()) fail("EBLOCK: element " + std::to_string(p.id) + ": expected its remaining nodes on this line");
        p.nodes.insert(p.nodes.end(), more.begin(), more.end());
        record += std::string(line) + '\n';
      }
      p.nodes.resize(static_cast<std::size_t>(count));
      add(p, [&] { unknown += record; });
    }
    // The end of the file ends the block too (etblock.cdb of mapdl-archive has no -1).
    if (!unknown.empty()) builder_.mesh().extras.push_back({format_, kept + unknown + "-1\n"});
  }

  void read_etblock() {
    const std::vector<FormatField> format = format_line("ETBLOCK");
    std::string_view line;
    while (lines_.next(line)) {
      const std::string_view body = strip(line);
      if (body.rfind("-1", 0) == 0) return;
      const std::vector<std::string_view> f = columns(line, format);
      const auto itype = f.size() > 1 ? parse_integer(f[0]) : std::nullopt;
      const auto number = f.size() > 1 ? parse_integer(f[1]) : std::nullopt;
      if (!itype || !number) fail("ETBLOCK: expected a row ITYPE ENAME ..., found '" + std::string(body.substr(0, 40)) + "'");
      element_types_[*itype] = static_cast<int>(*number);
    }
    fail("ETBLOCK: expected -1 at its end, found the end of the file");
  }

  fe_text::FeMeshBuilder builder_;
  std::string format_;
  LineScanner lines_;
  std::string_view line_;
  std::map<std::int64_t, int> element_types_;  // ITYPE -> ANSYS element number
  std::int64_t type_ = 1;
  std::int64_t material_ = 1;
  std::int64_t real_ = 1;
  Pending pending_;
  bool has_pending_ = false;
  std::int64_t last_id_ = 0;
};

}  // namespace

FeMesh read_deck(const std::filesystem::path& path, const std::string& extras_format) {
  const std::string text = read_file(path);
  return DeckReader(path, extras_format, text).read();
}

AnsysElement ansys_element(const FeMesh& mesh, const FeElement& element, const std::string& file) {
  std::vector<std::int64_t> n;
  for (std::size_t k = 0; k < element.nodes.size(); ++k) n.push_back(fe_text::node_id(mesh, element, k));
  switch (element.type) {
    case ElementType::line2: return {180, n};
    case ElementType::tri3: return {181, {n[0], n[1], n[2], n[2]}};
    case ElementType::quad4: return {181, n};
    case ElementType::tri6: return {281, {n[0], n[1], n[2], n[2], n[3], n[4], n[2], n[5]}};
    case ElementType::quad8: return {281, n};
    case ElementType::tetra4: return {285, n};
    case ElementType::pyramid5: return {45, {n[0], n[1], n[2], n[3], n[4], n[4], n[4], n[4]}};
    case ElementType::wedge6: return {45, {n[0], n[1], n[2], n[2], n[3], n[4], n[5], n[5]}};
    case ElementType::hexa8: return {45, n};
    case ElementType::tetra10: return {187, n};
    case ElementType::hexa20: return {186, n};
    case ElementType::wedge15:  // K = L = S, O = P = W, A = B (see hexa20() above)
      return {186, {n[0], n[1], n[2], n[2], n[3], n[4], n[5], n[5], n[6], n[7], n[2], n[8], n[9], n[10], n[5], n[11],
                    n[12], n[13], n[14], n[14]}};
    case ElementType::pyramid13:  // M = N = O = P = U = V = W = X
      return {186, {n[0], n[1], n[2], n[3], n[4], n[4], n[4], n[4], n[5], n[6], n[7], n[8], n[4], n[4], n[4], n[4],
                    n[9], n[10], n[11], n[12]}};
    case ElementType::quad9: break;
  }
  throw InputError(file + ": element " + std::to_string(element.id) + " is a " +
                   std::string(element_type_name(element.type)) + ", which has no ANSYS element here");
}

AnsysElements ansys_elements(const FeMesh& mesh, const std::string& file) {
  AnsysElements out;
  for (const FeElement& e : mesh.elements) {
    out.elements.push_back(ansys_element(mesh, e, file));
    out.itypes.emplace(out.elements.back().type_number, 0);
  }
  std::int64_t next = 1;
  for (auto& [number, itype] : out.itypes) itype = next++;
  return out;
}

void write_deck(const FeMesh& mesh, const std::string& extras_format, std::string& text,
                const std::filesystem::path& path) {
  for (const FeExtra& extra : mesh.extras) {
    if (extra.format == extras_format) text += extra.text;
  }
  text += "FINISH\n";
  write_file_atomically(path, text);
}

}  // namespace vakhum::ansys
