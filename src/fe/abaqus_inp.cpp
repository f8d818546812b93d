// Abaqus input reader and writer (.inp), the mesh format of
// py_bonemat_abaqus (Pegg & Gill, J Biomech 2016;49(13):3116).
//
// Sources (docs/fe-formats.md): the Abaqus Keywords Reference for *NODE,
// *ELEMENT, *ELSET, *SOLID SECTION, *MATERIAL, *ELASTIC, *DENSITY, *PART,
// *ASSEMBLY, *INSTANCE ("first data line: translation; second: a, b, the
// points of the rotation axis, and the angle in degrees"). A keyword line
// begins with '*', a comment with "**"; keywords, parameters and set and
// material names are case-insensitive; a data line that ends with a comma
// continues on the next (elements with more than 15 nodes).
//
// Node order: C3D20 lists nodes 9-12 on the bottom edges, 13-16 on the top
// edges, 17-20 on the vertical edges, C3D15 likewise: VTK's order, kept.
#include "vakhum/fe/abaqus_inp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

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

// The element type of an Abaqus element name: the family prefix and the
// node count after it (C3D10M -> 10 nodes), STRI65 -> tri6.
std::optional<ElementType> element_type(const std::string& name) {
  if (name == "STRI65") return ElementType::tri6;
  if (name == "STRI3") return ElementType::tri3;
  static const char* const solid[] = {"C3D"};
  static const char* const surface[] = {"M3D", "CPS", "CPE", "CAX", "DS", "S"};
  static const char* const line[] = {"T3D", "T2D", "B31", "B21"};
  const auto count = [&](std::size_t at) {
    std::size_t n = 0, i = at;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && n < 1000) n = n * 10 + static_cast<std::size_t>(name[i++] - '0');
    return n;
  };
  for (const char* prefix : solid) {
    if (name.rfind(prefix, 0) != 0) continue;
    switch (count(3)) {
      case 4: return ElementType::tetra4;
      case 5: return ElementType::pyramid5;
      case 6: return ElementType::wedge6;
      case 8: return ElementType::hexa8;
      case 10: return ElementType::tetra10;
      case 13: return ElementType::pyramid13;
      case 15: return ElementType::wedge15;
      case 20: return ElementType::hexa20;
      default: return std::nullopt;
    }
  }
  for (const char* prefix : line) {
    if (name.rfind(prefix, 0) == 0) return ElementType::line2;
  }
  for (const char* prefix : surface) {
    if (name.rfind(prefix, 0) != 0) continue;
    switch (count(std::string_view(prefix).size())) {
      case 3: return ElementType::tri3;
      case 4: return ElementType::quad4;
      case 6: return ElementType::tri6;
      case 8: return ElementType::quad8;
      case 9: return ElementType::quad9;
      default: return std::nullopt;
    }
  }
  return std::nullopt;
}

const char* element_name(ElementType type) {
  switch (type) {
    case ElementType::line2: return "T3D2";
    case ElementType::tri3: return "S3";
    case ElementType::quad4: return "S4";
    case ElementType::tetra4: return "C3D4";
    case ElementType::pyramid5: return "C3D5";
    case ElementType::wedge6: return "C3D6";
    case ElementType::hexa8: return "C3D8";
    case ElementType::tri6: return "STRI65";
    case ElementType::quad8: return "S8R";
    case ElementType::tetra10: return "C3D10";
    case ElementType::pyramid13: return "C3D13";
    case ElementType::wedge15: return "C3D15";
    case ElementType::hexa20: return "C3D20";
    case ElementType::quad9: return "S9R5";
  }
  return "";
}

struct Keyword {
  std::string name;                          // upper case, "SOLID SECTION"
  std::map<std::string, std::string> parameters;  // upper-case key -> value as written
};

