// Stanford PLY (Turk 1994, "The PLY polygon file format").
//
// Read: formats ascii, binary_little_endian and binary_big_endian 1.0; the
// vertex element's x, y, z of any scalar type; the face element's list
// `vertex_indices` (or `vertex_index`) with any integer count and index
// type, polygons triangulated as fans; every other property and element is
// skipped by its declared type. ASCII data is read one element item per
// line (as every writer lays it out); float properties are read as float32.
// Write: binary little-endian (default) or ASCII; x y z as float when every
// coordinate is exactly a float32 (double otherwise), faces as
// `list uchar int vertex_indices`. PLY has no patches: they are not written.
#include <charconv>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/surface/ply.h"

namespace vakhum {
namespace {

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeName {
  std::string_view name;
  Type type;
};
constexpr TypeName type_names[] = {
    {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},     {"uint8", Type::uint8},
    {"short", Type::int16},   {"int16", Type::int16},     {"ushort", Type::uint16},   {"uint16", Type::uint16},
    {"int", Type::int32},     {"int32", Type::int32},     {"uint", Type::uint32},     {"uint32", Type::uint32},
    {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64}, {"float64", Type::float64}};

std::size_t type_size(Type type) {
  switch (type) {
    case Type::int8:
    case Type::uint8: return 1;
    case Type::int16:
    case Type::uint16: return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32: return 4;
    case Type::float64: return 8;
  }
  return 0;
}

bool is_integer(Type type) { return type != Type::float32 && type != Type::float64; }

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::uint8;  // lists only
  Type type = Type::float32;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::size_t line = 0;  // of its header line
  std::vector<Property> properties;
};

enum class Format { ascii, binary_little_endian, binary_big_endian };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;  // first byte after end_header's line
  std::size_t lines = 0;        // header lines, for ASCII data line numbers
};

// ---- header ----------------------------------------------------------------

Header parse_header(std::string_view text, const std::string& name) {
  Header header;
  std::size_t position = 0;
  std::size_t line_number = 0;
  bool have_format = false;
  const auto next_line = [&](std::string_view& line) {
    if (position >= text.size()) return false;
    std::size_t end = text.find('\n', position);
    if (end == std::string_view::npos) end = text.size();
    line = text.substr(position, end - position);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position = end + 1;
    ++line_number;
    return true;
  };
  const auto fail = [&](const std::string& what) -> void { throw ParseError(name, line_number, what); };
  const auto find_type = [&](std::string_view word) {
    for (const auto& t : type_names) {
      if (t.name == word) return t.type;
    }
    fail("unknown property type '" + std::string(word) + "'");
    return Type::uint8;
  };

  std::string_view line;
  if (!next_line(line) || trim(line) != "ply") {
    line_number = 1;
    fail("expected the magic line 'ply'");
  }
  for (;;) {
    if (!next_line(line)) fail("the header has no 'end_header' line");
    std::string_view fields[6];
    const std::size_t n = split_fields(line, fields, 6);
    if (n == 0) continue;
    const std::string_view keyword = fields[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      if (n != 3 || fields[2] != "1.0") fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (fields[1] == "ascii") {
        header.format = Format::ascii;
      } else if (fields[1] == "binary_little_endian") {
        header.format = Format::binary_little_endian;
      } else if (fields[1] == "binary_big_endian") {
        header.format = Format::binary_big_endian;
      } else {
        fail("unknown format '" + std::string(fields[1]) + "': expected ascii, binary_little_endian or binary_big_endian");
      }
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      if (n != 3 || !parse_count(fields[2], element.count)) fail("expected 'element NAME COUNT'");
      element.name = fields[1];
      element.line = line_number;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("a property before any 'element' line");
      Property property;
      if (n == 5 && fields[1] == "list") {
        property.list = true;
        property.count_type = find_type(fields[2]);
        property.type = find_type(fields[3]);
        property.name = fields[4];
        if (!is_integer(property.count_type)) fail("a list count type must be an integer type");
      } else if (n == 3) {
        property.type = find_type(fields[1]);
        property.name = fields[2];
      } else {
        fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      fail("unknown header line '" + std::string(keyword) + "'");
    }
  }
  if (!have_format) fail("the header has no 'format' line");
  header.data_offset = std::min(position, text.size());
  header.lines = line_number;
  return header;
}

// The roles of the properties we read.
struct Layout {
  const Element* vertex = nullptr;
  int xyz[3] = {-1, -1, -1};  // property indices in the vertex element
  const Element* face = nullptr;
  int indices = -1;  // property index in the face element
};

Layout find_layout(const Header& header, const std::string& name) {
  Layout layout;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") layout.vertex = &element;
    if (element.name == "face") layout.face = &element;
  }
  if (layout.vertex == nullptr) throw ParseError(name, 0, "the header declares no 'vertex' element");
  const char* axes[3] = {"x", "y", "z"};
  for (std::size_t p = 0; p < layout.vertex->properties.size(); ++p) {
    const Property& property = layout.vertex->properties[p];
    for (int k = 0; k < 3; ++k) {
      if (property.name == axes[k] && !property.list) layout.xyz[k] = static_cast<int>(p);
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (layout.xyz[k] < 0) {
      throw ParseError(name, layout.vertex->line, std::string("element 'vertex' has no scalar property '") + axes[k] + "'");
    }
  }
  if (layout.vertex->count > std::numeric_limits<std::uint32_t>::max()) {
    throw ParseError(name, layout.vertex->line, "more than 4294967295 vertices");
  }
  if (layout.face != nullptr) {
    for (std::size_t p = 0; p < layout.face->properties.size(); ++p) {
      const Property& property = layout.face->properties[p];
      if (property.list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
        layout.indices = static_cast<int>(p);
      }
    }
    if (layout.indices < 0) {
      throw ParseError(name, layout.face->line, "element 'face' has no list property 'vertex_indices'");
    }
    if (!is_integer(layout.face->properties[layout.indices].type)) {
      throw ParseError(name, layout.face->line, "'vertex_indices' must have an integer index type");
    }
  }
  return layout;
}

// Appends the fan triangles of one polygon, checking its indices.
class FaceSink {
 public:
  FaceSink(TriMesh& mesh, std::size_t vertex_count) : mesh_(mesh), vertex_count_(vertex_count) {}

  /// An error text, or empty when the polygon was added.
  std::string add(const std::vector<std::int64_t>& polygon) {
    if (polygon.size() < 3) return "a face with " + std::to_string(polygon.size()) + " corners (at least 3 expected)";
    for (const std::int64_t index : polygon) {
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count_) {
        return "vertex index " + std::to_string(index) + " is out of range: the file has " +
               std::to_string(vertex_count_) + " vertices";
      }
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      mesh_.triangles.push_back({static_cast<std::uint32_t>(polygon[0]), static_cast<std::uint32_t>(polygon[k]),
                                 static_cast<std::uint32_t>(polygon[k + 1])});
    }
    return {};
  }

 private:
  TriMesh& mesh_;
  std::size_t vertex_count_;
};

