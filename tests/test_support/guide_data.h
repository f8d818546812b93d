#pragma once
// The guide's tables and worked examples as typed into tests/data (see its
// README.md for the source of each file and the ERRATA corrections applied).
// They ship with the repository: the tests that read them run on a clean
// clone, and a missing file is an error, never a skip.
//
// Quantity files (guide_example_*.tsv): '#' comment lines, a header line
// "quantity tolerance values", then one quantity per line, tab-separated:
// its name, the tolerance the guide gives it to (0 for an input), its
// values (matrices row by row).

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum::test {

/// tests/data of the source tree (VAKHUM_TEST_DATA_DIR, set by tests/CMakeLists.txt).
inline std::filesystem::path test_data_dir() { return VAKHUM_TEST_DATA_DIR; }

/// The text of tests/data/`name`; std::runtime_error naming the path if it cannot be read.
inline std::string test_data_text(std::string_view name) {
  const std::filesystem::path path = test_data_dir() / name;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the test data file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The tab-separated fields of each line of `text` that is neither empty nor a '#' comment.
inline std::vector<std::vector<std::string>> tsv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::size_t begin = 0;
    for (std::size_t tab; (tab = line.find('\t', begin)) != std::string::npos; begin = tab + 1) {
      fields.push_back(line.substr(begin, tab - begin));
    }
    fields.push_back(line.substr(begin));
    rows.push_back(std::move(fields));
  }
  return rows;
}

struct GuideQuantity {
  double tolerance = 0.0;         ///< what the guide's printed digits allow (0: an input)
  std::vector<std::string> text;  ///< the values as typed in
  std::vector<double> values;     ///< the same, as numbers
};

/// A quantity file of tests/data (see above), by quantity name.
class GuideQuantities {
 public:
  explicit GuideQuantities(std::string_view file) : file_(file) {
    const auto rows = tsv_rows(test_data_text(file));
    if (rows.empty() || rows[0].size() < 3 || rows[0][0] != "quantity") {
      throw std::runtime_error(file_ + ": expected the header line 'quantity tolerance values'");
    }
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto& row = rows[i];
      if (row.size() < 3) throw std::runtime_error(file_ + ": quantity " + row[0] + " has no values");
      GuideQuantity q;
      q.tolerance = std::stod(row[1]);
      q.text.assign(row.begin() + 2, row.end());
      for (const std::string& value : q.text) q.values.push_back(std::stod(value));
      quantities_[row[0]] = std::move(q);
    }
  }

  const GuideQuantity& at(const std::string& name) const {
    const auto it = quantities_.find(name);
    if (it == quantities_.end()) throw std::runtime_error(file_ + ": no quantity " + name);
    return it->second;
  }

  double tolerance(const std::string& name) const { return at(name).tolerance; }

  const std::vector<double>& values(const std::string& name, std::size_t count) const {
    const GuideQuantity& q = at(name);
    if (q.values.size() != count) {
      throw std::runtime_error(file_ + ": quantity " + name + " has " + std::to_string(q.values.size()) +
                               " values, expected " + std::to_string(count));
    }
    return q.values;
  }

  Eigen::Vector3d vector(const std::string& name) const {
    const auto& v = values(name, 3);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  /// A 3 x 3 matrix given row by row.
  Eigen::Matrix3d matrix(const std::string& name) const {
    const auto& v = values(name, 9);
    Eigen::Matrix3d m;
    m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    return m;
  }

 private:
  std::string file_;
  std::map<std::string, GuideQuantity> quantities_;
};

/// A row of Table 2 (tests/data/table2.tsv) as the guide prints it.
struct Table2Row {
  std::string bone;        ///< "Femur", "L4, L5", ...
  std::size_t full_above;  ///< "> 200000"
  std::size_t medium;      ///< facets; 0 where the guide prints NA
  std::size_t small;       ///< facets; 0 where the guide prints NA
};

/// The 26 rows of Table 2, in the guide's order.
inline std::vector<Table2Row> table2_rows() {
  const auto rows = tsv_rows(test_data_text("table2.tsv"));
  const auto count = [](const std::string& cell) -> std::size_t {
    if (cell == "NA") return 0;
    return static_cast<std::size_t>(std::stoul(cell.rfind("> ", 0) == 0 ? cell.substr(2) : cell));
  };
  std::vector<Table2Row> table;
  for (std::size_t i = 1; i < rows.size(); ++i) {  // rows[0]: Bone name, Full, Medium, Small
    const auto& row = rows[i];
    if (row.size() != 4) throw std::runtime_error("table2.tsv: expected 4 fields in the row of " + row[0]);
    table.push_back({row[0], count(row[1]), count(row[2]), count(row[3])});
  }
  return table;
}

/// The Table 2 row printed as `bone` ("Femur"); std::runtime_error if none.
inline Table2Row table2_row(std::string_view bone) {
  for (const Table2Row& row : table2_rows()) {
    if (row.bone == bone) return row;
  }
  throw std::runtime_error("table2.tsv: no row " + std::string(bone));
}

/// The §6.2-6.3 example (tests/data/guide_example_6_2_6_3.tsv).
inline const GuideQuantities& guide_example_6_2_6_3() {
  static const GuideQuantities quantities("guide_example_6_2_6_3.tsv");
  return quantities;
}

/// The §6.4 example (tests/data/guide_example_6_4.tsv).
inline const GuideQuantities& guide_example_6_4() {
  static const GuideQuantities quantities("guide_example_6_4.tsv");
  return quantities;
}

}  // namespace vakhum::test
