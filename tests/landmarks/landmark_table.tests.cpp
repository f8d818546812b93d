#include "vakhum/landmarks/landmark_table.h"

#include <unistd.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "../test_support/expect_error.h"
#include "../test_support/skip.h"
#include "guide_tables.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/landmark_table_io.h"

namespace vakhum {
namespace {

const std::string canonical_table =
    "N\tName\tB\tS\tX\tY\tZ\n"
    "1\tIS2\t1\t1\t-88.5\t-67.6\t257.4\n"
    "9\tMSA\t1\t0\t-78.2\t-73.2\t220.65\n"
    "23\tRAC\t2\t2\t-168.261\t56.86219\t150.5486\n"
    "31\tRMI\t3\t0\t0.333333\t-0.000002\t123456.789012\n";

const LandmarkRow& row_number(const LandmarkTable& table, int number) {
  for (const LandmarkRow& row : table.rows) {
    if (row.number == number) return row;
  }
  throw std::logic_error("no row N=" + std::to_string(number));
}

TEST(LandmarkTable, canonical_table_round_trips_byte_for_byte) {
  const LandmarkTable table = parse_landmark_table(canonical_table, "canonical.tsv");
  EXPECT_TRUE(table.has_status);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.rows[2].name, "RAC");
  EXPECT_EQ(table.rows[2].body, 2);
  EXPECT_EQ(table.rows[2].status, 2);
  EXPECT_EQ(table.rows[3].position, Eigen::Vector3d(0.333333, -0.000002, 123456.789012));
  EXPECT_EQ(format_landmark_table(table), canonical_table);
}

TEST(LandmarkTable, writer_rounds_to_a_nanometre_so_computed_zeros_print_as_zero) {
  LandmarkTable table;
  table.rows.push_back({1, "RAS", 1, no_status, Eigen::Vector3d(-5.99e-16, 1.0 / 3.0, 132.053)});
  EXPECT_EQ(format_landmark_table(table), "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t0.333333\t132.053\n");
}

TEST(LandmarkTable, columns_may_come_in_any_order_and_the_writer_sorts_by_number) {
  const LandmarkTable table =
      parse_landmark_table("X Y Z Acr B N\r\n1 2 3 RAS 1 5\r\n\r\n4 5 6 LAS 1 2 7 8 9 RPS 1 3\r\n", "any.tsv");
  EXPECT_FALSE(table.has_status);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0].number, 2);
  EXPECT_EQ(table.rows[0].name, "LAS");
  EXPECT_EQ(table.rows[2].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(table.rows[2].status, no_status);
  EXPECT_EQ(format_landmark_table(table),
            "N\tName\tB\tX\tY\tZ\n2\tLAS\t1\t4\t5\t6\n3\tRPS\t1\t7\t8\t9\n5\tRAS\t1\t1\t2\t3\n");
}

TEST(LandmarkTable, typed_in_tables_4_6_7_8_have_every_row) {
  const LandmarkTable table4 = test::guide_table(4);
  const LandmarkTable table6 = test::guide_table(6);
  const LandmarkTable table7 = test::guide_table(7);
  const LandmarkTable table8 = test::guide_table(8);
  EXPECT_TRUE(table4.has_status);
  EXPECT_FALSE(table6.has_status);
  EXPECT_FALSE(table7.has_status);
  EXPECT_TRUE(table8.has_status);
  ASSERT_EQ(table4.rows.size(), 77u);
  ASSERT_EQ(table6.rows.size(), 78u);
  ASSERT_EQ(table7.rows.size(), 78u);
  ASSERT_EQ(table8.rows.size(), 77u);
  for (const LandmarkTable* table : {&table4, &table6, &table7, &table8}) {
    for (std::size_t i = 0; i < table->rows.size(); ++i) EXPECT_EQ(table->rows[i].number, static_cast<int>(i) + 1);
  }
  // Rows 31 and 62 follow the header names on Table 4's first printed line.
  const LandmarkRow& r31 = row_number(table4, 31);
  EXPECT_EQ(r31.name, "RMI");
  EXPECT_EQ(r31.body, 3);
  EXPECT_EQ(r31.status, 0);
  EXPECT_EQ(r31.position, Eigen::Vector3d(318.6, 5.15, 104.5));
  EXPECT_EQ(row_number(table4, 62).name, "LLM");
  EXPECT_EQ(row_number(table4, 23).status, 2);
  EXPECT_EQ(row_number(table4, 77).position, Eigen::Vector3d(41.79497, 17.78458, 98.25528));
  // Table 7: row 61 is printed on a line that starts with empty cells.
  const LandmarkRow& r61 = row_number(table7, 61);
  EXPECT_EQ(r61.name, "LMM");
  EXPECT_EQ(r61.body, 7);
  EXPECT_EQ(r61.position, Eigen::Vector3d(0, 7.840805, 30.49553));
  EXPECT_EQ(row_number(table6, 78).name, "LP4");
  EXPECT_EQ(row_number(table8, 62).position, Eigen::Vector3d(0, -7.83955, -30.4956));
}

