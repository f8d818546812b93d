// Landmark table writer: the canonical TSV of docs/landmark-tables.md.
#include <algorithm>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/landmarks/landmark_table_io.h"

namespace vakhum {

std::string format_landmark_table(const LandmarkTable& table) {
  std::vector<const LandmarkRow*> rows;
  for (const LandmarkRow& row : table.rows) rows.push_back(&row);
  std::stable_sort(rows.begin(), rows.end(), [](const LandmarkRow* a, const LandmarkRow* b) { return a->number < b->number; });
  std::string out = table.has_status ? "N\tName\tB\tS\tX\tY\tZ\n" : "N\tName\tB\tX\tY\tZ\n";
  for (const LandmarkRow* row : rows) {
    out += std::to_string(row->number);
    out += '\t';
    out += row->name;
    out += '\t';
    out += std::to_string(row->body);
    if (table.has_status) {
      out += '\t';
      out += std::to_string(row->status);
    }
    for (int k = 0; k < 3; ++k) {
      out += '\t';
      out += format_rounded(row->position[k], 6);  // 1 nm: below any palpation precision
    }
    out += '\n';
  }
  return out;
}

void write_landmark_table(const LandmarkTable& table, const std::filesystem::path& path) {
  write_file_atomically(path, format_landmark_table(table));
}

}  // namespace vakhum
