// The fiducial table (docs/fiducials.md): the canonical text by hand, a
// round trip, a hand-typed table, and each malformed input named.
#include "vakhum/imaging/fiducial_table.h"

#include <gtest/gtest.h>

#include "../test_support/expect_error.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

std::string parse_error_of(const std::string& text) {
  return test::parse_error_message([&] { parse_fiducial_table(text, "f.tsv"); });
}

TEST(FiducialTable, the_canonical_text_and_its_round_trip) {
  const std::vector<Fiducial> balls = {{1, {-12.5031124, 84.2, -301.77}, 2.51249, 2531, 43},
                                       {2, {0.1, -0.0000001, 5}, 3, 2498, 7}};
  const std::string text = format_fiducial_table(balls, "fiducial balls of up/");
  EXPECT_EQ(text,
            "# fiducial balls of up/\n"
            "n\tx\ty\tz\tradius\tpeak_hu\tvoxels\n"
            "1\t-12.503112\t84.2\t-301.77\t2.512\t2531\t43\n"
            "2\t0.1\t0\t5\t3\t2498\t7\n");
  const std::vector<Fiducial> back = parse_fiducial_table(text, "f.tsv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].number, 1u);
  EXPECT_EQ(back[0].centre, Eigen::Vector3d(-12.503112, 84.2, -301.77));
  EXPECT_EQ(back[0].radius, 2.512);
  EXPECT_EQ(back[0].peak_hu, 2531);
  EXPECT_EQ(back[0].voxels, 43u);
  EXPECT_EQ(format_fiducial_table(back, "fiducial balls of up/"), text);
}

TEST(FiducialTable, a_hand_typed_table_needs_only_x_y_z_in_any_order) {
  const auto balls =
      parse_fiducial_table("# measured by hand\r\nz y x\r\n3 2 1\r\n\r\n6 5 4 # the second\r\n", "h.tsv");
  ASSERT_EQ(balls.size(), 2u);
  EXPECT_EQ(balls[1].number, 2u);  // the row's rank
  EXPECT_EQ(balls[1].centre, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(balls[1].voxels, 0u);
}

TEST(FiducialTable, malformed_tables_name_the_file_line_and_what_was_expected) {
  EXPECT_EQ(parse_error_of("n x y\n1 2 3\n"),
            "f.tsv:1: the header has no column 'z': expected n x y z radius peak_hu voxels (x, y, z needed)");
  EXPECT_EQ(parse_error_of("x y z w\n"),
            "f.tsv:1: unknown column 'w': expected the header n x y z radius peak_hu voxels (x, y, z needed)");
  EXPECT_EQ(parse_error_of("x y z x\n"), "f.tsv:1: column 'x' given twice");
  EXPECT_EQ(parse_error_of("x y z\n1 2\n"), "f.tsv:2: expected 3 fields as the header, found 2");
  EXPECT_EQ(parse_error_of("x y z\n1 2 nan\n"), "f.tsv:2: column z: expected a number, found 'nan'");
  EXPECT_EQ(parse_error_of("n x y z\n1 0 0 0\n1 1 1 1\n"), "f.tsv:3: ball 1 given twice");
  EXPECT_EQ(parse_error_of("n x y z\n0 0 0 0\n"), "f.tsv:2: column n: expected a ball number from 1, found 0");
  EXPECT_EQ(parse_error_of("n x y z\n1.5 0 0 0\n"), "f.tsv:2: column n: expected a whole number, found '1.5'");
  EXPECT_EQ(parse_error_of("# nothing\n"), "f.tsv: no header: expected n x y z radius peak_hu voxels (x, y, z needed)");
  EXPECT_EQ(parse_error_of("x y z\n"), "f.tsv: no ball: expected rows under the header");
}

}  // namespace
}  // namespace vakhum