TEST(LandmarkTable, typed_in_tables_are_canonical_and_write_back_byte_for_byte) {
  for (int number : {4, 6, 7, 8}) {
    const std::string text = test::test_data_text("table" + std::to_string(number) + ".tsv");
    EXPECT_EQ(format_landmark_table(test::guide_table(number)), text) << "Table " << number;
  }
}

// The guide's printed layout: `groups` groups of columns side by side on a
// line, column c holding the rows from starts[c]; the header names, then the
// first row of every column but the first, on the first line (as Tables 4
// and 8 print them); empty cells where a column has run out (Table 7).
std::string side_by_side(const LandmarkTable& table, const std::vector<std::size_t>& starts) {
  const auto group = [&](const LandmarkRow& r) {
    std::ostringstream out;
    out << std::setprecision(15) << r.number << "\t" << (table.has_status ? "" : r.name + "\t") << r.body << "\t";
    if (table.has_status) out << r.status << "\t" << r.name << "\t";
    out << r.position.x() << "\t" << r.position.y() << "\t" << r.position.z();
    return out.str();
  };
  const std::string empty_group = table.has_status ? "\t\t\t\t\t\t" : "\t\t\t\t\t";
  std::string text = table.has_status ? "N\tB\tS\tAcr\tX\tY\tZ" : "N\tName\tB\tX\tY\tZ";
  for (std::size_t c = 1; c < starts.size(); ++c) {
    text += '\t';  // appended on its own: "\t" + group(...) trips g++ 12's -Wstringop-overflow
    text += group(table.rows[starts[c]]);
  }
  text += "\n";
  for (std::size_t line = 0;; ++line) {
    std::string fields;
    bool any = false;
    for (std::size_t c = 0; c < starts.size(); ++c) {
      const std::size_t row = starts[c] + (c == 0 ? line : line + 1);
      const std::size_t end = c + 1 < starts.size() ? starts[c + 1] : table.rows.size();
      const bool has_row = row < end;
      any = any || has_row;
      fields += (c == 0 ? "" : "\t") + (has_row ? group(table.rows[row]) : empty_group);
    }
    if (!any) break;
    text += fields + "\n";
  }
  return text;
}

TEST(LandmarkTable, the_printed_layout_of_three_groups_side_by_side_reads_back_as_the_table) {
  for (int number : {4, 7}) {
    const LandmarkTable typed = test::guide_table(number);
    // Table 4 prints rows 1-30, 31-61 and 62-77 side by side; Table 7 rows 1-30, 31-61, 62-78.
    const std::string printed = side_by_side(typed, {0, 30, 61});
    const LandmarkTable back = parse_landmark_table(printed, "side_by_side.tsv");
    ASSERT_EQ(back.rows.size(), typed.rows.size()) << printed;
    EXPECT_EQ(back.has_status, typed.has_status);
    EXPECT_EQ(format_landmark_table(back), format_landmark_table(typed)) << printed;
  }
}

// Conformance: the seed's printed Tables 4, 6, 7, 8 (three groups side by
// side, data on the header line, empty cells) read with the printed-layout
// reader give the tables typed into tests/data, field for field.
TEST(LandmarkTableConformance, the_seeds_printed_tables_read_as_the_tables_typed_into_tests_data) {
  if (!test::seed_available()) VAKHUM_SKIP_OR_FAIL("the seed is absent: " << test::seed_file());
  for (int number : {4, 6, 7, 8}) {
    const LandmarkTable printed = test::printed_table(number);
    const LandmarkTable typed = test::guide_table(number);
    ASSERT_EQ(printed.rows.size(), typed.rows.size()) << "Table " << number;
    EXPECT_EQ(printed.has_status, typed.has_status) << "Table " << number;
    for (std::size_t i = 0; i < typed.rows.size(); ++i) {
      EXPECT_EQ(printed.rows[i].number, typed.rows[i].number) << "Table " << number << " row " << i;
      EXPECT_EQ(printed.rows[i].name, typed.rows[i].name) << "Table " << number << " N=" << typed.rows[i].number;
      EXPECT_EQ(printed.rows[i].body, typed.rows[i].body) << "Table " << number << " N=" << typed.rows[i].number;
      EXPECT_EQ(printed.rows[i].status, typed.rows[i].status) << "Table " << number << " N=" << typed.rows[i].number;
      EXPECT_EQ(printed.rows[i].position, typed.rows[i].position) << "Table " << number << " N=" << typed.rows[i].number;
    }
  }
}

