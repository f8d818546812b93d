#include "vakhum/kinematics/pgd.h"

#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_support/expect_error.h"
#include "guide_example.h"
#include "vakhum/io/gzip.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

const std::string canonical_pgd =
    "VAKHUM example header line, kept verbatim\n"
    "!CALRIT -3 -2\n"
    "95.600000 -46.400000 290.500000\n"
    "!CALRXX\n"
    "1.000000 2.000000 3.000000\n"
    "!URPRTH -3 -2\n"
    "1.057835 -13.833795 2.395315 -46.152181 -521.877798 98.028080\n"
    "!POPURPRSH -3 -2\n"
    "0.000000 0.000000 0.000000 -50.000000 -900.000000 100.000000\n"
    "!XYZUNKNOWN 1 2 3\n"
    "  free text that we do not understand ;;\n"
    "!DOFRTH -3 -2;2; 0.010; 3.020\n"
    " 6.112831 -7.009994 22.348749 115.525369 -485.816173 73.284135\n"
    " 6.134987 -6.881068 21.554710 121.827937 -485.868031 74.007106\n"
    "!DOFQQQ;1; 0.008333333333333333; 0.000\n"
    " 0.000000 0.000000 0.000000 0.123456789 0.000000 0.000000\n";

TEST(Pgd, canonical_file_round_trips_byte_for_byte) {
  const Trial trial = parse_pgd(canonical_pgd, "canonical.pgd");
  EXPECT_EQ(format_pgd(trial), canonical_pgd);
}

TEST(Pgd, reads_sections_and_keeps_unknown_fields) {
  const Trial trial = parse_pgd(canonical_pgd, "canonical.pgd");
  ASSERT_EQ(trial.preamble.size(), 1u);
  ASSERT_EQ(trial.records.size(), 7u);
  const auto& cal = std::get<CalRecord>(trial.records[0]);
  EXPECT_EQ(cal.landmark, "RIT");
  EXPECT_EQ(cal.header_fields, "-3 -2");
  EXPECT_EQ(cal.position, Eigen::Vector3d(95.6, -46.4, 290.5));
  const UrpRecord* urp = find_urp(trial, "RTH");
  ASSERT_NE(urp, nullptr);
  EXPECT_EQ(urp->rotation_vector, Eigen::Vector3d(1.057835, -13.833795, 2.395315));
  EXPECT_EQ(urp->position, Eigen::Vector3d(-46.152181, -521.877798, 98.028080));
  const UrpRecord* popurp = find_urp(trial, "RSH");  // POPURP is read as URP
  ASSERT_NE(popurp, nullptr);
  EXPECT_TRUE(popurp->popurp);
  const DofRecord* dof = find_dof(trial, "RTH");
  ASSERT_NE(dof, nullptr);
  EXPECT_EQ(dof->header_fields, "-3 -2");
  EXPECT_EQ(dof->frame_count(), 2u);
  EXPECT_DOUBLE_EQ(dof->interval, 0.010);
  EXPECT_DOUBLE_EQ(dof->third_field, 3.020);
  EXPECT_DOUBLE_EQ(dof->rows[6 + 3], 121.827937);
  const auto& raw = std::get<RawRecord>(trial.records[4]);
  EXPECT_EQ(raw.lines, (std::vector<std::string>{"!XYZUNKNOWN 1 2 3", "  free text that we do not understand ;;"}));
  EXPECT_EQ(trial_segments(trial), (std::vector<std::string>{"RTH", "RSH", "QQQ"}));
}

TEST(Pgd, tolerates_crlf_tabs_exponents_blank_lines_and_trailing_spaces) {
  const std::string messy =
      "!URPRTH\t-3   -2  \r\n"
      "\r\n"
      "  1.057835e0\t-13.833795  +2.395315 -4.6152181E1 -521.877798   98.028080   \r\n"
      "\r\n"
      "!DOFRTH -3 -2 ; 2 ;0.01;3.02\r\n"
      "6.112831\t-7.009994\t22.348749\t115.525369\t-485.816173\t73.284135\r\n"
      "\t\r\n"
      "6.134987 -6.881068 21.554710 121.827937 -485.868031 74.007106";
  const Trial trial = parse_pgd(messy, "messy.pgd");
  const UrpRecord* urp = find_urp(trial, "RTH");
  ASSERT_NE(urp, nullptr);
  EXPECT_EQ(urp->rotation_vector, Eigen::Vector3d(1.057835, -13.833795, 2.395315));
  EXPECT_DOUBLE_EQ(urp->position.x(), -46.152181);
  const DofRecord* dof = find_dof(trial, "RTH");
  ASSERT_NE(dof, nullptr);
  EXPECT_EQ(dof->frame_count(), 2u);
  EXPECT_DOUBLE_EQ(dof->rows[11], 74.007106);
  // Written back canonically, it reads back the same.
  const Trial again = parse_pgd(format_pgd(trial), "again.pgd");
  EXPECT_EQ(format_pgd(again), format_pgd(trial));
  EXPECT_EQ(find_dof(again, "RTH")->rows, dof->rows);
}

