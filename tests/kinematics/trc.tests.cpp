// The TRC marker file (kinematics/trc.h): its layout byte for byte against a
// hand-typed file, files laid out as OpenSim's own writer lays them out, the
// round trip, the errors, and the simulated landmarks of the guide's §6.3
// example (kinematics/simulation.h landmark_trajectories) against the
// numbers the guide prints.
#include "vakhum/kinematics/trc.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "../test_support/expect_error.h"
#include "guide_example.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

MarkerTrajectories two_markers() {
  MarkerTrajectories t;
  t.names = {"RIT", "RAS"};
  t.rate = 100;
  t.time = {0.0, 0.01};
  t.positions.resize(3, 4);
  t.positions.col(0) << 1, -2.5, 3;          // frame 1, RIT
  t.positions.col(1) << 4.25, 5, 1234.5678;  // frame 1, RAS
  t.positions.col(2) << nan, nan, nan;       // frame 2, RIT not seen
  t.positions.col(3) << 0, -0.0000004, 7;    // frame 2, RAS
  return t;
}

TEST(Trc, header_and_rows_byte_for_byte) {
  EXPECT_EQ(format_trc(two_markers(), "walk.trc"),
            "PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
            "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
            "100\t100\t2\t2\tmm\t100\t1\t2\n"
            "Frame#\tTime\tRIT\t\t\tRAS\t\t\n"
            "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
            "\n"
            "1\t0.000000\t1.000000\t-2.500000\t3.000000\t4.250000\t5.000000\t1234.567800\n"
            "2\t0.010000\t\t\t\t0.000000\t0.000000\t7.000000\n");
}

TEST(Trc, every_header_line_has_two_plus_three_cells_per_marker) {
  const std::string text = format_trc(two_markers(), "walk.trc");
  std::size_t begin = text.find("Frame#");
  for (int line = 0; line < 2; ++line) {
    const std::size_t end = text.find('\n', begin);
    const std::string row = text.substr(begin, end - begin);
    EXPECT_EQ(std::count(row.begin(), row.end(), '\t'), 2 + 3 * 2 - 1) << row;
    begin = end + 1;
  }
}

TEST(Trc, round_trip_through_a_file) {
  const auto path = std::filesystem::temp_directory_path() / ("vakhum_trc_" + std::to_string(::getpid()) + ".trc");
  MarkerTrajectories t = two_markers();
  t.positions.col(3) << 0.000001, -987.654321, 7;  // six decimals: read back exactly
  write_trc(path, t);
  const MarkerTrajectories back = read_trc(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.names, t.names);
  EXPECT_EQ(back.rate, 100);
  EXPECT_EQ(back.units, "mm");
  EXPECT_EQ(back.time, t.time);
  ASSERT_EQ(back.positions.cols(), 4);
  for (Eigen::Index c = 0; c < 4; ++c) {
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(t.positions(k, c))) {
        EXPECT_TRUE(std::isnan(back.positions(k, c))) << c;
      } else {
        EXPECT_EQ(back.positions(k, c), t.positions(k, c)) << c << ' ' << k;
      }
    }
  }
}

// The layout OpenSim's TRCFileAdapter writes: a tab after every cell, the
// marker line's three tabs after each name, full paths, CRLF from Windows
// tools, NaN for a marker not seen.
TEST(Trc, reads_the_layout_opensim_writes) {
  const std::string text =
      "PathFileType\t4\t(X/Y/Z)\tC:\\data\\walk.trc\r\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\r\n"
      "60\t60\t2\t2\tm\t60\t0\t2\r\n"
      "Frame#\tTime\tR.ASIS\t\t\tL.ASIS\t\t\t\r\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\r\n"
      "\r\n"
      "1\t0\t0.1\t0.9\t0.2\t0.1\t0.9\t-0.2\t\r\n"
      "2\t0.0166667\tNaN\tNaN\tNaN\t0.11\t0.91\t-0.21\t\r\n";
  const MarkerTrajectories t = parse_trc(text, "walk.trc");
  EXPECT_EQ(t.names, (std::vector<std::string>{"R.ASIS", "L.ASIS"}));
  EXPECT_EQ(t.rate, 60);
  EXPECT_EQ(t.units, "m");
  EXPECT_EQ(t.time, (std::vector<double>{0, 0.0166667}));
  EXPECT_EQ(t.positions(2, 1), -0.2);
  EXPECT_TRUE(std::isnan(t.positions(0, 2)));
  EXPECT_EQ(t.positions(1, 3), 0.91);
}

std::size_t trc_error_line(const std::string& text, const std::string& expected_words) {
  return test::parse_error_line([&] { parse_trc(text, "bad.trc"); }, "bad.trc", expected_words);
}

TEST(Trc, errors_name_the_line_and_what_was_expected) {
  const std::string good = format_trc(two_markers(), "walk.trc");
  EXPECT_EQ(trc_error_line("hello\n", "PathFileType"), 1u);
  EXPECT_EQ(trc_error_line("", "PathFileType"), 1u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "CameraRate", "Camera"), "header keys"), 2u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "100\t100\t2", "100\t100\ttwo"), "NumFrames"), 3u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "100\t100\t2", "0\t100\t2"), "DataRate"), 3u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "\tRAS\t\t", ""), "names 1 markers"), 4u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "X2", "X3"), "X2"), 5u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "\t1234.567800", ""), "expected 8 cells"), 7u);
  EXPECT_EQ(trc_error_line(test::replaced_once(good, "-2.500000", "-2.5x"), "Y1 (RIT)"), 7u);
  EXPECT_EQ(trc_error_line(good + "3\t0.02\t1\t2\t3\t4\t5\t6\n", "NumFrames is 2 but the file has 3"), 3u);
  EXPECT_EQ(trc_error_line(good.substr(0, good.find("Frame#")), "marker names"), 4u);
}