Keyword parse_keyword(std::string_view line) {
  Keyword k;
  std::size_t start = 1;
  bool first = true;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::string_view part = strip(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (first) {
      k.name = upper(part);
      first = false;
    } else if (!part.empty()) {
      const std::size_t eq = part.find('=');
      k.parameters[upper(strip(part.substr(0, eq)))] = eq == std::string_view::npos ? std::string() : std::string(strip(part.substr(eq + 1)));
    }
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return k;
}

struct RawElement {
  std::int64_t id;
  ElementType type;
  std::vector<std::int64_t> nodes;
  std::size_t line;
};

// Nodes, elements, sets and sections of one scope: a part, or the flat deck.
struct AbaqusScope {
  std::vector<std::pair<std::int64_t, Eigen::Vector3d>> nodes;
  std::vector<std::size_t> node_lines;
  std::vector<RawElement> elements;
  std::map<std::string, std::vector<std::int64_t>> elsets;  // upper-case name -> element ids
  std::vector<std::pair<std::string, std::string>> sections;  // elset, material (upper case)
};

struct Instance {
  std::string part;  // upper case
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::optional<std::array<double, 7>> rotation;  // a, b, angle in degrees
  std::size_t line = 0;
};

struct MaterialDef {
  std::string name;
  std::optional<double> e, nu, density;
  std::size_t line = 0;
};

class AbaqusReader {
 public:
  AbaqusReader(const std::filesystem::path& path, const std::string& text) : file_(path.string()), lines_(text) {}

  FeMesh read() {
    std::string_view line;
    bool have = lines_.next(line);
    while (have) {
      const std::string_view body = strip(line);
      if (body.empty() || body.rfind("**", 0) == 0) {
        have = lines_.next(line);
        continue;
      }
      if (body.front() != '*') fail("expected a keyword line (*NODE, *ELEMENT, ...), found data '" + std::string(body.substr(0, 40)) + "'");
      const Keyword k = parse_keyword(body);
      keyword_line_ = lines_.line_number();
      const std::string keyword_text(body);
      std::vector<std::vector<std::string_view>> data;
      std::vector<std::size_t> data_lines;
      std::string text = keyword_text + '\n';
      // The data lines up to the next keyword, continued lines joined.
      std::vector<std::string_view> fields;
      while ((have = lines_.next(line))) {
        const std::string_view d = strip(line);
        if (d.rfind("**", 0) == 0) continue;
        if (!d.empty() && d.front() == '*') break;
        text += std::string(line) + '\n';
        if (d.empty()) continue;
        const bool continued = d.back() == ',';
        std::size_t start = 0;
        const std::string_view content = continued ? d.substr(0, d.size() - 1) : d;
        for (;;) {
          const std::size_t comma = content.find(',', start);
          fields.push_back(strip(content.substr(start, comma == std::string_view::npos ? comma : comma - start)));
          if (comma == std::string_view::npos) break;
          start = comma + 1;
        }
        if (fields.size() > 4096) fail("a data line continued beyond 4096 values");
        if (!continued || k.name != "ELEMENT") {
          data.push_back(std::move(fields));
          data_lines.push_back(lines_.line_number());
          fields.clear();
        }
      }
      if (!fields.empty()) {
        data.push_back(std::move(fields));
        data_lines.push_back(lines_.line_number());
      }
      handle(k, data, data_lines, text);
    }
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(file_, lines_.line_number(), what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const { throw ParseError(file_, line, what); }

  AbaqusScope& scope() { return part_.empty() ? top_ : parts_[part_]; }

  double real(std::string_view field, std::size_t line, const char* what) const {
    if (field.empty()) return 0;
    const auto v = parse_real(field);
    if (!v) fail_at(line, std::string("expected ") + what + ", found '" + std::string(field) + "'");
    return *v;
  }

  std::int64_t integer(std::string_view field, std::size_t line, const char* what) const {
    const auto v = parse_integer(field);
    if (!v) fail_at(line, std::string("expected ") + what + ", found '" + std::string(field) + "'");
    return *v;
  }

  void handle(const Keyword& k, const std::vector<std::vector<std::string_view>>& data,
              const std::vector<std::size_t>& lines, const std::string& text) {
    const std::string& n = k.name;
    const auto parameter = [&](const char* key) {
      const auto it = k.parameters.find(key);
      return it == k.parameters.end() ? std::string() : it->second;
    };
    if (n == "HEADING") {
      const std::size_t newline = text.find('\n');
      std::string rest = text.substr(newline + 1);
      if (!rest.empty() && rest.back() == '\n') rest.pop_back();
      title_ = std::string(strip(rest.substr(0, rest.find('\n'))));
    } else if (n == "PART") {
      part_ = upper(parameter("NAME"));
      if (part_.empty()) fail_at(keyword_line_, "*PART: expected name=");
      parts_[part_];
    } else if (n == "END PART") {
      part_.clear();
    } else if (n == "ASSEMBLY" || n == "END ASSEMBLY" || n == "END INSTANCE") {
      // the structure only
    } else if (n == "INSTANCE") {
      Instance instance;
      instance.part = upper(parameter("PART"));
      instance.line = keyword_line_;
      if (instance.part.empty()) fail_at(keyword_line_, "*INSTANCE: expected part=");
      if (!data.empty()) {
        if (data[0].size() < 3) fail_at(lines[0], "*INSTANCE: expected the translation x, y, z");
        for (int c = 0; c < 3; ++c) instance.translation[c] = real(data[0][static_cast<std::size_t>(c)], lines[0], "a translation");
      }
      if (data.size() > 1) {
        if (data[1].size() < 7) fail_at(lines[1], "*INSTANCE: expected the rotation a_x, a_y, a_z, b_x, b_y, b_z, angle");
        std::array<double, 7> r{};
        for (std::size_t c = 0; c < 7; ++c) r[c] = real(data[1][c], lines[1], "a rotation value");
        instance.rotation = r;
      }
      instances_.push_back(instance);
    } else if (n == "NODE") {
      for (std::size_t i = 0; i < data.size(); ++i) {
        const auto& f = data[i];
        if (f.size() < 2) fail_at(lines[i], "*NODE: expected id, x, y, z");
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (std::size_t c = 1; c < f.size() && c < 4; ++c) p[static_cast<Eigen::Index>(c - 1)] = real(f[c], lines[i], "a coordinate");
        scope().nodes.emplace_back(integer(f[0], lines[i], "a node id"), p);
        scope().node_lines.push_back(lines[i]);
      }
    } else if (n == "ELEMENT") {
      const std::string type_name = upper(parameter("TYPE"));
      const std::optional<ElementType> type = element_type(type_name);
      if (!type) fail_at(keyword_line_, "*ELEMENT: type=" + parameter("TYPE") + " is no element type this reader knows (C3D4, C3D8, C3D10, C3D20, S4, ...)");
      const std::string elset = upper(parameter("ELSET"));
      for (std::size_t i = 0; i < data.size(); ++i) {
        const auto& f = data[i];
        if (f.size() != node_count(*type) + 1) {
          fail_at(lines[i], "*ELEMENT, type=" + type_name + ": " + std::to_string(f.size()) + " values, expected the id and " + std::to_string(node_count(*type)) + " nodes");
        }
        RawElement e{integer(f[0], lines[i], "an element id"), *type, {}, lines[i]};
        for (std::size_t c = 1; c < f.size(); ++c) e.nodes.push_back(integer(f[c], lines[i], "a node id"));
        if (!elset.empty()) scope().elsets[elset].push_back(e.id);
        scope().elements.push_back(std::move(e));
      }
    } else if (n == "ELSET") {
      const std::string name = upper(parameter("ELSET"));
      std::vector<std::int64_t>& set = scope().elsets[name];
      const bool generate = k.parameters.count("GENERATE") != 0;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (generate) {
          if (data[i].size() < 2) fail_at(lines[i], "*ELSET, generate: expected first, last[, increment]");
          const std::int64_t first = integer(data[i][0], lines[i], "the first id");
          const std::int64_t last = integer(data[i][1], lines[i], "the last id");
          const std::int64_t step = data[i].size() > 2 ? integer(data[i][2], lines[i], "the increment") : 1;
          if (first < 1 || step <= 0 || last < first || last > 1'000'000'000'000 || (last - first) / step > 100'000'000) fail_at(lines[i], "*ELSET, generate: expected first <= last and an increment above 0");
          for (std::int64_t id = first; id <= last; id += step) set.push_back(id);
          continue;
        }
        for (const std::string_view f : data[i]) {
          if (f.empty()) continue;
          const auto id = parse_integer(f);
          if (id) {
            set.push_back(*id);
          } else {  // a set named in a set
            const auto it = scope().elsets.find(upper(f));
            if (it == scope().elsets.end()) fail_at(lines[i], "*ELSET: '" + std::string(f) + "' is neither an element id nor a set defined before");
            std::vector<std::int64_t> copy = it->second;
            set.insert(set.end(), copy.begin(), copy.end());
          }
        }
      }
    } else if (n == "SOLID SECTION" || n == "SHELL SECTION") {
      scope().sections.emplace_back(upper(parameter("ELSET")), upper(parameter("MATERIAL")));
      if (n == "SHELL SECTION") extras_.push_back({"abaqus", text});  // its thickness is kept this way only
    } else if (n == "MATERIAL") {
      materials_.push_back({parameter("NAME"), {}, {}, {}, keyword_line_});
    } else if (n == "ELASTIC") {
      if (materials_.empty()) fail_at(keyword_line_, "*ELASTIC outside a *MATERIAL");
      if (data.empty() || data[0].size() < 2) fail_at(keyword_line_, "*ELASTIC: expected a data line E, nu");
      const std::string type = upper(parameter("TYPE"));
      if (!type.empty() && type != "ISOTROPIC") fail_at(keyword_line_, "*ELASTIC, type=" + parameter("TYPE") + ": expected isotropic");
      materials_.back().e = real(data[0][0], lines[0], "Young's modulus");
      materials_.back().nu = real(data[0][1], lines[0], "Poisson's ratio");
    } else if (n == "DENSITY") {
      if (materials_.empty()) fail_at(keyword_line_, "*DENSITY outside a *MATERIAL");
      if (data.empty() || data[0].empty()) fail_at(keyword_line_, "*DENSITY: expected a data line");
      materials_.back().density = real(data[0][0], lines[0], "the density");
    } else {
      extras_.push_back({"abaqus", text});
    }
  }

  // Nodes of one scope, moved by an instance's transform.
  void add_scope(const AbaqusScope& s, const Instance* instance, fe_text::FeMeshBuilder& builder,
                 const std::map<std::string, std::int64_t>& material_ids) {
    std::int64_t node_shift = 0, element_shift = 0;
    for (const auto& node : s.nodes) {
      if (builder.has_node(node.first)) node_shift = builder.max_node_id();
    }
    for (const auto& e : s.elements) {
      if (element_ids_.count(e.id)) element_shift = builder.max_element_id();
    }
    constexpr std::int64_t id_limit = std::int64_t{1} << 52;  // room to shift without overflow
    if ((node_shift != 0 || element_shift != 0) && (node_shift >= id_limit || element_shift >= id_limit)) {
      fail_at(instance ? instance->line : 0, "ids above 2^52 in instances whose ids collide: expected smaller ids");
    }
    for (const auto& node : s.nodes) {
      if (node_shift != 0 && (node.first <= 0 || node.first >= id_limit)) fail_at(0, "node id " + std::to_string(node.first) + " cannot be shifted: expected ids from 1 to 2^52");
    }
    for (const auto& e : s.elements) {
      if (element_shift != 0 && (e.id <= 0 || e.id >= id_limit)) fail_at(e.line, "element id " + std::to_string(e.id) + " cannot be shifted: expected ids from 1 to 2^52");
      for (const std::int64_t n : e.nodes) {
        if (node_shift != 0 && (n <= 0 || n >= id_limit)) fail_at(e.line, "node id " + std::to_string(n) + " cannot be shifted: expected ids from 1 to 2^52");
      }
    }
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
    if (instance && instance->rotation) {
      const auto& r = *instance->rotation;
      const Eigen::Vector3d a(r[0], r[1], r[2]), b(r[3], r[4], r[5]);
      if ((b - a).norm() == 0) fail_at(instance->line, "*INSTANCE: the rotation axis points a and b coincide");
      rotation = Eigen::AngleAxisd(r[6] * std::numbers::pi / 180, (b - a).normalized()).toRotationMatrix();
      axis_point = a;
    }
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      Eigen::Vector3d p = s.nodes[i].second;
      if (instance) p = axis_point + rotation * (p + instance->translation - axis_point);  // translate, then rotate
      builder.add_node(s.nodes[i].first + node_shift, p, s.node_lines[i]);
    }
    std::map<std::int64_t, std::int64_t> material_of;
    for (const auto& [elset, material] : s.sections) {
      const auto set = s.elsets.find(elset);
      const auto id = material_ids.find(material);
      if (set == s.elsets.end() || id == material_ids.end()) continue;
      for (const std::int64_t e : set->second) material_of[e] = id->second;
    }
    for (const RawElement& e : s.elements) {
      std::vector<std::int64_t> nodes = e.nodes;
      for (std::int64_t& n : nodes) n += node_shift;
      const auto m = material_of.find(e.id);
      builder.add_element(e.id + element_shift, e.type, std::move(nodes), m == material_of.end() ? 0 : m->second, 0, e.line);
      element_ids_.insert(e.id + element_shift);
    }
  }

  FeMesh build() {
    fe_text::FeMeshBuilder builder(file_);
    // Material ids: MAT_<n> keeps n, the others the free ids from 1 in order.
    std::map<std::string, std::int64_t> material_ids;
    std::set<std::int64_t> taken;
    std::vector<std::int64_t> ids(materials_.size(), 0);
    for (std::size_t i = 0; i < materials_.size(); ++i) {
      const std::string name = upper(materials_[i].name);
      if (name.rfind("MAT_", 0) == 0) {
        const auto n = parse_integer(std::string_view(name).substr(4));
        if (n && *n > 0 && taken.insert(*n).second) ids[i] = *n;
      }
    }
    std::int64_t next = 1;
    for (std::size_t i = 0; i < materials_.size(); ++i) {
      if (ids[i] != 0) continue;
      while (taken.count(next)) ++next;
      ids[i] = next;
      taken.insert(next);
    }
    for (std::size_t i = 0; i < materials_.size(); ++i) {
      const MaterialDef& def = materials_[i];
      if (!material_ids.emplace(upper(def.name), ids[i]).second) fail_at(def.line, "*MATERIAL " + def.name + " is defined twice");
      FeMaterial& m = builder.material(ids[i], def.line);
      m.name = def.name;
      m.youngs_modulus = def.e.value_or(0.0);
      m.poisson_ratio = def.nu.value_or(0.0);
      m.density = def.density;
    }
    add_scope(top_, nullptr, builder, material_ids);
    if (!instances_.empty()) {
      for (const Instance& instance : instances_) {
        const auto part = parts_.find(instance.part);
        if (part == parts_.end()) fail_at(instance.line, "*INSTANCE: part " + instance.part + " is not defined");
        add_scope(part->second, &instance, builder, material_ids);
      }
    } else {
      for (const auto& [name, part] : parts_) add_scope(part, nullptr, builder, material_ids);
    }
    builder.mesh().title = title_;
    builder.mesh().extras = extras_;
    return builder.finish();
  }

  std::string file_;
  LineScanner lines_;
  std::size_t keyword_line_ = 0;
  std::string title_;
  std::string part_;
  AbaqusScope top_;
  std::map<std::string, AbaqusScope> parts_;
  std::vector<Instance> instances_;
  std::vector<MaterialDef> materials_;
  std::vector<FeExtra> extras_;
  std::set<std::int64_t> element_ids_;
};

std::string material_name(const FeMaterial& m) { return m.name.empty() ? "MAT_" + std::to_string(m.id) : m.name; }

}  // namespace

