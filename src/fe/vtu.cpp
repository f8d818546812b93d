// VTK XML UnstructuredGrid (.vtu) reader and writer, for viewing FE models
// in ParaView (guide chapter IV: the material maps).
//
// Source (docs/fe-formats.md): "VTK File Formats", the XML formats: a
// Piece holds Points (one Float DataArray of 3 components), Cells
// (connectivity, offsets, types) and PointData/CellData arrays. A
// DataArray is format="ascii" (numbers separated by blanks) or
// format="binary": base64 of a header (one UInt32 or UInt64, header_type,
// the byte count of the data) followed by the data, in byte_order; VTK
// encodes header and data as two base64 runs, each padded, which decoding
// group by group reads as one. Cell types (vtkCellType.h): 3 line, 5
// triangle, 9 quad, 10 tetra, 12 hexahedron, 13 wedge, 14 pyramid, 22
// quadratic triangle, 23 quadratic quad, 24 quadratic tetra, 25 quadratic
// hexahedron, 26 quadratic wedge, 27 quadratic pyramid, 28 biquadratic quad.
#include "vakhum/fe/vtu.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "fe_text.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/xml_text.h"

namespace vakhum {
namespace {

using fe_text::strip;

constexpr std::array<std::pair<ElementType, int>, 14> vtk_types = {{
    {ElementType::line2, 3},
    {ElementType::tri3, 5},
    {ElementType::quad4, 9},
    {ElementType::tetra4, 10},
    {ElementType::pyramid5, 14},
    {ElementType::wedge6, 13},
    {ElementType::hexa8, 12},
    {ElementType::tri6, 22},
    {ElementType::quad8, 23},
    {ElementType::tetra10, 24},
    {ElementType::pyramid13, 27},
    {ElementType::wedge15, 26},
    {ElementType::hexa20, 25},
    {ElementType::quad9, 28},
}};

struct Array {
  std::vector<double> values;  // integers too: ids above 2^53 are refused
  std::size_t line = 0;
};

class VtuReader {
 public:
  VtuReader(const std::filesystem::path& path, const std::string& text) : file_(path.string()), text_(text) {}

  FeMesh read() {
    if (text_.find("<VTKFile") == std::string::npos) fail(0, "expected a <VTKFile> element");
    const std::string head = tag_at(text_.find("<VTKFile"));
    if (attribute(head, "type") != "UnstructuredGrid") fail(line_of(text_.find("<VTKFile")), "expected <VTKFile type=\"UnstructuredGrid\">");
    if (!attribute(head, "compressor").empty()) fail(line_of(text_.find("<VTKFile")), "compressed data (compressor=) is not read: expected uncompressed arrays");
    big_endian_ = attribute(head, "byte_order") == "BigEndian";
    header_64_ = attribute(head, "header_type") == "UInt64";
    if (text_.find("<AppendedData") != std::string::npos) fail(line_of(text_.find("<AppendedData")), "appended data is not read: expected ascii or inline binary DataArrays");
    // Every DataArray, by the section it lies in.
    std::string section;
    std::size_t at = 0;
    while ((at = text_.find('<', at)) != std::string::npos) {
      const std::size_t end = text_.find('>', at);
      if (end == std::string::npos) fail(line_of(at), "an unclosed tag: expected '>'");
      const std::string tag = text_.substr(at + 1, end - at - 1);
      const std::string name = tag.substr(0, tag.find_first_of(" \t\r\n/>"));
      if (name == "Points" || name == "Cells" || name == "PointData" || name == "CellData" || name == "FieldData") section = name;
      if (name == "/Points" || name == "/Cells" || name == "/PointData" || name == "/CellData" || name == "/FieldData") section.clear();
      if (name == "DataArray") {
        const std::size_t close = text_.find("</DataArray>", end);
        if (close == std::string::npos && tag.back() != '/') fail(line_of(at), "<DataArray> without </DataArray>");
        Array array;
        array.line = line_of(at);
        if (tag.back() != '/') array.values = decode(tag, text_.substr(end + 1, close - end - 1), array.line);
        std::string key = attribute(tag, "Name");
        if (section == "Points") key = "points";
        arrays_[section + "/" + key] = std::move(array);
        at = close == std::string::npos ? end : close + 12;
        continue;
      }
      at = end + 1;
    }
    return build();
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw ParseError(file_, line, what); }