TEST(LandmarkTable, write_is_atomic_and_read_names_a_missing_file) {
  const auto folder = std::filesystem::temp_directory_path() / ("vakhum_landmark_table_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const LandmarkTable table = parse_landmark_table(canonical_table, "canonical.tsv");
  write_landmark_table(table, folder / "out.tsv");
  EXPECT_EQ(format_landmark_table(read_landmark_table(folder / "out.tsv")), canonical_table);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);
  EXPECT_THROW(read_landmark_table(folder / "missing.tsv"), std::runtime_error);
  std::filesystem::remove_all(folder);
}

TEST(LandmarkTable, find_landmark_tells_own_rows_from_a_neighbours) {
  const LandmarkTable table4 = test::guide_table(4);
  // The shank (body 3) holds two RMI rows: 31 (its malleoli) and 34 (the
  // thigh's epicondyles, after the status-2 rows 32 and 33).
  EXPECT_EQ(find_landmark(table4, "RMI", 3)->number, 31);
  EXPECT_EQ(find_landmark(table4, "RME", 3, true)->number, 32);
  EXPECT_EQ(find_landmark(table4, "RAC", 2, true)->number, 23);
  EXPECT_EQ(find_landmark(table4, "RAC", 2), nullptr);
  EXPECT_EQ(find_landmark(table4, "RAC", 1)->number, 12);
  EXPECT_EQ(table_bodies(table4), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
}

struct BadLandmarkTable {
  const char* name;
  std::string text;
  std::size_t line;
  const char* message_part;
};

class MalformedLandmarkTable : public ::testing::TestWithParam<BadLandmarkTable> {};

TEST_P(MalformedLandmarkTable, gets_a_parse_error_with_file_line_and_expectation) {
  const BadLandmarkTable& m = GetParam();
  test::expect_parse_error([&] { parse_landmark_table(m.text, "bad.tsv"); }, "bad.tsv", m.line, m.message_part);
}

INSTANTIATE_TEST_SUITE_P(
    LandmarkTable, MalformedLandmarkTable,
    ::testing::Values(
        BadLandmarkTable{"empty", "\n\t\t\n", 0, "expected a header line"},
        BadLandmarkTable{"no_header", "1\tRAS\t1\t0\t0\t0\n", 1, "column N is missing"},
        BadLandmarkTable{"header_without_z", "N\tName\tB\tX\tY\n1\tRAS\t1\t0\t0\n", 1, "column Z is missing"},
        BadLandmarkTable{"no_rows", "N\tName\tB\tX\tY\tZ\n\n", 0, "no landmark rows"},
        BadLandmarkTable{"short_group", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t0\t0\n2\tLAS\t1\t0\t0\n", 3,
                  "whole groups of 6 fields"},
        BadLandmarkTable{"group_on_header_line", "N\tB\tS\tAcr\tX\tY\tZ\t31\t3\t0\tRMI\t1\t2\n", 1, "whole groups of 7"},
        BadLandmarkTable{"nan", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\tnan\t0\n", 2, "'nan' is not a finite number"},
        BadLandmarkTable{"infinity", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\tinf\t0\t0\n", 2, "'inf' is not a finite number"},
        BadLandmarkTable{"text_coordinate", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t1.2.3\t0\n", 2, "column Y"},
        BadLandmarkTable{"duplicate_number", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t0\t0\n\n1\tLAS\t1\t0\t0\t0\n", 4,
                  "duplicate landmark number N=1 (first at line 2)"},
        BadLandmarkTable{"duplicate_in_one_line", "N\tName\tB\tX\tY\tZ\n7\tRAS\t1\t0\t0\t0\t7\tLAS\t1\t0\t0\t0\n", 2,
                  "duplicate landmark number N=7"},
        BadLandmarkTable{"zero_number", "N\tName\tB\tX\tY\tZ\n0\tRAS\t1\t0\t0\t0\n", 2, "column N"},
        BadLandmarkTable{"fractional_body", "N\tName\tB\tX\tY\tZ\n1\tRAS\t1.5\t0\t0\t0\n", 2, "column B"},
        BadLandmarkTable{"bad_status", "N\tName\tB\tS\tX\tY\tZ\n1\tRAS\t1\t3\t0\t0\t0\n", 2, "status '3'"},
        BadLandmarkTable{"numeric_name", "N\tName\tB\tX\tY\tZ\n1\t12.5\t1\t0\t0\t0\n", 2, "expected a landmark acronym"},
        BadLandmarkTable{"repeated_column", "N\tName\tB\tB\tX\tY\tZ\n", 1, "header column 'B' appears twice"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace vakhum
