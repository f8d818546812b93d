#include "vakhum/kinematics/opensim_storage.h"

#include <cmath>
#include <limits>
#include <optional>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/mapped_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

// The fields of a line, split at runs of tabs and spaces.
std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> fields(split_fields(line, nullptr, 0));
  split_fields(line, fields.data(), fields.size());
  return fields;
}

class StorageParser {
 public:
  StorageParser(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  OpenSimStorage parse() {
    OpenSimStorage result;
    result.in_degrees = false;  // OpenSim takes a file without inDegrees to be in radians
    std::optional<std::size_t> rows, columns;
    std::size_t rows_line = 0, columns_line = 0;
    std::string_view line;
    bool ended = false;
    while (lines_.next(line)) {
      const std::string_view content = trim(line);
      if (content == "endheader") {
        ended = true;
        break;
      }
      const std::size_t equals = content.find('=');
      if (equals == std::string_view::npos) {
        if (lines_.line_number() == 1) result.name = std::string(content);
        continue;  // a comment line (SIMM headers have several)
      }
      const std::string_view key = trim(content.substr(0, equals));
      const std::string_view value = trim(content.substr(equals + 1));
      if (key == "nRows" || key == "nColumns") {
        std::size_t count = 0;
        if (!parse_count(value, count)) fail(lines_.line_number(), std::string(key) + ": expected an integer, found '" + std::string(value) + "'");
        (key == "nRows" ? rows : columns) = count;
        (key == "nRows" ? rows_line : columns_line) = lines_.line_number();
      } else if (key == "inDegrees") {
        if (value != "yes" && value != "no") fail(lines_.line_number(), "inDegrees: expected yes or no, found '" + std::string(value) + "'");
        result.in_degrees = value == "yes";
      }
    }
    if (!ended) fail(lines_.line_number(), "not an OpenSim storage file: no 'endheader' line");

    std::vector<std::string_view> labels;
    while (labels.empty()) {
      if (!lines_.next(line)) fail(lines_.line_number() + 1, "the file ends before the line of column labels");
      labels = fields_of(line);
    }
    if (labels[0] != "time") fail(lines_.line_number(), "expected the first column label 'time', found '" + std::string(labels[0]) + "'");
    for (std::size_t c = 1; c < labels.size(); ++c) result.columns.emplace_back(labels[c]);
    if (columns && *columns != labels.size()) {
      fail(columns_line, "nColumns is " + std::to_string(*columns) + " but the labels line has " +
                             std::to_string(labels.size()) + " columns");
    }

    std::vector<std::string_view> fields;
    while (lines_.next(line)) {
      fields = fields_of(line);
      if (fields.empty()) continue;
      if (fields.size() != labels.size()) {
        fail(lines_.line_number(), "expected " + std::to_string(labels.size()) + " numbers (time and " +
                                       std::to_string(result.columns.size()) + " columns), found " +
                                       std::to_string(fields.size()));
      }
      for (std::size_t c = 0; c < fields.size(); ++c) {
        double value = 0;
        if (c > 0 && (fields[c] == "NaN" || fields[c] == "nan")) {
          value = std::numeric_limits<double>::quiet_NaN();
        } else if (!parse_number(fields[c], value)) {
          fail(lines_.line_number(), std::string(labels[c]) + ": expected a number, found '" + std::string(fields[c]) + "'");
        }
        (c == 0 ? result.time : result.values).push_back(value);
      }
    }
    if (rows && *rows != result.time.size()) {
      fail(rows_line, "nRows is " + std::to_string(*rows) + " but the file has " + std::to_string(result.time.size()) +
                          " rows of data");
    }
    return result;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw ParseError(name_, line, what); }

  LineScanner lines_;
  const std::string& name_;
};

}  // namespace

std::string format_opensim_storage(const OpenSimStorage& storage) {
  if (storage.name.empty() || storage.name.find_first_of("=\r\n") != std::string::npos ||
      trim(storage.name) == "endheader") {
    throw InputError("an OpenSim storage name must be one line, not empty, without '=' and not 'endheader': '" +
                     storage.name + "'");
  }
  for (const std::string& column : storage.columns) {
    if (column.empty() || column.find_first_of(" \t\r\n") != std::string::npos) {
      throw InputError("an OpenSim storage column label must be non-empty, without blanks or line breaks: '" +
                       column + "'");
    }
  }
  const std::size_t rows = storage.row_count();
  const std::size_t columns = storage.columns.size();
  if (storage.values.size() != rows * columns) {
    throw InputError("OpenSim storage values: expected " + std::to_string(rows) + " x " + std::to_string(columns) +
                     " (rows x columns), found " + std::to_string(storage.values.size()));
  }
  std::string text = storage.name + "\nversion=1\nnRows=" + std::to_string(rows) +
                     "\nnColumns=" + std::to_string(columns + 1) + "\ninDegrees=" +
                     (storage.in_degrees ? "yes" : "no") + "\nendheader\ntime";
  for (const std::string& column : storage.columns) text += '\t' + column;
  text += '\n';
  text.reserve(text.size() + rows * (columns + 1) * 12);
  for (std::size_t r = 0; r < rows; ++r) {
    append_fixed(text, storage.time[r], 6);
    for (std::size_t c = 0; c < columns; ++c) {
      text += '\t';
      const double value = storage.value(r, c);
      if (std::isnan(value)) {
        text += "NaN";
      } else if (std::isinf(value)) {
        throw InputError("OpenSim storage: column " + storage.columns[c] + " row " + std::to_string(r + 1) +
                         " is infinite");
      } else {
        append_fixed(text, value, 6);
      }
    }
    text += '\n';
  }
  return text;
}

void write_opensim_storage(const std::filesystem::path& path, const OpenSimStorage& storage) {
  write_file_atomically(path, format_opensim_storage(storage));
}

OpenSimStorage read_opensim_storage(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parse_opensim_storage(file.text(), path.string());
}

OpenSimStorage parse_opensim_storage(std::string_view text, const std::string& file_name) {
  return StorageParser(text, file_name).parse();
}

}  // namespace vakhum