  std::size_t line_of(std::size_t offset) const {
    return 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text_.size())), '\n'));
  }

  std::string tag_at(std::size_t at) const {
    const std::size_t end = text_.find('>', at);
    return end == std::string::npos ? std::string() : text_.substr(at + 1, end - at - 1);
  }

  static std::string attribute(const std::string& tag, const std::string& key) {
    std::size_t at = 0;
    while ((at = tag.find(key + "=", at)) != std::string::npos) {
      if (at > 0 && tag[at - 1] != ' ' && tag[at - 1] != '\t' && tag[at - 1] != '\n' && tag[at - 1] != '\r') {
        ++at;
        continue;
      }
      const std::size_t open = at + key.size() + 1;
      if (open >= tag.size()) return {};
      const char quote = tag[open];
      const std::size_t close = tag.find(quote, open + 1);
      if (close == std::string::npos) return {};
      return tag.substr(open + 1, close - open - 1);
    }
    return {};
  }

  std::vector<double> decode(const std::string& tag, std::string_view content, std::size_t line) const {
    const std::string type = attribute(tag, "type");
    const std::string format = attribute(tag, "format");
    std::vector<double> values;
    if (format == "ascii") {
      std::size_t i = 0;
      while (i < content.size()) {
        while (i < content.size() && (content[i] == ' ' || content[i] == '\n' || content[i] == '\r' || content[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < content.size() && content[j] != ' ' && content[j] != '\n' && content[j] != '\r' && content[j] != '\t') ++j;
        if (j == i) break;
        const std::string_view token = content.substr(i, j - i);
        const auto value = token == "nan" || token == "NaN" ? std::optional(std::numeric_limits<double>::quiet_NaN()) : fe_text::parse_real(token);
        if (!value) fail(line, "DataArray " + attribute(tag, "Name") + ": '" + std::string(token.substr(0, 40)) + "' is not a number");
        values.push_back(*value);
        i = j;
      }
      return values;
    }
    if (format != "binary") fail(line, "DataArray " + attribute(tag, "Name") + ": format=\"" + format + "\", expected ascii or binary");
    const std::vector<unsigned char> bytes = base64(content, line);
    const std::size_t header = header_64_ ? 8 : 4;
    if (bytes.size() < header) fail(line, "binary DataArray shorter than its header");
    std::uint64_t count = 0;
    for (std::size_t k = 0; k < header; ++k) {
      const std::size_t b = big_endian_ ? k : header - 1 - k;
      count = (count << 8) | bytes[b];
    }
    if (count > bytes.size() - header) fail(line, "binary DataArray: the header gives " + std::to_string(count) + " bytes, the data holds " + std::to_string(bytes.size() - header));
    std::size_t size = 0;
    bool real = false, is_signed = true;
    if (type == "Float32") size = 4, real = true;
    else if (type == "Float64") size = 8, real = true;
    else if (type == "Int8") size = 1;
    else if (type == "UInt8") size = 1, is_signed = false;
    else if (type == "Int16") size = 2;
    else if (type == "UInt16") size = 2, is_signed = false;
    else if (type == "Int32") size = 4;
    else if (type == "UInt32") size = 4, is_signed = false;
    else if (type == "Int64") size = 8;
    else if (type == "UInt64") size = 8, is_signed = false;
    else fail(line, "DataArray type=\"" + type + "\" is not a number type");
    if (count % size != 0) fail(line, "binary DataArray: " + std::to_string(count) + " bytes is no whole number of " + type);
    for (std::size_t at = header; at + size <= header + count; at += size) {
      std::uint64_t bits = 0;
      for (std::size_t k = 0; k < size; ++k) {
        const std::size_t b = big_endian_ ? k : size - 1 - k;
        bits = (bits << 8) | bytes[at + b];
      }
      double value;
      if (real) {
        value = size == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits))) : std::bit_cast<double>(bits);
      } else if (is_signed) {
        const unsigned shift = static_cast<unsigned>(64 - 8 * size);
        value = static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
      } else {
        value = static_cast<double>(bits);
      }
      values.push_back(value);
    }
    return values;
  }

  std::vector<unsigned char> base64(std::string_view content, std::size_t line) const {
    std::vector<unsigned char> out;
    int group[4];
    int n = 0;
    for (const char c : content) {
      int v;
      if (c >= 'A' && c <= 'Z') v = c - 'A';
      else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
      else if (c >= '0' && c <= '9') v = c - '0' + 52;
      else if (c == '+') v = 62;
      else if (c == '/') v = 63;
      else if (c == '=') v = -1;
      else if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
      else fail(line, std::string("binary DataArray: '") + c + "' is not a base64 character");
      group[n++] = v;
      if (n < 4) continue;
      n = 0;
      if (group[0] < 0 || group[1] < 0) fail(line, "binary DataArray: misplaced '=' in the base64 text");
      out.push_back(static_cast<unsigned char>((group[0] << 2) | (group[1] >> 4)));
      if (group[2] >= 0) out.push_back(static_cast<unsigned char>(((group[1] & 15) << 4) | (group[2] >> 2)));
      if (group[2] >= 0 && group[3] >= 0) out.push_back(static_cast<unsigned char>(((group[2] & 3) << 6) | group[3]));
    }
    if (n != 0) fail(line, "binary DataArray: base64 text not a multiple of 4 characters");
    return out;
  }

  const Array* find(const std::string& key) const {
    const auto it = arrays_.find(key);
    return it == arrays_.end() ? nullptr : &it->second;
  }

  const Array& need(const std::string& key) const {
    const Array* array = find(key);
    if (!array) fail(0, "expected a DataArray " + key.substr(key.find('/') + 1) + " in <" + key.substr(0, key.find('/')) + ">");
    return *array;
  }

  std::int64_t whole(const Array& array, std::size_t k, const char* what) const {
    const double v = array.values[k];
    if (!(std::abs(v) < 9007199254740992.0) || v != std::floor(v)) fail(array.line, std::string(what) + " " + std::to_string(v) + " is not an integer");
    return static_cast<std::int64_t>(v);
  }

  FeMesh build() {
    fe_text::FeMeshBuilder builder(file_);
    const Array& points = need("Points/points");
    if (points.values.size() % 3 != 0) fail(points.line, "Points: " + std::to_string(points.values.size()) + " values, expected 3 per point");
    const std::size_t n_points = points.values.size() / 3;
    const Array* node_ids = find("PointData/node_id");
    if (node_ids && node_ids->values.size() != n_points) fail(node_ids->line, "node_id: expected one per point");
    for (std::size_t p = 0; p < n_points; ++p) {
      const std::int64_t id = node_ids ? whole(*node_ids, p, "node_id") : static_cast<std::int64_t>(p + 1);
      builder.add_node(id, {points.values[3 * p], points.values[3 * p + 1], points.values[3 * p + 2]}, points.line);
    }
    const Array& connectivity = need("Cells/connectivity");
    const Array& offsets = need("Cells/offsets");
    const Array& types = need("Cells/types");
    if (offsets.values.size() != types.values.size()) fail(offsets.line, "offsets and types differ in length");
    const std::size_t n_cells = types.values.size();
    const auto cell_array = [&](const char* name) {
      const Array* a = find(std::string("CellData/") + name);
      if (a && a->values.size() != n_cells) fail(a->line, std::string(name) + ": expected one per cell");
      return a;
    };
    const Array* element_ids = cell_array("element_id");
    const Array* material = cell_array("material");
    const Array* property = cell_array("property");
    const Array* e_modulus = cell_array("E");
    const Array* nu = cell_array("nu");
    const Array* density = cell_array("density");
    // The material table (FieldData), which holds materials no element uses too.
    if (const Array* ids = find("FieldData/material_id")) {
      const Array& e = need("FieldData/material_E");
      const Array& n = need("FieldData/material_nu");
      const Array& rho = need("FieldData/material_density");
      if (e.values.size() != ids->values.size() || n.values.size() != ids->values.size() || rho.values.size() != ids->values.size()) {
        fail(ids->line, "FieldData material_id, material_E, material_nu and material_density differ in length");
      }
      for (std::size_t m = 0; m < ids->values.size(); ++m) {
        FeMaterial& entry = builder.material(whole(*ids, m, "material_id"), ids->line);
        entry.youngs_modulus = e.values[m];
        entry.poisson_ratio = n.values[m];
        if (std::isfinite(rho.values[m])) entry.density = rho.values[m];
      }
    }
    std::size_t start = 0;
    for (std::size_t c = 0; c < n_cells; ++c) {
      const std::int64_t end = whole(offsets, c, "offset");
      const std::int64_t vtk = whole(types, c, "cell type");
      std::optional<ElementType> type;
      for (const auto& [t, code] : vtk_types) {
        if (code == vtk) type = t;
      }
      if (!type) fail(types.line, "cell " + std::to_string(c + 1) + ": VTK cell type " + std::to_string(vtk) + " is not an FE element type");
      if (end < 0 || static_cast<std::size_t>(end) > connectivity.values.size() || static_cast<std::size_t>(end) < start ||
          static_cast<std::size_t>(end) - start != node_count(*type)) {
        fail(offsets.line, "cell " + std::to_string(c + 1) + ": offset " + std::to_string(end) + " gives no " + std::to_string(node_count(*type)) + " nodes");
      }
      std::vector<std::int64_t> nodes;
      for (std::size_t k = start; k < static_cast<std::size_t>(end); ++k) {
        const std::int64_t index = whole(connectivity, k, "connectivity");
        if (index < 0 || static_cast<std::size_t>(index) >= n_points) fail(connectivity.line, "cell " + std::to_string(c + 1) + ": point " + std::to_string(index) + ", expected 0 to " + std::to_string(n_points - 1));
        nodes.push_back(builder.mesh().node_ids[static_cast<std::size_t>(index)]);
      }
      start = static_cast<std::size_t>(end);
      std::int64_t mid = 0;
      if (material) {
        mid = whole(*material, c, "material");
        if (mid != 0) {
          const bool added = std::none_of(builder.mesh().materials.begin(), builder.mesh().materials.end(), [&](const FeMaterial& m) { return m.id == mid; });
          FeMaterial& m = builder.material(mid, material->line);
          if (added) {
            if (e_modulus) m.youngs_modulus = e_modulus->values[c];
            if (nu) m.poisson_ratio = nu->values[c];
            if (density && std::isfinite(density->values[c])) m.density = density->values[c];
          }
        }
      }
      builder.add_element(element_ids ? whole(*element_ids, c, "element_id") : static_cast<std::int64_t>(c + 1), *type,
                          std::move(nodes), mid, property ? whole(*property, c, "property") : 0, types.line);
    }
    return builder.finish();
  }

  std::string file_;
  const std::string& text_;
  bool big_endian_ = false;
  bool header_64_ = false;
  std::map<std::string, Array> arrays_;
};