TEST(Pgd, lone_carriage_returns_end_lines_too) {
  const Trial trial = parse_pgd("!CALRIT\r1 2 3\r!CALLIT\r4 5 6\r", "mac.pgd");
  EXPECT_EQ(calibration_landmarks(trial).size(), 2u);
}

TEST(Pgd, full_precision_values_are_never_rounded_away) {
  Trial trial;
  trial.records.emplace_back(CalRecord{"RAS", "", Eigen::Vector3d(1.0 / 3.0, -2e-7, 123456.789012345)});
  const Trial back = parse_pgd(format_pgd(trial), "precise.pgd");
  EXPECT_EQ(std::get<CalRecord>(back.records[0]).position, std::get<CalRecord>(trial.records[0]).position);
}

struct BadPgd {
  const char* name;
  std::string text;
  std::size_t line;
  const char* message_part;
};

class MalformedPgd : public ::testing::TestWithParam<BadPgd> {};

TEST_P(MalformedPgd, gets_an_error_with_file_line_and_expectation) {
  const BadPgd& m = GetParam();
  test::expect_parse_error([&] { parse_pgd(m.text, "bad.pgd"); }, "bad.pgd", m.line, m.message_part);
}

INSTANTIATE_TEST_SUITE_P(
    Pgd, MalformedPgd,
    ::testing::Values(
        BadPgd{"truncated_dof", "!DOFRTH -3 -2;3; 0.010; 3.020\n 1 2 3 4 5 6\n 1 2 3 4 5 6\n", 1, "only 2 rows"},
        BadPgd{"count_larger_than_rows", "!DOFRTH;5; 0.01; 0\n 1 2 3 4 5 6\n!CALRIT\n1 2 3\n", 1, "declares 5 frames"},
        BadPgd{"more_rows_than_count", "!DOFRTH;1; 0.01; 0\n 1 2 3 4 5 6\n 1 2 3 4 5 6\n", 3, "more rows follow"},
        BadPgd{"short_row", "!DOFRTH;2; 0.01; 0\n 1 2 3 4 5 6\n 1 2 3 4 5\n", 3, "expected 6 numbers"},
        BadPgd{"non_numeric", "!URPRTH -3 -2\n1 2 x3 4 5 6\n", 2, "field 3 'x3' is not a finite number"},
        BadPgd{"nan", "!DOFRTH;1; 0.01; 0\n 1 2 3 nan 5 6\n", 2, "'nan' is not a finite number"},
        BadPgd{"infinity", "!CALRIT\n1 inf 3\n", 2, "'inf' is not a finite number"},
        BadPgd{"duplicated_urp", "!URPRTH\n1 2 3 4 5 6\n!URPRTH\n1 2 3 4 5 6\n", 3, "duplicate record !URPRTH"},
        BadPgd{"urp_and_popurp", "!URPRTH\n1 2 3 4 5 6\n!POPURPRTH\n1 2 3 4 5 6\n", 3, "duplicate record"},
        BadPgd{"duplicated_dof", "!DOFRTH;0; 0.01; 0\n!DOFRTH;0; 0.01; 0\n", 2, "first defined at line 1"},
        BadPgd{"duplicated_cal", "!CALRIT\n1 2 3\n!CALRIT\n1 2 3\n", 3, "duplicate record !CALRIT"},
        BadPgd{"missing_urp_numbers", "!URPRTH\n!CALRIT\n1 2 3\n", 1, "expected a line of 6 numbers"},
        BadPgd{"bad_count", "!DOFRTH;-4; 0.01; 0\n", 1, "frame count '-4'"},
        BadPgd{"bad_header", "!DOFRTH -3 -2;174; 0.010\n", 1, ";count; interval; t"},
        BadPgd{"huge_count", "!DOFRTH;999999999999; 0.01; 0\n 1 2 3 4 5 6\n", 1, "only 1 rows"},
        BadPgd{"extra_cal_line", "!CALRIT\n1 2 3\n4 5 6\n", 3, "unexpected extra data line"},
        // Not a PGD file at all: the first record decides.
        BadPgd{"empty_file", "", 1, "not a PGD file: expected a '!' record, found an empty file"},
        BadPgd{"blank_lines_only", "\n  \n\t\n", 1, "not a PGD file: expected a '!' record"},
        BadPgd{"plain_text", "hello world\n", 1, "not a PGD file: expected a '!' record (!CAL, !URP, !DOF ...), "
                                                     "found 'hello world'"},
        BadPgd{"binary", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), 2, "not a PGD file: binary data (byte 0x1a)"},
        BadPgd{"binary_after_text", std::string("text\n\x7f" "ELF\x02\x01\n!CALRIT\n1 2 3\n"), 2, "binary data (byte 0x7f)"},
        BadPgd{"first_tag_not_a_word", "!<arch>\ndebian-binary\n", 1, "record tag of letters and digits"}),
    [](const auto& test) { return std::string(test.param.name); });

