// NRRD reader (teem NRRD format specification, version 4) for 3-D scalar
// volumes with attached headers.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "vakhum/io/gzip.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

struct Field {
  std::string value;
  std::size_t line = 0;
};

// "(x,y,z)" -> vector; nullopt if malformed.
std::optional<Eigen::Vector3d> parse_vector(std::string_view text) {
  text = trim(text);
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') return std::nullopt;
  text = text.substr(1, text.size() - 2);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = i < 2 ? text.find(',') : text.size();
    if (comma == std::string_view::npos || !parse_number(trim(text.substr(0, comma)), v[i])) return std::nullopt;
    text = i < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return v;
}

// The tokens of a field split at spaces (space directions: "(..) (..) (..)").
std::vector<std::string_view> tokens(std::string_view text) {
  std::string_view fields[8];
  const std::size_t count = split_fields(text, fields, 8);
  return {fields, fields + std::min<std::size_t>(count, 8)};
}

}  // namespace

Volume read_nrrd(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string bytes = read_file(path);
  if (bytes.rfind("NRRD000", 0) != 0) throw ParseError(name, 1, "not a NRRD file: expected 'NRRD000x' magic");
  std::size_t blank = bytes.find("\n\n");
  std::size_t data_start = blank == std::string::npos ? blank : blank + 2;
  const std::size_t crlf = bytes.find("\r\n\r\n");
  if (crlf != std::string::npos && crlf < blank) data_start = crlf + 4, blank = crlf;
  if (blank == std::string::npos) throw ParseError(name, 0, "header does not end with a blank line before the data");

  // 1. Header fields.
  std::map<std::string, Field> fields;
  LineScanner scanner(std::string_view(bytes).substr(0, blank + 1));
  std::string_view line;
  scanner.next(line);  // magic
  while (scanner.next(line)) {
    if (line.empty() || line.front() == '#') continue;
    const std::size_t colon = line.find(": ");
    if (line.find(":=") != std::string_view::npos && (colon == std::string_view::npos || line.find(":=") < colon)) {
      continue;  // key/value pair, not a field
    }
    if (colon == std::string_view::npos) {
      throw ParseError(name, scanner.line_number(), "expected 'field: value', found '" + std::string(line) + "'");
    }
    fields[std::string(line.substr(0, colon))] = {std::string(trim(line.substr(colon + 2))), scanner.line_number()};
  }
  const auto field = [&](const char* key) -> const Field& {
    const auto it = fields.find(key);
    if (it == fields.end()) throw ParseError(name, 0, std::string("header has no '") + key + "' field");
    return it->second;
  };
  if (fields.contains("data file") || fields.contains("datafile")) {
    throw ParseError(name, fields.contains("data file") ? fields["data file"].line : fields["datafile"].line,
                     "detached data files are not supported");
  }
  const Field& type = field("type");
  static const char* const shorts[] = {"short", "short int", "signed short", "signed short int", "int16", "int16_t"};
  if (std::find(std::begin(shorts), std::end(shorts), type.value) == std::end(shorts)) {
    throw ParseError(name, type.line, "type '" + type.value + "' is not supported: expected short (int16)");
  }
  const Field& dimension = field("dimension");
  if (dimension.value != "3") throw ParseError(name, dimension.line, "dimension must be 3, found " + dimension.value);
  const Field& sizes = field("sizes");
  const auto size_tokens = tokens(sizes.value);
  std::size_t size[3] = {0, 0, 0};
  if (size_tokens.size() != 3 || !parse_count(size_tokens[0], size[0]) || !parse_count(size_tokens[1], size[1]) ||
      !parse_count(size_tokens[2], size[2]) || size[0] == 0 || size[1] == 0 || size[2] == 0) {
    throw ParseError(name, sizes.line, "sizes: expected 3 positive integers, found '" + sizes.value + "'");
  }
  const std::string encoding = fields.contains("encoding") ? fields["encoding"].value : "raw";
  const std::string endian = fields.contains("endian") ? fields["endian"].value : "little";
  if (encoding != "raw" && encoding != "gzip" && encoding != "gz") {
    throw ParseError(name, fields["encoding"].line, "encoding '" + encoding + "' is not supported: expected raw or gzip");
  }
  if (endian != "little" && endian != "big") throw ParseError(name, fields["endian"].line, "endian must be little or big");

  // 2. Geometry: LPS, or RAS converted to LPS.
  Volume volume;
  volume.columns = size[0];
  volume.rows = size[1];
  volume.slices = size[2];
  Eigen::Vector3d spacing(1, 1, 1);
  Eigen::Vector3d flip(1, 1, 1);
  if (fields.contains("space")) {
    const Field& space = fields["space"];
    if (space.value == "right-anterior-superior" || space.value == "RAS") {
      flip = Eigen::Vector3d(-1, -1, 1);
    } else if (space.value != "left-posterior-superior" && space.value != "LPS") {
      throw ParseError(name, space.line, "space '" + space.value + "' is not supported: expected left-posterior-superior "
                                         "or right-anterior-superior");
    }
    const Field& directions = field("space directions");
    const auto vectors = tokens(directions.value);
    if (vectors.size() != 3) throw ParseError(name, directions.line, "space directions: expected 3 vectors");
    for (int i = 0; i < 3; ++i) {
      const auto v = parse_vector(vectors[i]);
      if (!v || !(v->norm() > 0)) {
        throw ParseError(name, directions.line, "space directions: '" + std::string(vectors[i]) + "' is not a non-zero (x,y,z)");
      }
      spacing[i] = v->norm();
      volume.direction.col(i) = v->normalized().cwiseProduct(flip);
    }
    if (fields.contains("space origin")) {
      const auto origin = parse_vector(fields["space origin"].value);
      if (!origin) throw ParseError(name, fields["space origin"].line, "space origin: expected (x,y,z)");
      volume.origin = origin->cwiseProduct(flip);
    }
  } else if (fields.contains("spacings")) {
    const auto values = tokens(fields["spacings"].value);
    if (values.size() != 3 || !parse_number(values[0], spacing[0]) || !parse_number(values[1], spacing[1]) ||
        !parse_number(values[2], spacing[2])) {
      throw ParseError(name, fields["spacings"].line, "spacings: expected 3 numbers");
    }
  }
  volume.column_spacing = spacing[0];
  volume.row_spacing = spacing[1];

  // 3. Sizes, never trusted beyond the file: checked against the data that
  // are there (raw: 2 bytes a voxel; gzip: deflate gives at most 1032 bytes
  // a byte) and against nrrd_max_bytes, before anything is allocated. The
  // product is taken in double (exact to 2^53, no overflow) until it is known
  // to fit.
  const std::string_view stored = std::string_view(bytes).substr(data_start);
  const double voxels = static_cast<double>(size[0]) * static_cast<double>(size[1]) * static_cast<double>(size[2]);
  const double limit = static_cast<double>(stored.size()) * (encoding == "raw" ? 0.5 : 1100.0) + 1e6;
  if (voxels > limit) {
    throw ParseError(name, sizes.line, "sizes " + sizes.value + " need more data than the file's " +
                                           std::to_string(stored.size()) + " bytes after the header");
  }
  if (2 * voxels > static_cast<double>(nrrd_max_bytes)) {
    throw ParseError(name, sizes.line, "sizes " + sizes.value + ": more than the " + std::to_string(nrrd_max_bytes >> 30) +
                                           " GiB of the largest volume read");
  }
  const std::size_t expected = size[0] * size[1] * size[2] * 2;  // at most nrrd_max_bytes: no overflow
  if (encoding == "raw" && stored.size() < expected) {
    throw ParseError(name, 0, "byte " + std::to_string(data_start) + ": data cut short: " + std::to_string(expected) +
                                  " bytes expected, " + std::to_string(stored.size()) + " present");
  }
  volume.slice_offsets.reserve(volume.slices);
  for (std::size_t k = 0; k < volume.slices; ++k) volume.slice_offsets.push_back(static_cast<double>(k) * spacing[2]);
  std::string inflated;
  std::string_view data = stored;
  if (encoding != "raw") {
    inflated = gzip_decompress(stored, expected, name);
    data = inflated;
  }
  if (data.size() < expected) {
    throw ParseError(name, 0, "byte " + std::to_string(data_start) + ": data cut short: " + std::to_string(expected) +
                                  " bytes expected, " + std::to_string(data.size()) + " present");
  }
  volume.voxels.resize(expected / 2);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) {
    volume.voxels[i] = static_cast<std::int16_t>(endian == "little" ? load_le16(p + 2 * i) : load_be16(p + 2 * i));
  }
  try {
    check_volume(volume, name);
  } catch (const std::invalid_argument& e) {
    throw ParseError(name, 0, std::string(e.what()).substr(name.size() + 2));
  }
  return volume;
}

}  // namespace vakhum