// ---- binary data -----------------------------------------------------------

class BinaryReader {
 public:
  BinaryReader(std::string_view data, std::size_t offset, bool big_endian, const std::string& name)
      : data_(reinterpret_cast<const unsigned char*>(data.data())), size_(data.size()), position_(offset),
        big_endian_(big_endian), name_(name) {}

  std::size_t position() const { return position_; }
  std::size_t remaining() const { return size_ - position_; }

  /// One value of `type`; `what` names it in the error at the end of the data.
  double scalar(Type type, const std::string& what) {
    const std::size_t size = type_size(type);
    if (remaining() < size) {
      throw ParseError(name_, 0, "byte " + std::to_string(position_) + ": expected " + what + ", found the end of the file");
    }
    const unsigned char* p = data_ + position_;
    position_ += size;
    switch (type) {
      case Type::int8: return static_cast<std::int8_t>(p[0]);
      case Type::uint8: return p[0];
      case Type::int16: return static_cast<std::int16_t>(big_endian_ ? load_be16(p) : load_le16(p));
      case Type::uint16: return big_endian_ ? load_be16(p) : load_le16(p);
      case Type::int32: return static_cast<std::int32_t>(big_endian_ ? load_be32(p) : load_le32(p));
      case Type::uint32: return big_endian_ ? load_be32(p) : load_le32(p);
      case Type::float32: return std::bit_cast<float>(big_endian_ ? load_be32(p) : load_le32(p));
      case Type::float64: return std::bit_cast<double>(big_endian_ ? load_be64(p) : load_le64(p));
    }
    return 0.0;
  }

  /// Throws unless `bytes` more bytes follow.
  void require(std::size_t bytes, const std::string& what) const {
    if (remaining() < bytes) {
      throw ParseError(name_, 0, "byte " + std::to_string(position_) + ": expected " + what + ", found the end of the file");
    }
  }

  void skip(std::size_t bytes, const std::string& what) {
    require(bytes, what);
    position_ += bytes;
  }

 private:
  const unsigned char* data_;
  std::size_t size_;
  std::size_t position_;
  bool big_endian_;
  const std::string& name_;
};

