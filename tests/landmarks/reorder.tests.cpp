#include "vakhum/landmarks/reorder.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "guide_tables.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/reframe.h"
#include "vakhum/landmarks/table_frame.h"

namespace vakhum {
namespace {

double max_error(const LandmarkRow& a, const LandmarkRow& b) { return (a.position - b.position).cwiseAbs().maxCoeff(); }

TEST(ReorderedTable, layout_has_table_8s_77_rows_with_their_names_bodies_and_statuses) {
  const LandmarkTable table8 = test::guide_table(8);
  ASSERT_EQ(table8.rows.size(), 77u);
  ASSERT_EQ(manual_layout().size(), 77u);
  for (std::size_t i = 0; i < 77; ++i) {
    const ManualLayoutRow& layout = manual_layout()[i];
    EXPECT_EQ(layout.number, table8.rows[i].number);
    EXPECT_EQ(layout.name, table8.rows[i].name) << "N=" << layout.number;
    EXPECT_EQ(layout.body, table8.rows[i].body) << "N=" << layout.number;
    EXPECT_EQ(layout.status, table8.rows[i].status) << "N=" << layout.number;
  }
  EXPECT_EQ(manual_layout()[22].name, "RFH");  // where Table 4 has RAC, status 2
  EXPECT_EQ(manual_layout()[22].status, 1);
}

TEST(ReorderedTable, table_7_reordered_matches_table_8_status_1_and_0_rows_within_0_02_mm) {
  const LandmarkTable table8 = test::guide_table(8);
  const LandmarkTable ours = reorder_to_manual_layout(test::guide_table(7), nullptr);
  EXPECT_TRUE(ours.has_status);
  double worst = 0.0;
  std::size_t compared = 0;
  for (const LandmarkRow& row : ours.rows) {
    ASSERT_NE(row.status, 2) << "no status-2 row without a global table";
    const LandmarkRow& printed = table8.rows[static_cast<std::size_t>(row.number - 1)];
    ASSERT_EQ(row.name, printed.name);
    if (printed.status == 0 && (row.number == 34 || row.number == 45 || row.number == 66 || row.number == 77)) continue;
    worst = std::max(worst, max_error(row, printed));
    EXPECT_LT(max_error(row, printed), 0.02) << "N=" << row.number << " " << row.name;
    ++compared;
  }
  EXPECT_EQ(compared, 65u);
  std::printf("  status 1 and 0 rows: max |ours - Table 8| = %.6f mm\n", worst);
}

TEST(ReorderedTable, without_a_global_table_status_2_rows_and_their_midpoints_are_left_out) {
  const LandmarkTable ours = reorder_to_manual_layout(test::guide_table(7), nullptr);
  EXPECT_EQ(ours.rows.size(), 77u - 12u);
  for (int left_out : {32, 33, 34, 43, 44, 45, 64, 65, 66, 75, 76, 77}) {
    EXPECT_TRUE(std::none_of(ours.rows.begin(), ours.rows.end(), [&](const LandmarkRow& r) { return r.number == left_out; }))
        << left_out;
  }
  // IS2 and IPY are absent from Table 7: 0 0 0 as Table 8 prints them.
  EXPECT_EQ(ours.rows[0].name, "IS2");
  EXPECT_EQ(ours.rows[0].position, Eigen::Vector3d::Zero());
  EXPECT_EQ(ours.rows[1].position, Eigen::Vector3d::Zero());
  // The other rows keep their Table 8 numbers.
  EXPECT_EQ(ours.rows.back().number, 74);
  EXPECT_EQ(ours.rows.back().name, "LPT");
}

TEST(ReorderedTable, foot_status_2_rows_computed_from_table_6_match_table_8_within_0_005_mm) {
  const LandmarkTable table6 = test::guide_table(6);
  const LandmarkTable table8 = test::guide_table(8);
  const LandmarkTable ours = reorder_to_manual_layout(reframe_landmarks(table6, Protocol::virtual_palpation), &table6);
  ASSERT_EQ(ours.rows.size(), 77u);
  double worst = 0.0;
  for (int n : {43, 44, 45, 75, 76, 77}) {
    const LandmarkRow& row = ours.rows[static_cast<std::size_t>(n - 1)];
    const LandmarkRow& printed = table8.rows[static_cast<std::size_t>(n - 1)];
    ASSERT_EQ(row.number, n);
    ASSERT_EQ(row.name, printed.name);
    ASSERT_EQ(row.status, printed.status);
    worst = std::max(worst, max_error(row, printed));
    EXPECT_LT(max_error(row, printed), 0.005) << "N=" << n << " " << row.name << ": ours " << row.position.transpose()
                                              << ", Table 8 " << printed.position.transpose();
  }
  std::printf("  foot status 2 rows: max |ours - Table 8| = %.6f mm\n", worst);
  // And the rest of the table agrees with Table 8 as above.
  for (const LandmarkRow& row : ours.rows) {
    if (row.number == 32 || row.number == 33 || row.number == 34 || row.number == 64 || row.number == 65 ||
        row.number == 66) {
      continue;
    }
    EXPECT_LT(max_error(row, table8.rows[static_cast<std::size_t>(row.number - 1)]), 0.02) << row.number;
  }
}

TEST(ReorderedTable, shank_status_2_rows_are_computed_but_differ_from_table_8_by_a_few_mm) {
  // ERRATA: Table 8's thigh ME/LE in the shank frame were computed in an
  // upright posture the guide does not give; Table 6 gives points about 3 mm
  // away. We check that they are computed, in the right place, to 5 mm.
  const LandmarkTable table6 = test::guide_table(6);
  const LandmarkTable table8 = test::guide_table(8);
  const LandmarkTable ours = reorder_to_manual_layout(reframe_landmarks(table6, Protocol::virtual_palpation), &table6);
  double worst = 0.0;
  for (int n : {32, 33, 34, 64, 65, 66}) {
    const LandmarkRow& row = ours.rows[static_cast<std::size_t>(n - 1)];
    const LandmarkRow& printed = table8.rows[static_cast<std::size_t>(n - 1)];
    ASSERT_EQ(row.name, printed.name);
    const double distance = (row.position - printed.position).norm();
    worst = std::max(worst, distance);
    EXPECT_LT(distance, 5.0) << "N=" << n << " " << row.name;
    EXPECT_GT(row.position.y(), 350.0) << "the epicondyles sit ~400 mm above the malleoli";
  }
  std::printf("  shank status 2 rows: max distance to Table 8 = %.3f mm (not reproducible, ERRATA)\n", worst);
  // The status-0 row after them is their midpoint.
  EXPECT_TRUE(ours.rows[33].position.isApprox(0.5 * (ours.rows[31].position + ours.rows[32].position)));
}

TEST(ReorderedTable, a_missing_status_1_landmark_is_named) {
  LandmarkTable table7 = test::guide_table(7);
  table7.rows.erase(std::remove_if(table7.rows.begin(), table7.rows.end(), [](const LandmarkRow& r) { return r.name == "LVT"; }),
                    table7.rows.end());
  try {
    reorder_to_manual_layout(table7, nullptr);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("LVT"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("row 73"), std::string::npos) << error.what();
  }
}

TEST(TableFrame, tables_6_and_4_are_in_one_frame_tables_7_and_8_in_anatomical_frames) {
  EXPECT_EQ(landmark_table_frame(test::guide_table(6)).frame, LandmarkFrame::global);
  EXPECT_EQ(landmark_table_frame(test::guide_table(4)).frame, LandmarkFrame::global);
  EXPECT_EQ(landmark_table_frame(test::guide_table(7)).frame, LandmarkFrame::anatomical)
      << landmark_table_frame(test::guide_table(7)).reason;
  EXPECT_EQ(landmark_table_frame(test::guide_table(8)).frame, LandmarkFrame::anatomical)
      << landmark_table_frame(test::guide_table(8)).reason;
  EXPECT_EQ(landmark_table_frame(LandmarkTable{}).frame, LandmarkFrame::unknown);
}

TEST(TableFrame, a_body_whose_frame_cannot_be_built_is_judged_by_its_origin_or_its_centroid) {
  for (const int number : {6, 7}) {
    const LandmarkFrame expected = number == 6 ? LandmarkFrame::global : LandmarkFrame::anatomical;
    // The right shank without RHF: no AF, but its origin mid(RMM,RLM).
    LandmarkTable shank = test::guide_table(number);
    std::erase_if(shank.rows, [](const LandmarkRow& r) { return r.body != 3 || r.name == "RHF"; });
    EXPECT_EQ(landmark_table_frame(shank).frame, expected) << "Table " << number << ": " << landmark_table_frame(shank).reason;
    // The right foot without RCA, its origin: the centroid of the others.
    LandmarkTable foot = test::guide_table(number);
    std::erase_if(foot.rows, [](const LandmarkRow& r) { return r.body != 4 || r.name == "RCA"; });
    ASSERT_EQ(foot.rows.size(), 7u);
    EXPECT_EQ(landmark_table_frame(foot).frame, number == 6 ? LandmarkFrame::global : LandmarkFrame::unknown)
        << "Table " << number << ": " << landmark_table_frame(foot).reason;
  }
}

TEST(ReorderedTable, a_table_6_given_as_the_anatomical_table_is_refused) {
  const LandmarkTable table6 = test::guide_table(6);
  try {
    reorder_to_manual_layout(table6, &table6);
    FAIL() << "a Table 6 was reordered as if it were a Table 7";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the anatomical table: the table is in one global frame"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(reorder_to_manual_layout(table6, nullptr), InputError);
}

TEST(ReorderedTable, a_table_7_given_as_the_global_table_is_refused) {
  const LandmarkTable table7 = test::guide_table(7);
  try {
    reorder_to_manual_layout(table7, &table7);
    FAIL() << "a Table 7 was taken as the global table";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the global table: the table is in anatomical frames"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace vakhum