TEST(Pgd, a_preamble_of_text_before_the_first_record_is_kept) {
  const Trial trial = parse_pgd("exported by GaitLab 2.1\n\n!CALRIT\n1 2 3\n", "lab.pgd");
  EXPECT_EQ(trial.preamble, (std::vector<std::string>{"exported by GaitLab 2.1"}));
  EXPECT_EQ(calibration_landmarks(trial).size(), 1u);
}

TEST(Pgd, a_gzip_compressed_file_reads_as_the_plain_one) {
  const std::string plain = test::guide_example_pgd();
  const Trial trial = parse_pgd(gzip_compress(plain), "guide.pgd.gz");
  EXPECT_EQ(format_pgd(trial), format_pgd(parse_pgd(plain, "guide.pgd")));
  std::string damaged = gzip_compress(plain);
  damaged.resize(damaged.size() / 2);
  EXPECT_THROW(parse_pgd(damaged, "cut.pgd.gz"), ParseError);
}

TEST(Pgd, write_is_atomic_and_read_names_a_missing_file) {
  const auto folder = std::filesystem::temp_directory_path() / ("vakhum_pgd_write_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const Trial trial = parse_pgd(test::guide_example_pgd(), "guide.pgd");
  write_pgd(trial, folder / "out.pgd");
  EXPECT_EQ(format_pgd(read_pgd(folder / "out.pgd")), format_pgd(trial));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);  // no temporary left
  EXPECT_THROW(read_pgd(folder / "missing.pgd"), std::runtime_error);
  std::filesystem::remove_all(folder);
}

// A trial built from numbers, records added out of order: the file has
// them in the VAKHUM order (CAL, URP, DOF) with the guide's header fields,
// and reads back as the text typed here.
TEST(Pgd, a_trial_built_from_numbers_writes_in_the_files_order) {
  Trial trial;
  set_dof(trial, "RTH", 0.01, {6.112831, -7.009994, 22.348749, 115.525369, -485.816173, 73.284135});
  set_reference_posture(trial, "RTH", {1.057835, -13.833795, 2.395315}, {-46.152181, -521.877798, 98.028080});
  set_calibration_landmark(trial, "RIT", {95.6, -46.4, 290.5});
  EXPECT_EQ(format_pgd(trial),
            "!CALRIT -3 -2\n"
            "95.600000 -46.400000 290.500000\n"
            "!URPRTH -3 -2\n"
            "1.057835 -13.833795 2.395315 -46.152181 -521.877798 98.028080\n"
            "!DOFRTH -3 -2;1; 0.010; 0.000\n"
            " 6.112831 -7.009994 22.348749 115.525369 -485.816173 73.284135\n");
}

TEST(Pgd, setting_a_record_again_replaces_it_and_keeps_its_header) {
  Trial trial = parse_pgd(canonical_pgd, "t.pgd");
  const std::size_t records = trial.records.size();
  set_dof(trial, "RTH", 0.02, std::vector<double>(12, 1.5));
  set_calibration_landmark(trial, "RXX", {7, 8, 9});
  EXPECT_EQ(trial.records.size(), records);
  ASSERT_NE(find_dof(trial, "RTH"), nullptr);
  EXPECT_EQ(find_dof(trial, "RTH")->frame_count(), 2u);
  EXPECT_EQ(find_dof(trial, "RTH")->header_fields, "-3 -2");
  EXPECT_EQ(find_dof(trial, "RTH")->third_field, 3.020);
  EXPECT_EQ(calibration_landmarks(trial)[1]->header_fields, "");
  EXPECT_EQ(calibration_landmarks(trial)[1]->position, Eigen::Vector3d(7, 8, 9));
}

TEST(Pgd, setting_a_record_refuses_what_a_file_could_not_hold) {
  Trial trial;
  EXPECT_THROW(set_dof(trial, "RTH", 0.01, std::vector<double>(7, 0.0)), InputError);
  EXPECT_THROW(set_dof(trial, "RTH", 0.0, std::vector<double>(6, 0.0)), InputError);
  EXPECT_THROW(set_dof(trial, "RTH", 0.01, {0, 0, 0, 0, 0, std::nan("")}), InputError);
  EXPECT_THROW(set_calibration_landmark(trial, "R T", {0, 0, 0}), InputError);
  EXPECT_THROW(set_reference_posture(trial, "", {0, 0, 0}, {0, 0, 0}), InputError);
  EXPECT_TRUE(trial.records.empty());
}

}  // namespace
}  // namespace vakhum
