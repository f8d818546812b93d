// The fiducial table (docs/fiducials.md): one reader, one writer.
#include "vakhum/imaging/fiducial_table.h"

#include <array>
#include <set>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

constexpr std::array<std::string_view, 7> column_names = {"n", "x", "y", "z", "radius", "peak_hu", "voxels"};
constexpr std::size_t absent = SIZE_MAX;

}  // namespace

std::vector<Fiducial> parse_fiducial_table(std::string_view text, const std::string& name) {
  std::array<std::size_t, column_names.size()> column;  // field of each known column
  column.fill(absent);
  std::size_t width = 0;
  std::vector<Fiducial> fiducials;
  std::set<std::size_t> numbers;
  LineScanner scanner(text);
  std::string_view line;
  std::vector<std::string_view> fields(column_names.size() + 1);
  while (scanner.next(line)) {
    const std::string_view content = without_comment(line);
    if (content.empty()) continue;
    const std::size_t count = split_fields(content, fields.data(), fields.size());
    const std::size_t at = scanner.line_number();
    if (width == 0) {
      if (count > column_names.size())
        throw ParseError(name, at, "expected a header of at most 7 columns: n x y z radius peak_hu voxels");
      for (std::size_t f = 0; f < count; ++f) {
        std::size_t known = 0;
        while (known < column_names.size() && column_names[known] != fields[f]) ++known;
        if (known == column_names.size()) {
          throw ParseError(name, at,
                           "unknown column '" + std::string(fields[f]) +
                               "': expected the header n x y z radius peak_hu voxels (x, y, z needed)");
        }
        if (column[known] != absent) throw ParseError(name, at, "column '" + std::string(fields[f]) + "' given twice");
        column[known] = f;
      }
      for (const std::size_t needed : {1u, 2u, 3u}) {
        if (column[needed] == absent) {
          throw ParseError(name, at,
                           "the header has no column '" + std::string(column_names[needed]) +
                               "': expected n x y z radius peak_hu voxels (x, y, z needed)");
        }
      }
      width = count;
      continue;
    }
    if (count != width) {
      throw ParseError(name, at,
                       "expected " + std::to_string(width) + " fields as the header, found " + std::to_string(count));
    }
    const auto number = [&](std::size_t c, double fallback) {
      if (column[c] == absent) return fallback;
      double value = 0;
      if (!parse_number(fields[column[c]], value)) {
        throw ParseError(name, at,
                         "column " + std::string(column_names[c]) + ": expected a number, found '" +
                             std::string(fields[column[c]]) + "'");
      }
      return value;
    };
    const auto count_of = [&](std::size_t c, std::size_t fallback) {
      if (column[c] == absent) return fallback;
      std::size_t value = 0;
      if (!parse_count(fields[column[c]], value)) {
        throw ParseError(name, at,
                         "column " + std::string(column_names[c]) + ": expected a whole number, found '" +
                             std::string(fields[column[c]]) + "'");
      }
      return value;
    };
    Fiducial f;
    f.number = count_of(0, fiducials.size() + 1);
    if (f.number == 0) throw ParseError(name, at, "column n: expected a ball number from 1, found 0");
    if (!numbers.insert(f.number).second)
      throw ParseError(name, at, "ball " + std::to_string(f.number) + " given twice");
    f.centre = {number(1, 0), number(2, 0), number(3, 0)};
    f.radius = number(4, 0);
    f.peak_hu = number(5, 0);
    f.voxels = count_of(6, 0);
    fiducials.push_back(f);
  }
  if (width == 0) throw ParseError(name, 0, "no header: expected n x y z radius peak_hu voxels (x, y, z needed)");
  if (fiducials.empty()) throw ParseError(name, 0, "no ball: expected rows under the header");
  return fiducials;
}

std::vector<Fiducial> read_fiducial_table(const std::filesystem::path& path) {
  return parse_fiducial_table(read_file(path), path.string());
}

std::string format_fiducial_table(const std::vector<Fiducial>& fiducials, const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  out += "n\tx\ty\tz\tradius\tpeak_hu\tvoxels\n";
  for (const Fiducial& f : fiducials) {
    out += std::to_string(f.number);
    for (const std::string& field :
         {format_rounded(f.centre.x(), 6), format_rounded(f.centre.y(), 6), format_rounded(f.centre.z(), 6),
          format_rounded(f.radius, 3), format_rounded(f.peak_hu, 1), std::to_string(f.voxels)}) {
      out += '\t';
      out += field;
    }
    out += '\n';
  }
  return out;
}

void write_fiducial_table(const std::vector<Fiducial>& fiducials, const std::filesystem::path& path,
                          const std::string& comment) {
  write_file_atomically(path, format_fiducial_table(fiducials, comment));
}

}  // namespace vakhum
