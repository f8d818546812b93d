// OpenSim's .mot / .sto storage files (kinematics/opensim_storage.h): the
// layout byte for byte against a hand-typed file, headers as OpenSim 3 and 4
// write them, the round trip and the errors.
#include "vakhum/kinematics/opensim_storage.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "../test_support/expect_error.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

OpenSimStorage two_columns() {
  OpenSimStorage s;
  s.name = "angles.mot";
  s.columns = {"hip_flexion_r", "knee_angle_r"};
  s.time = {0.0, 0.01};
  s.values = {1.5, -2.25, -0.0000004, std::numeric_limits<double>::quiet_NaN()};
  return s;
}

TEST(OpenSimStorage, header_and_rows_byte_for_byte) {
  EXPECT_EQ(format_opensim_storage(two_columns()),
            "angles.mot\n"
            "version=1\n"
            "nRows=2\n"
            "nColumns=3\n"
            "inDegrees=yes\n"
            "endheader\n"
            "time\thip_flexion_r\tknee_angle_r\n"
            "0.000000\t1.500000\t-2.250000\n"
            "0.010000\t0.000000\tNaN\n");
}

TEST(OpenSimStorage, round_trip_through_a_file) {
  const auto path = std::filesystem::temp_directory_path() / ("vakhum_storage_" + std::to_string(::getpid()) + ".sto");
  OpenSimStorage s = two_columns();
  s.values[2] = -123.456789;
  s.in_degrees = false;
  write_opensim_storage(path, s);
  const OpenSimStorage back = read_opensim_storage(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.name, s.name);
  EXPECT_FALSE(back.in_degrees);
  EXPECT_EQ(back.columns, s.columns);
  EXPECT_EQ(back.time, s.time);
  ASSERT_EQ(back.values.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.values[i], s.values[i]) << i;
  EXPECT_TRUE(std::isnan(back.values[3]));
  EXPECT_EQ(back.value(1, 0), -123.456789);
}

// The header of OpenSim 3's inverse kinematics output (the Storage class):
// comment lines and a blank line before endheader, values right-aligned
// with spaces and tabs.
TEST(OpenSimStorage, reads_the_header_of_opensim_3_inverse_kinematics) {
  const std::string text =
      "Coordinates\r\n"
      "version=1\r\n"
      "nRows=2\r\n"
      "nColumns=3\r\n"
      "inDegrees=yes\r\n"
      "\r\n"
      "Units are S.I. units (second, meters, Newtons, ...)\r\n"
      "Angles are in degrees.\r\n"
      "\r\n"
      "endheader\r\n"
      "time\tpelvis_tilt\thip_flexion_r\r\n"
      "      0.40000000\t     -3.10000000\t     20.50000000\r\n"
      "      0.41000000\t     -3.20000000\t     21.00000000\r\n";
  const OpenSimStorage s = parse_opensim_storage(text, "ik.mot");
  EXPECT_EQ(s.name, "Coordinates");
  EXPECT_TRUE(s.in_degrees);
  EXPECT_EQ(s.columns, (std::vector<std::string>{"pelvis_tilt", "hip_flexion_r"}));
  EXPECT_EQ(s.time, (std::vector<double>{0.4, 0.41}));
  EXPECT_EQ(s.value(1, 1), 21.0);
}

// OpenSim 4's STOFileAdapter: no nRows / nColumns, no inDegrees (radians).
TEST(OpenSimStorage, reads_the_header_of_opensim_4_tables) {
  const OpenSimStorage s = parse_opensim_storage(
      "states\nDataType=double\nversion=3\nOpenSimVersion=4.1\nendheader\ntime\t/jointset/hip_r/hip_flexion_r/value\n"
      "0\t0.25\n",
      "states.sto");
  EXPECT_EQ(s.name, "states");
  EXPECT_FALSE(s.in_degrees);
  EXPECT_EQ(s.columns, (std::vector<std::string>{"/jointset/hip_r/hip_flexion_r/value"}));
  EXPECT_EQ(s.value(0, 0), 0.25);
}

std::size_t mot_error_line(const std::string& text, const std::string& expected_words) {
  return test::parse_error_line([&] { parse_opensim_storage(text, "bad.mot"); }, "bad.mot", expected_words);
}

TEST(OpenSimStorage, errors_name_the_line_and_what_was_expected) {
  const std::string good = format_opensim_storage(two_columns());
  EXPECT_EQ(mot_error_line("time\ta\n0\t1\n", "endheader"), 2u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "nRows=2", "nRows=two"), "nRows"), 3u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "nRows=2", "nRows=3"), "nRows is 3 but the file has 2"), 3u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "nColumns=3", "nColumns=4"), "nColumns is 4"), 4u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "inDegrees=yes", "inDegrees=maybe"), "inDegrees"), 5u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "time\t", "frame\t"), "'time'"), 7u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "\t-2.250000", ""), "expected 3 numbers"), 8u);
  EXPECT_EQ(mot_error_line(test::replaced_once(good, "1.500000", "1.5deg"), "hip_flexion_r"), 8u);
  EXPECT_EQ(mot_error_line(good.substr(0, good.find("time")), "column labels"), 7u);
}

TEST(OpenSimStorage, the_writer_refuses_what_the_format_cannot_hold) {
  OpenSimStorage s = two_columns();
  s.columns[0] = "hip flexion";
  EXPECT_THROW(format_opensim_storage(s), InputError);
  s = two_columns();
  s.name = "endheader";
  EXPECT_THROW(format_opensim_storage(s), InputError);
  s = two_columns();
  s.name = "a=b";
  EXPECT_THROW(format_opensim_storage(s), InputError);
  s = two_columns();
  s.values.pop_back();
  EXPECT_THROW(format_opensim_storage(s), InputError);
  s = two_columns();
  s.values[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(format_opensim_storage(s), InputError);
}

}  // namespace
}  // namespace vakhum