std::string item_name(const Element& element, std::size_t item, const Property& property) {
  return "element '" + element.name + "' " + std::to_string(item + 1) + " of " + std::to_string(element.count) +
         ", property '" + property.name + "'";
}

void read_binary(std::string_view data, const Header& header, const Layout& layout, TriMesh& mesh, const std::string& name) {
  BinaryReader in(data, header.data_offset, header.format == Format::binary_big_endian, name);
  FaceSink faces(mesh, layout.vertex->count);
  std::vector<std::int64_t> polygon;
  for (const Element& element : header.elements) {
    if (element.properties.empty()) continue;
    std::size_t least = 0;  // bytes per item at least: a list has at least its count
    for (const Property& property : element.properties) least += type_size(property.list ? property.count_type : property.type);
    if (element.count > in.remaining() / least) {
      throw ParseError(name, element.line, "element '" + element.name + "' declares " + std::to_string(element.count) +
                                               " items of at least " + std::to_string(least) + " bytes, but only " +
                                               std::to_string(in.remaining()) + " bytes of data follow the header");
    }
    const bool is_vertex = &element == layout.vertex;
    const bool is_face = &element == layout.face;
    if (is_vertex) mesh.vertices.resize(element.count);
    for (std::size_t item = 0; item < element.count; ++item) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.list) {
          const std::size_t at = in.position();
          const double value = in.scalar(property.type, item_name(element, item, property));
          if (is_vertex) {
            for (int k = 0; k < 3; ++k) {
              if (layout.xyz[k] != static_cast<int>(p)) continue;
              if (!std::isfinite(value)) {
                throw ParseError(name, 0, "byte " + std::to_string(at) + ": vertex " + std::to_string(item + 1) +
                                              ": coordinate " + property.name + " is NaN or infinite");
              }
              mesh.vertices[item][k] = value;
            }
          }
          continue;
        }
        const std::size_t at = in.position();
        const double count = in.scalar(property.count_type, item_name(element, item, property) + " count");
        if (count < 0) {
          throw ParseError(name, 0, "byte " + std::to_string(at) + ": " + item_name(element, item, property) + ": negative list count");
        }
        const auto n = static_cast<std::size_t>(count);  // at most 2^32 - 1: n * 8 cannot overflow
        in.require(n * type_size(property.type), item_name(element, item, property) + " list of " + std::to_string(n));
        if (is_face && static_cast<int>(p) == layout.indices) {
          polygon.resize(n);
          for (std::int64_t& index : polygon) index = static_cast<std::int64_t>(in.scalar(property.type, item_name(element, item, property)));
          const std::string error = faces.add(polygon);
          if (!error.empty()) throw ParseError(name, 0, "byte " + std::to_string(at) + ": face " + std::to_string(item + 1) + ": " + error);
        } else {
          in.skip(n * type_size(property.type), item_name(element, item, property));
        }
      }
    }
  }
}

// ---- ASCII data ------------------------------------------------------------

bool parse_float32(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  float f = 0.0f;
  const auto [end, error] = std::from_chars(first, last, f);
  value = f;
  return first != last && error == std::errc() && end == last && std::isfinite(f);
}