template <class Value>
void append_array(std::string& out, const char* type, const char* name, int components, const std::vector<Value>& values) {
  out += std::string("        <DataArray type=\"") + type + "\"";
  if (name) out += std::string(" Name=\"") + name + "\"";
  if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  if (components == 0) out += " NumberOfTuples=\"" + std::to_string(values.size()) + "\"";  // FieldData
  out += " format=\"ascii\">\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_floating_point_v<Value>) {
      if (std::isnan(values[i])) out += "nan";
      else append_shortest(out, values[i]);
    } else {
      out += std::to_string(values[i]);
    }
    out += (i + 1) % 12 == 0 || i + 1 == values.size() ? '\n' : ' ';
  }
  out += "        </DataArray>\n";
}

}  // namespace

FeMesh read_vtu(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return VtuReader(path, text).read();
}

void write_vtu(const FeMesh& mesh, const std::filesystem::path& path) {
  check_fe_mesh(mesh, path.string());
  std::vector<double> points;
  for (const Eigen::Vector3d& p : mesh.nodes) points.insert(points.end(), {p.x(), p.y(), p.z()});
  std::vector<std::int64_t> connectivity, offsets, element_ids, materials, properties;
  std::vector<int> types;
  std::vector<double> e_modulus, nu, density;
  std::map<std::int64_t, const FeMaterial*> by_id;
  for (const FeMaterial& m : mesh.materials) by_id[m.id] = &m;
  for (const FeElement& e : mesh.elements) {
    for (const std::uint32_t node : e.nodes) {
      if (node == FeElement::missing_node) {
        throw InputError(path.string() + ": element " + std::to_string(e.id) + " has a missing mid-side node, which VTK cannot hold");
      }
      connectivity.push_back(node);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    for (const auto& [t, code] : vtk_types) {
      if (t == e.type) types.push_back(code);
    }
    element_ids.push_back(e.id);
    materials.push_back(e.material);
    properties.push_back(e.property);
    const FeMaterial* m = e.material != 0 ? by_id[e.material] : nullptr;
    e_modulus.push_back(m ? m->youngs_modulus : std::numeric_limits<double>::quiet_NaN());
    nu.push_back(m ? m->poisson_ratio : std::numeric_limits<double>::quiet_NaN());
    density.push_back(m && m->density ? *m->density : std::numeric_limits<double>::quiet_NaN());
  }
  std::string out = "<?xml version=\"1.0\"?>\n";
  if (!mesh.title.empty()) out += "<!-- " + xml_escaped(mesh.title) + " -->\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n";
  if (!mesh.materials.empty()) {
    std::vector<std::int64_t> ids;
    std::vector<double> e, n, rho;
    for (const FeMaterial& m : mesh.materials) {
      ids.push_back(m.id);
      e.push_back(m.youngs_modulus);
      n.push_back(m.poisson_ratio);
      rho.push_back(m.density.value_or(std::numeric_limits<double>::quiet_NaN()));
    }
    out += "    <FieldData>\n";
    append_array(out, "Int64", "material_id", 0, ids);
    append_array(out, "Float64", "material_E", 0, e);
    append_array(out, "Float64", "material_nu", 0, n);
    append_array(out, "Float64", "material_density", 0, rho);
    out += "    </FieldData>\n";
  }
  out += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.nodes.size()) + "\" NumberOfCells=\"" +
         std::to_string(mesh.elements.size()) + "\">\n";
  out += "      <PointData>\n";
  append_array(out, "Int64", "node_id", 1, mesh.node_ids);
  out += "      </PointData>\n      <CellData>\n";
  append_array(out, "Int64", "element_id", 1, element_ids);
  append_array(out, "Int64", "property", 1, properties);
  if (!mesh.materials.empty()) {
    append_array(out, "Int64", "material", 1, materials);
    append_array(out, "Float64", "E", 1, e_modulus);
    append_array(out, "Float64", "nu", 1, nu);
    append_array(out, "Float64", "density", 1, density);
  }
  out += "      </CellData>\n      <Points>\n";
  append_array(out, "Float64", nullptr, 3, points);
  out += "      </Points>\n      <Cells>\n";
  append_array(out, "Int64", "connectivity", 1, connectivity);
  append_array(out, "Int64", "offsets", 1, offsets);
  append_array(out, "UInt8", "types", 1, types);
  out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  AtomicOutput file(path);
  file.write(out);
  file.commit();
}

}  // namespace vakhum