FeMesh read_abaqus_inp(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return AbaqusReader(path, text).read();
}

void write_abaqus_inp(const FeMesh& mesh, const std::filesystem::path& path) {
  check_fe_mesh(mesh, path.string());
  std::string out = "*Heading\n" + (mesh.title.empty() ? std::string("vakhum") : mesh.title) + "\n";
  out += "*Part, name=PART-1\n*Node\n";
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    out += std::to_string(mesh.node_ids[n]);
    for (int k = 0; k < 3; ++k) {
      out += ", ";
      fe_text::append_real(out, mesh.nodes[n][k]);
    }
    out += '\n';
  }
  // One *Element block per run of one type, so that the file keeps the order.
  std::optional<ElementType> type;
  for (const FeElement& e : mesh.elements) {
    if (e.type == ElementType::pyramid13) {
      throw InputError(path.string() + ": element " + std::to_string(e.id) + " is a pyramid13, which Abaqus has no element for");
    }
    if (type != e.type) {
      out += std::string("*Element, type=") + element_name(e.type) + '\n';
      type = e.type;
    }
    out += std::to_string(e.id);
    for (std::size_t k = 0; k < e.nodes.size(); ++k) {
      if (e.nodes[k] == FeElement::missing_node) {
        throw InputError(path.string() + ": element " + std::to_string(e.id) + " has a missing mid-side node, which Abaqus cannot hold");
      }
      out += (k == 15 ? ",\n" : ", ") + std::to_string(mesh.node_ids[e.nodes[k]]);  // 16 values a line at most
    }
    out += '\n';
  }
  std::map<std::int64_t, std::vector<std::int64_t>> elements_of;  // material -> element ids
  for (const FeElement& e : mesh.elements) {
    if (e.material != 0) elements_of[e.material].push_back(e.id);
  }
  for (const FeMaterial& m : mesh.materials) {
    const std::vector<std::int64_t>& ids = elements_of[m.id];
    if (ids.empty()) continue;
    out += "*Elset, elset=SET_" + material_name(m) + '\n';
    for (std::size_t i = 0; i < ids.size(); ++i) out += std::to_string(ids[i]) + (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
    out += "*Solid Section, elset=SET_" + material_name(m) + ", material=" + material_name(m) + "\n,\n";
  }
  out += "*End Part\n*Assembly, name=Assembly\n*Instance, name=PART-1-1, part=PART-1\n*End Instance\n*End Assembly\n";
  for (const FeMaterial& m : mesh.materials) {
    out += "*Material, name=" + material_name(m) + '\n';
    if (m.density) {
      out += "*Density\n";
      fe_text::append_real(out, *m.density);
      out += ",\n";
    }
    out += "*Elastic\n";
    fe_text::append_real(out, m.youngs_modulus);
    out += ", ";
    fe_text::append_real(out, m.poisson_ratio);
    out += '\n';
  }
  for (const FeExtra& extra : mesh.extras) {
    if (extra.format == "abaqus") out += extra.text;
  }
  AtomicOutput file(path);
  file.write(out);
  file.commit();
}

}  // namespace vakhum
