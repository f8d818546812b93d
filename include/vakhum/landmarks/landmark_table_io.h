#pragma once
// Reading and writing landmark tables (docs/landmark-tables.md).
//
// Canonical form (what format_landmark_table writes): tab-separated, a
// header line "N<TAB>Name<TAB>B[<TAB>S]<TAB>X<TAB>Y<TAB>Z", then one row per
// landmark sorted by N, coordinates rounded to 1e-6 mm with trailing zeros
// dropped (so computed values print without rounding noise: 0, not
// -5.99e-16), LF endings. A table with at most 6 decimals round-trips.
//
// The reader also accepts the tables as the guide prints them (Tables 4, 6,
// 7, 8): 2 or 3 groups of columns side by side on a line, the header names
// given once at the start of the first line and possibly followed on that
// line by data groups (Tables 4 and 8), empty cells anywhere (Table 7).

#include <filesystem>
#include <string>
#include <string_view>

#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {

/// Parses a landmark table. `source_name` names the input in errors.
/// The first non-blank line starts with the header: the column names N, B,
/// X, Y, Z, an acronym column (Name, Acr or Ac) and optionally S, in any
/// order, each once; they fix the column order and the group size (6 or 7).
/// Every other non-empty field is data, read group after group, so a line
/// holds any whole number of groups. Rows are returned sorted by N.
/// Throws ParseError ("name:line: what was expected") on: a missing or
/// incomplete header, a line whose fields are not whole groups, a non-integer
/// or non-positive N or B, a status other than 0, 1, 2, a numeric acronym, a
/// non-finite coordinate (NaN, inf), a duplicate N, a table with no rows.
LandmarkTable parse_landmark_table(std::string_view text, const std::string& source_name);

/// Reads and parses a landmark table file.
LandmarkTable read_landmark_table(const std::filesystem::path& path);

/// The canonical text of a table (see above). Rows are written in N order.
/// A canonical table reads and writes back byte for byte.
std::string format_landmark_table(const LandmarkTable& table);

/// Writes format_landmark_table(table) atomically.
void write_landmark_table(const LandmarkTable& table, const std::filesystem::path& path);

}  // namespace vakhum