void read_ascii(std::string_view data, const Header& header, const Layout& layout, TriMesh& mesh, const std::string& name) {
  LineScanner lines(data.substr(header.data_offset));
  FaceSink faces(mesh, layout.vertex->count);
  std::vector<std::int64_t> polygon;
  std::vector<std::string_view> fields;
  std::string_view line;
  const auto line_number = [&] { return header.lines + lines.line_number(); };
  for (const Element& element : header.elements) {
    if (element.properties.empty()) continue;
    // At least two bytes per item ("0\n"): the count cannot outgrow the file.
    if (element.count > (data.size() - header.data_offset) / 2 + 1) {
      throw ParseError(name, element.line, "element '" + element.name + "' declares " + std::to_string(element.count) +
                                               " items, more than the data that follows can hold");
    }
    const bool is_vertex = &element == layout.vertex;
    const bool is_face = &element == layout.face;
    if (is_vertex) mesh.vertices.resize(element.count);
    for (std::size_t item = 0; item < element.count; ++item) {
      do {
        if (!lines.next(line)) {
          throw ParseError(name, line_number() + 1, "expected element '" + element.name + "' " + std::to_string(item + 1) +
                                                        " of " + std::to_string(element.count) + ", found the end of the file");
        }
      } while (trim(line).empty());
      fields.resize(64);
      std::size_t n = split_fields(line, fields.data(), fields.size());
      if (n > fields.size()) {
        fields.resize(n);
        n = split_fields(line, fields.data(), fields.size());
      }
      std::size_t f = 0;
      const auto take = [&](const Property& property) {
        if (f == n) throw ParseError(name, line_number(), item_name(element, item, property) + ": expected a value, found the end of the line");
        return fields[f++];
      };
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.list) {
          const std::string_view token = take(property);
          if (!is_vertex) continue;
          for (int k = 0; k < 3; ++k) {
            if (layout.xyz[k] != static_cast<int>(p)) continue;
            double value = 0.0;
            const bool ok = property.type == Type::float32 ? parse_float32(token, value) : parse_number(token, value);
            if (!ok) throw ParseError(name, line_number(), "vertex coordinate '" + std::string(token) + "' is not a finite number");
            mesh.vertices[item][k] = value;
          }
          continue;
        }
        std::size_t count = 0;
        const std::string_view count_token = take(property);
        if (!parse_count(count_token, count)) {
          throw ParseError(name, line_number(), item_name(element, item, property) + ": list count '" + std::string(count_token) + "' is not a non-negative integer");
        }
        if (count > n - f) {
          throw ParseError(name, line_number(), item_name(element, item, property) + ": the list has " + std::to_string(count) +
                                                    " entries, but the line has only " + std::to_string(n - f) + " more values");
        }
        const bool indices = is_face && static_cast<int>(p) == layout.indices;
        polygon.clear();
        for (std::size_t i = 0; i < count; ++i) {
          const std::string_view token = take(property);
          if (!indices) continue;
          std::int64_t index = 0;
          const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), index);
          if (error != std::errc() || end != token.data() + token.size()) {
            throw ParseError(name, line_number(), "face " + std::to_string(item + 1) + ": vertex index '" + std::string(token) + "' is not an integer");
          }
          polygon.push_back(index);
        }
        if (indices) {
          const std::string error = faces.add(polygon);
          if (!error.empty()) throw ParseError(name, line_number(), "face " + std::to_string(item + 1) + ": " + error);
        }
      }
      if (f != n) {
        throw ParseError(name, line_number(), "element '" + element.name + "' " + std::to_string(item + 1) + ": " +
                                                  std::to_string(n - f) + " values more than its properties declare");
      }
    }
  }
}

// ---- writer ----------------------------------------------------------------

bool all_float32(const TriMesh& mesh) {
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      if (static_cast<double>(static_cast<float>(v[k])) != v[k]) return false;
    }
  }
  return true;
}

}  // namespace

TriMesh read_ply(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string text = read_file(path);
  if (text.empty()) throw ParseError(name, 0, "empty file: expected a PLY header");
  const Header header = parse_header(text, name);
  const Layout layout = find_layout(header, name);
  TriMesh mesh;
  if (header.format == Format::ascii) {
    read_ascii(text, header, layout, mesh, name);
  } else {
    read_binary(text, header, layout, mesh, name);
  }
  return mesh;
}

void write_ply(const TriMesh& mesh, const std::filesystem::path& path, PlyEncoding encoding) {
  check_tri_mesh(mesh, path.string());
  const bool ascii = encoding == PlyEncoding::ascii;
  const bool single = all_float32(mesh);
  const std::string type = single ? "float" : "double";
  AtomicOutput out(path);
  std::string text = "ply\nformat " + std::string(ascii ? "ascii" : "binary_little_endian") +
                     " 1.0\ncomment written by vakhum\nelement vertex " + std::to_string(mesh.vertices.size()) +
                     "\nproperty " + type + " x\nproperty " + type + " y\nproperty " + type + " z\nelement face " +
                     std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const auto flush_if_full = [&] {
    if (text.size() >= (std::size_t{1} << 20)) {
      out.write(text);
      text.clear();
    }
  };
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      if (ascii) {
        if (single) {
          append_shortest(text, static_cast<float>(v[k]));
        } else {
          append_shortest(text, v[k]);
        }
        text += k < 2 ? ' ' : '\n';
      } else {
        unsigned char bytes[8];
        if (single) {
          store_le_float(bytes, static_cast<float>(v[k]));
        } else {
          store_le64(bytes, std::bit_cast<std::uint64_t>(v[k]));
        }
        text.append(reinterpret_cast<const char*>(bytes), single ? 4 : 8);
      }
    }
    flush_if_full();
  }
  for (const auto& t : mesh.triangles) {
    if (ascii) {
      text += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
    } else {
      unsigned char bytes[13];
      bytes[0] = 3;
      for (int c = 0; c < 3; ++c) store_le32(bytes + 1 + 4 * c, t[c]);
      text.append(reinterpret_cast<const char*>(bytes), sizeof bytes);
    }
    flush_if_full();
  }
  out.write(text);
  out.commit();
}

}  // namespace vakhum
