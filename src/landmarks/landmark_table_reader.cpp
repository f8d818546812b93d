// Landmark table reader: the canonical TSV and the guide's printed tables
// (Tables 4, 6, 7, 8), see docs/landmark-tables.md.
#include <algorithm>
#include <array>
#include <map>
#include <optional>

#include "vakhum/io/input_file.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/landmarks/landmark_table_io.h"

namespace vakhum {
namespace {

enum class Column { number, name, body, status, x, y, z };

std::optional<Column> header_column(std::string_view token) {
  const std::string lower = ascii_lower(token);
  if (lower == "n") return Column::number;
  if (lower == "name" || lower == "acr" || lower == "ac" || lower == "acronym") return Column::name;
  if (lower == "b") return Column::body;
  if (lower == "s") return Column::status;
  if (lower == "x") return Column::x;
  if (lower == "y") return Column::y;
  if (lower == "z") return Column::z;
  return std::nullopt;
}

std::string_view column_label(Column column) {
  switch (column) {
    case Column::number: return "N";
    case Column::name: return "Name";
    case Column::body: return "B";
    case Column::status: return "S";
    case Column::x: return "X";
    case Column::y: return "Y";
    case Column::z: return "Z";
  }
  return "?";
}

constexpr std::size_t max_fields = 256;

class TableParser {
 public:
  TableParser(std::string_view text, const std::string& name) : scanner_(text), name_(name) {}

  LandmarkTable parse() {
    std::string_view line;
    std::array<std::string_view, max_fields> fields;
    std::size_t count = 0;
    while (scanner_.next(line)) {
      count = split(line, fields);
      if (count > 0) break;
    }
    if (count == 0) throw ParseError(name_, 0, "empty file: expected a header line N Name B [S] X Y Z");
    std::size_t first_data = read_header(fields, count);
    std::map<int, std::size_t> line_of_number;
    table_.has_status = std::find(columns_.begin(), columns_.end(), Column::status) != columns_.end();
    do {
      if (count > max_fields) {
        throw ParseError(name_, scanner_.line_number(),
                         "too many fields (" + std::to_string(count) + "), at most " + std::to_string(max_fields));
      }
      const std::size_t data = count - first_data;
      if (data % columns_.size() != 0) {
        throw ParseError(name_, scanner_.line_number(),
                         "expected whole groups of " + std::to_string(columns_.size()) + " fields (" + header_text() +
                             "), found " + std::to_string(data) + " data fields");
      }
      for (std::size_t g = first_data; g < count; g += columns_.size()) {
        LandmarkRow row = read_row(&fields[g]);
        const auto [it, inserted] = line_of_number.emplace(row.number, scanner_.line_number());
        if (!inserted) {
          throw ParseError(name_, scanner_.line_number(),
                           "duplicate landmark number N=" + std::to_string(row.number) + " (first at line " +
                               std::to_string(it->second) + ")");
        }
        table_.rows.push_back(std::move(row));
      }
      first_data = 0;
    } while (next_line(fields, count));
    if (table_.rows.empty()) throw ParseError(name_, 0, "no landmark rows after the header");
    std::stable_sort(table_.rows.begin(), table_.rows.end(),
                     [](const LandmarkRow& a, const LandmarkRow& b) { return a.number < b.number; });
    return std::move(table_);
  }

 private:
  static std::size_t split(std::string_view line, std::array<std::string_view, max_fields>& fields) {
    return split_fields(line, fields.data(), fields.size());
  }

  bool next_line(std::array<std::string_view, max_fields>& fields, std::size_t& count) {
    std::string_view line;
    while (scanner_.next(line)) {
      count = split(line, fields);
      if (count > 0) return true;  // lines of empty cells only are skipped
    }
    return false;
  }

  // The header group: the leading column names. Returns the index of the
  // first data field on the header line (Tables 4 and 8 print rows 31 and
  // 62 there). A repeated header group (one per printed group) is skipped.
  std::size_t read_header(const std::array<std::string_view, max_fields>& fields, std::size_t count) {
    const std::size_t line = scanner_.line_number();
    const std::size_t stored = std::min(count, max_fields);
    std::size_t i = 0;
    for (; i < stored; ++i) {
      const auto column = header_column(fields[i]);
      if (!column) break;
      if (std::find(columns_.begin(), columns_.end(), *column) != columns_.end()) {
        if (columns_.size() >= 6) break;  // a second header group starts
        throw ParseError(name_, line, "header column '" + std::string(fields[i]) + "' appears twice");
      }
      columns_.push_back(*column);
    }
    for (Column needed : {Column::number, Column::name, Column::body, Column::x, Column::y, Column::z}) {
      if (std::find(columns_.begin(), columns_.end(), needed) == columns_.end()) {
        throw ParseError(name_, line,
                         "expected a header line naming the columns N Name B [S] X Y Z (Name may be Acr or Ac); "
                         "column " + std::string(column_label(needed)) + " is missing");
      }
    }
    // Skip repeated header groups.
    while (i + columns_.size() <= stored) {
      bool same = true;
      for (std::size_t k = 0; k < columns_.size(); ++k) same = same && header_column(fields[i + k]) == columns_[k];
      if (!same) break;
      i += columns_.size();
    }
    return i;
  }

  std::string header_text() const {
    std::string text;
    for (Column column : columns_) text += (text.empty() ? "" : " ") + std::string(column_label(column));
    return text;
  }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(name_, scanner_.line_number(), what); }

  int read_integer(std::string_view token, Column column, int minimum) const {
    std::size_t value = 0;
    if (!parse_count(token, value) || value > 1000000 || static_cast<int>(value) < minimum) {
      fail("column " + std::string(column_label(column)) + ": '" + std::string(token) + "' is not an integer >= " +
           std::to_string(minimum));
    }
    return static_cast<int>(value);
  }

  LandmarkRow read_row(const std::string_view* group) const {
    LandmarkRow row;
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      const std::string_view token = group[k];
      double value = 0.0;
      switch (columns_[k]) {
        case Column::number: row.number = read_integer(token, Column::number, 1); break;
        case Column::body: row.body = read_integer(token, Column::body, 1); break;
        case Column::status:
          row.status = read_integer(token, Column::status, 0);
          if (row.status > 2) fail("column S: status '" + std::string(token) + "' is not 0, 1 or 2 (§7.3 summary)");
          break;
        case Column::name:
          if (parse_number(token, value) || token == "nan" || token == "NaN") {
            fail("column Name: expected a landmark acronym, found the number '" + std::string(token) + "'");
          }
          row.name = std::string(token);
          break;
        case Column::x:
        case Column::y:
        case Column::z:
          if (!parse_number(token, value)) {
            fail("column " + std::string(column_label(columns_[k])) + ": '" + std::string(token) +
                 "' is not a finite number (mm)");
          }
          row.position[columns_[k] == Column::x ? 0 : columns_[k] == Column::y ? 1 : 2] = value;
          break;
      }
    }
    return row;
  }

  LineScanner scanner_;
  const std::string& name_;
  std::vector<Column> columns_;
  LandmarkTable table_;
};

}  // namespace

LandmarkTable parse_landmark_table(std::string_view text, const std::string& source_name) {
  return TableParser(text, source_name).parse();
}

LandmarkTable read_landmark_table(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return parse_landmark_table(text, path.string());
}

}  // namespace vakhum
