#pragma once
// OpenSim's storage files, .mot (motion) and .sto (storage): a table of
// numbers over time, the form in which OpenSim reads and writes joint
// angles (inverse kinematics results, coordinates to play back). Layout,
// as OpenSim's documentation gives it (docs/opensim.md, with sources):
//
//   <name>
//   version=1
//   nRows=<data rows>
//   nColumns=<columns, time included>
//   inDegrees=yes
//   endheader
//   time<TAB>hip_flexion_r<TAB>...
//   0.000000<TAB>12.345678<TAB>...
//
// LF line endings; time in s and values with 6 decimals, as the CSV tables.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

struct OpenSimStorage {
  std::string name;                  ///< the first header line (how OpenSim lists the file)
  bool in_degrees = true;            ///< inDegrees=yes / no
  std::vector<std::string> columns;  ///< the labels after "time"
  std::vector<double> time;          ///< s, one per row
  /// time.size() rows of columns.size() values, row by row.
  std::vector<double> values;

  std::size_t row_count() const { return time.size(); }
  double value(std::size_t row, std::size_t column) const { return values[row * columns.size() + column]; }
};

/// The text of the file. InputError (io/parse_error.h) for content the
/// format cannot hold: a name that is empty, holds '=' or a line break or
/// is "endheader"; a column label that is empty or holds a blank or a line
/// break; values whose count is not rows x columns.
std::string format_opensim_storage(const OpenSimStorage& storage);

/// Writes format_opensim_storage(storage) atomically.
void write_opensim_storage(const std::filesystem::path& path, const OpenSimStorage& storage);

/// Reads a .mot or .sto file: the header up to "endheader" (the first line
/// that is not key=value is the name; nRows and nColumns are checked when
/// present, inDegrees read, other keys and lines ignored, as OpenSim
/// does), then the labels line, which must start with "time", then rows of
/// numbers separated by tabs or spaces ("NaN" read as NaN). Throws
/// ParseError with the file and line for a missing endheader or labels
/// line, a row of the wrong length, a cell that is not a number, or a row
/// or column count other than nRows / nColumns.
OpenSimStorage read_opensim_storage(const std::filesystem::path& path);

/// read_opensim_storage on text in memory; `file_name` names it in errors.
OpenSimStorage parse_opensim_storage(std::string_view text, const std::string& file_name);

}  // namespace vakhum
