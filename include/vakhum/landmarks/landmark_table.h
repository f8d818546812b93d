#pragma once
// Landmark tables of guide chapter VII: Tables 4, 6, 7 and 8 (and the
// missing Table 5). One row per anatomical landmark (AL):
//   N     landmark number (the table's own numbering, kept as read)
//   Name  AL acronym with its side letter: RAS, LME, IS2 (guide "Acr"/"Ac")
//   B     body (segment) number; its meaning depends on the layout:
//           virtual palpation (Tables 6, 7): 1 pelvis, 2 R thigh, 3 R shank,
//             4 R foot, 5 R patella, 6 L thigh, 7 L shank, 8 L foot, 9 L patella
//           manual palpation (Tables 4, 5, 8): 1 pelvis, 2 RTH, 3 RSH, 4 RFO,
//             5 LTH, 6 LSH, 7 LFO
//   S     status, only in the manual layout (§7.3 summary): 1 measured,
//         0 average of the two previous rows, 2 a neighbouring segment's
//         landmark expressed in this segment's frame
//   X Y Z position, mm
// File formats: docs/landmark-tables.md.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The status of a row of a table without an S column.
inline constexpr int no_status = -1;

struct LandmarkRow {
  int number = 0;                                   ///< N, >= 1, unique in its table
  std::string name;                                 ///< acronym with side letter, e.g. "RAS"
  int body = 0;                                     ///< B, >= 1
  int status = no_status;                           ///< S: 0, 1, 2, or no_status
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< X Y Z, mm
};

struct LandmarkTable {
  bool has_status = false;        ///< true when the table has an S column
  std::vector<LandmarkRow> rows;  ///< sorted by N
};

/// True for a row that belongs to a neighbouring segment (§7.3 summary):
/// status 2, or status 0 averaging two status-2 rows (Table 4 rows 34, 45).
/// @param[in] index  row index in table.rows (sorted by N)
bool is_neighbour_row(const LandmarkTable& table, std::size_t index);

/// The row named `name` in body `body`, or nullptr.
///  - neighbour = false: a row of the segment itself (not is_neighbour_row)
///  - neighbour = true:  a status-2 row (e.g. Table 4's RAC in the thigh)
/// In a table without an S column every row is the segment's own.
/// Throws InputError when two rows qualify (an ambiguous table).
const LandmarkRow* find_landmark(const LandmarkTable& table, std::string_view name, int body,
                                 bool neighbour = false);

/// The distinct body numbers of the table, ascending.
std::vector<int> table_bodies(const LandmarkTable& table);

}  // namespace vakhum
