#include "vakhum/landmarks/landmark_table.h"

#include <algorithm>

#include "vakhum/io/parse_error.h"

namespace vakhum {

bool is_neighbour_row(const LandmarkTable& table, std::size_t index) {
  if (!table.has_status || index >= table.rows.size()) return false;
  const LandmarkRow& row = table.rows[index];
  if (row.status == 2) return true;
  // §7.3 summary: status 0 is the average of the two previous rows; when
  // those are a neighbour's (status 2), so is their average.
  return row.status == 0 && index >= 2 && table.rows[index - 1].status == 2 && table.rows[index - 2].status == 2;
}

const LandmarkRow* find_landmark(const LandmarkTable& table, std::string_view name, int body, bool neighbour) {
  const LandmarkRow* found = nullptr;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const LandmarkRow& row = table.rows[i];
    if (row.body != body || row.name != name) continue;
    if (table.has_status && (neighbour ? row.status != 2 : is_neighbour_row(table, i))) continue;
    if (found != nullptr) {
      throw InputError("landmark " + std::string(name) + " appears twice in body " + std::to_string(body) +
                       " (rows N=" + std::to_string(found->number) + " and N=" + std::to_string(row.number) + ")");
    }
    found = &row;
  }
  return found;
}

std::vector<int> table_bodies(const LandmarkTable& table) {
  std::vector<int> bodies;
  for (const LandmarkRow& row : table.rows) bodies.push_back(row.body);
  std::sort(bodies.begin(), bodies.end());
  bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
  return bodies;
}

}  // namespace vakhum