TEST(Trc, the_writer_refuses_what_the_format_cannot_hold) {
  MarkerTrajectories t = two_markers();
  t.names[1] = "R AS\tX";
  EXPECT_THROW(format_trc(t, "x.trc"), InputError);
  t = two_markers();
  t.rate = 0;
  EXPECT_THROW(format_trc(t, "x.trc"), InputError);
  t = two_markers();
  t.positions.resize(3, 3);
  EXPECT_THROW(format_trc(t, "x.trc"), InputError);
}

// §6.3's right thigh with two landmarks: one at its technical frame's origin,
// whose frame-174 position is then the DOF row's d exactly (Eq. 1, 4, 5), and
// one off it, placed by the rotation the guide prints for frame 174.
TEST(LandmarkTrajectories, the_guide_example_at_frame_174) {
  const test::GuideQuantities& printed = test::guide_example_6_2_6_3();
  const Trial trial = parse_pgd(test::guide_example_pgd() + "!CALRLE\n0 0 0\n!CALRME\n10 20 30\n", "example.pgd");
  const LandmarkSimulation simulation = landmark_simulation(trial, SegmentLandmarks::all);
  const MarkerTrajectories t = landmark_trajectories(simulation);
  ASSERT_EQ(t.names, (std::vector<std::string>{"RLE", "RME"}));
  ASSERT_EQ(t.frame_count(), 174u);
  EXPECT_DOUBLE_EQ(t.rate, 100);
  EXPECT_NEAR(t.time[173], 1.73, 1e-12);
  const Eigen::Vector3d d_dof = printed.vector("d_DOFRTH174");
  EXPECT_LT((t.positions.col(2 * 173) - d_dof).norm(), 1e-9);
  // Eq. 4 with the printed R_n, d_n of frame 174 and Eq. 1 of the origin (d_URP).
  const Eigen::Vector3d via_eq4 =
      printed.matrix("R_rthigh174") * printed.vector("d_URPRTH") + printed.vector("d_rthigh174");
  EXPECT_LT((t.positions.col(2 * 173) - via_eq4).norm(), 4 * printed.tolerance("R_rthigh174") * 600);
  const Eigen::Vector3d off = printed.matrix("R_DOFRTH174") * Eigen::Vector3d(10, 20, 30) + d_dof;
  EXPECT_LT((t.positions.col(2 * 173 + 1) - off).norm(), 4 * printed.tolerance("R_DOFRTH174") * 40);
  // The file's row of frame 174 holds the guide's numbers as printed.
  const std::string text = format_trc(t, "example.trc");
  const std::string row = "\n174\t1.730000\t" + printed.at("d_DOFRTH174").text[0] + '\t' +
                           printed.at("d_DOFRTH174").text[1] + '\t' + printed.at("d_DOFRTH174").text[2] + '\t';
  EXPECT_NE(text.find(row), std::string::npos) << row;
}

TEST(LandmarkTrajectories, the_markers_are_the_csv_rows_of_each_frame) {
  const Trial trial = example_trial();
  const LandmarkSimulation simulation = landmark_simulation(trial, SegmentLandmarks::subset);
  const MarkerTrajectories t = landmark_trajectories(simulation);
  ASSERT_EQ(t.names.size(), 4 * simulation.moving.size());
  EXPECT_EQ(simulation.summary.rows, t.frame_count() * t.names.size());
  for (const std::size_t frame : {std::size_t{0}, std::size_t{99}, t.frame_count() - 1}) {
    std::size_t column = 0;
    for (const MovingSegmentLandmarks& segment : simulation.moving) {
      const LandmarkSet at = landmarks_at_frame(trial, segment.segment, frame, SegmentLandmarks::subset);
      for (Eigen::Index k = 0; k < at.points.cols(); ++k, ++column) {
        EXPECT_EQ(t.names[column], at.names[static_cast<std::size_t>(k)]);
        EXPECT_LT((t.positions.col(static_cast<Eigen::Index>(frame * t.names.size() + column)) - at.points.col(k)).norm(),
                  1e-9);
      }
    }
  }
}

TEST(LandmarkTrajectories, a_shorter_segment_is_not_seen_after_its_frames_and_other_intervals_are_refused) {
  const std::string shank = "!URPRSH\n0 0 0 0 0 0\n!DOFRSH -3 -2;1; 0.010; 0\n 0 0 0 1 2 3\n!CALRTT\n1 1 1\n";
  const Trial trial = parse_pgd(test::guide_example_pgd() + "!CALRLE\n0 0 0\n" + shank, "example.pgd");
  const MarkerTrajectories t = landmark_trajectories(landmark_simulation(trial, SegmentLandmarks::all));
  ASSERT_EQ(t.names, (std::vector<std::string>{"RLE", "RTT"}));
  EXPECT_LT((t.positions.col(1) - Eigen::Vector3d(2, 3, 4)).norm(), 1e-12);
  EXPECT_TRUE(std::isnan(t.positions(0, 3)));
  EXPECT_NE(format_trc(t, "x.trc").find("\n2\t0.010000\t"), std::string::npos);

  std::string other = shank;
  other.replace(other.find("0.010"), 5, "0.020");
  const Trial mixed = parse_pgd(test::guide_example_pgd() + "!CALRLE\n0 0 0\n" + other, "mixed.pgd");
  try {
    landmark_trajectories(landmark_simulation(mixed, SegmentLandmarks::all));
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("!DOFRSH"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("!DOFRTH"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace vakhum
