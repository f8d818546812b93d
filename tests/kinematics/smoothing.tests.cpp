#include "vakhum/kinematics/smoothing.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <variant>

#include "../imaging/python_check.h"
#include "../test_support/rotation_checks.h"
#include "../test_support/skip.h"
#include "../test_support/scratch.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"

namespace vakhum {
namespace {

/// A noisy, drifting series with a step, so that both ends and the middle matter.
std::vector<double> test_series(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * 0.01;
    x[i] = 40.0 * std::sin(2.0 * pi * 0.9 * t) + 12.0 * t + 3.0 * std::sin(2.0 * pi * 23.0 * t) +
           std::fmod(static_cast<double>(i) * 0.6180339887, 1.0) + (i > n / 2 ? 5.0 : 0.0);
  }
  return x;
}

/// scipy.signal.filtfilt(*butter(2, fc / (fs / 2)), x) of the series, via /usr/bin/python3.
std::vector<double> scipy_filtfilt(const std::vector<double>& x, double cutoff_hz, double sample_rate_hz, bool& ok) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  std::ostringstream values;
  values.precision(17);
  for (double v : x) values << v << "\n";
  write_file_atomically(folder / "x.txt", values.str());
  std::ostringstream script;
  script.precision(17);
  script << "import numpy as np, scipy.signal as s\n"
         << "x = np.loadtxt('" << (folder / "x.txt").string() << "')\n"
         << "b, a = s.butter(2, " << cutoff_hz << " / (" << sample_rate_hz << " / 2))\n"
         << "for v in s.filtfilt(b, a, x): print(repr(float(v)))\n";
  std::istringstream out(test::run_python(folder, script.str(), ok));
  std::vector<double> y;
  for (double v; out >> v;) y.push_back(v);
  return y;
}

struct FiltfiltCase {
  std::size_t samples;
  double cutoff_hz;
  double sample_rate_hz;
};

class ButterworthFiltfiltAgainstScipy : public ::testing::TestWithParam<FiltfiltCase> {};

TEST_P(ButterworthFiltfiltAgainstScipy, matches_scipy_signal_filtfilt_to_1e_6) {
  if (!test::python_has("scipy.signal")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no scipy (Debian python3-scipy)");
  const FiltfiltCase c = GetParam();
  const std::vector<double> x = test_series(c.samples);
  bool ok = false;
  const std::vector<double> expected = scipy_filtfilt(x, c.cutoff_hz, c.sample_rate_hz, ok);
  ASSERT_TRUE(ok);
  ASSERT_EQ(expected.size(), x.size());
  const std::vector<double> actual = butterworth_filtfilt(x, c.cutoff_hz, c.sample_rate_hz);
  ASSERT_EQ(actual.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-6) << "sample " << i;
}

INSTANTIATE_TEST_SUITE_P(Series, ButterworthFiltfiltAgainstScipy,
                         ::testing::Values(FiltfiltCase{500, 6.0, 100.0},    // the default cut-off, 100 Hz
                                           FiltfiltCase{10, 6.0, 100.0},     // the shortest series: padlen + 1
                                           FiltfiltCase{11, 20.0, 100.0},
                                           FiltfiltCase{174, 0.5, 100.0},    // very low cut-off
                                           FiltfiltCase{300, 45.0, 100.0},   // close to Nyquist
                                           FiltfiltCase{1000, 6.0, 250.0}));

TEST(ButterworthFiltfilt, keeps_a_constant) {
  const std::vector<double> constant(50, 7.25);
  for (double v : butterworth_filtfilt(constant, 6.0, 100.0)) EXPECT_NEAR(v, 7.25, 1e-12);
}

struct BadFilterArguments {
  std::size_t samples;
  double cutoff_hz;
  double sample_rate_hz;
  const char* message;
};

class ButterworthFiltfiltRefuses : public ::testing::TestWithParam<BadFilterArguments> {};

TEST_P(ButterworthFiltfiltRefuses, bad_arguments_with_a_message_saying_what_was_expected) {
  const BadFilterArguments c = GetParam();
  const std::vector<double> x(c.samples, 1.0);
  try {
    butterworth_filtfilt(x, c.cutoff_hz, c.sample_rate_hz);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Arguments, ButterworthFiltfiltRefuses,
    ::testing::Values(BadFilterArguments{9, 6.0, 100.0, "9 samples; forward-backward filtering pads 9 samples at each "
                                                        "end and needs at least 10"},
                      BadFilterArguments{0, 6.0, 100.0, "0 samples"},
                      BadFilterArguments{100, 50.0, 100.0, "below the Nyquist frequency 50 Hz"},
                      BadFilterArguments{100, 0.0, 100.0, "must be above 0"},
                      BadFilterArguments{100, 6.0, 0.0, "sample rate must be a positive number of Hz, not 0"},
                      BadFilterArguments{100, 6.0, -100.0, "not -100"}));

// A trial with one segment whose DOF rows are `rows` (6 per frame), 100 Hz.
Trial one_segment_trial(std::vector<double> rows, double interval = 0.01) {
  Trial trial;
  UrpRecord urp;
  urp.segment = "RTH";
  urp.header_fields = "-3 -2";
  urp.rotation_vector = Eigen::Vector3d::Zero();
  urp.position = Eigen::Vector3d::Zero();
  DofRecord dof;
  dof.segment = "RTH";
  dof.header_fields = "-3 -2";
  dof.interval = interval;
  dof.third_field = 3.02;
  dof.rows = std::move(rows);
  trial.records.push_back(urp);
  trial.records.push_back(dof);
  return trial;
}

Eigen::Matrix3d dof_rotation(const DofRecord& dof, std::size_t n) {
  return rotation_matrix_from_vector(Eigen::Vector3d(dof.rows[6 * n], dof.rows[6 * n + 1], dof.rows[6 * n + 2]) *
                                     (pi / 180.0));
}

// A spin of 540 deg about a fixed oblique axis in 3 s (the rotation vector
// flips from +180 deg u to -180 deg u twice), with a 25 Hz wobble of 2 deg
// about another axis and 25 Hz jitter on the translation. Smoothed at 6 Hz,
// the result must be the analytic spin and the straight-line translation.
TEST(SmoothTrial, a_spin_through_180_degrees_and_beyond_is_smoothed_without_glitches) {
  const std::size_t frames = 300;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 3.0).normalized();
  const Eigen::Vector3d wobble_axis = Eigen::Vector3d(0.0, 1.0, -1.0).normalized();
  auto spin = [&](double t) { return Eigen::AngleAxisd(degrees_to_radians(180.0 * t), axis).toRotationMatrix(); };
  std::vector<double> rows;
  for (std::size_t n = 0; n < frames; ++n) {
    const double t = static_cast<double>(n) * 0.01;
    const double wobble = degrees_to_radians(2.0) * std::sin(2.0 * pi * 25.0 * t);
    const Eigen::Matrix3d r = spin(t) * Eigen::AngleAxisd(wobble, wobble_axis).toRotationMatrix();
    const Eigen::Vector3d theta = rotation_vector_from_matrix(r) * (180.0 / pi);
    rows.insert(rows.end(), {theta.x(), theta.y(), theta.z(), 1000.0 * t + 0.5 * std::sin(2.0 * pi * 25.0 * t),
                             -500.0, 80.0});
  }
  const Trial trial = one_segment_trial(rows);
  const Trial smoothed = smooth_trial(trial, 6.0);
  const auto& dof = std::get<DofRecord>(smoothed.records[1]);
  ASSERT_EQ(dof.frame_count(), frames);

  // The input does flip: consecutive rotation vectors that point in opposite directions.
  const auto& raw = std::get<DofRecord>(trial.records[1]);
  bool flips = false;
  for (std::size_t n = 1; n < frames; ++n) {
    const Eigen::Vector3d a(raw.rows[6 * n - 6], raw.rows[6 * n - 5], raw.rows[6 * n - 4]);
    const Eigen::Vector3d b(raw.rows[6 * n], raw.rows[6 * n + 1], raw.rows[6 * n + 2]);
    flips = flips || a.dot(b) < -100.0 * 100.0;
  }
  ASSERT_TRUE(flips);

  // Away from the ends (where filtfilt's odd padding and step initial
  // state leave a transient on any sloped signal, as scipy's does), the
  // result is the analytic spin; everywhere, it moves on without a jump.
  const std::size_t settle = 30;
  double worst_angle = 0.0, worst_step = 0.0;
  for (std::size_t n = 0; n < frames; ++n) {
    const double t = static_cast<double>(n) * 0.01;
    const Eigen::Vector3d theta(dof.rows[6 * n], dof.rows[6 * n + 1], dof.rows[6 * n + 2]);
    EXPECT_LE(theta.norm(), 180.0 + 1e-9) << "frame " << n << ": rotation vectors keep the angle in [0, 180]";
    if (n > 0) worst_step = std::max(worst_step, test::angle_between_degrees(dof_rotation(dof, n), dof_rotation(dof, n - 1)));
    if (n < settle || n + settle >= frames) continue;
    worst_angle = std::max(worst_angle, test::angle_between_degrees(dof_rotation(dof, n), spin(t)));
    EXPECT_NEAR(dof.rows[6 * n + 3], 1000.0 * t, 0.01) << "frame " << n;
    EXPECT_NEAR(dof.rows[6 * n + 4], -500.0, 1e-9);
    EXPECT_NEAR(dof.rows[6 * n + 5], 80.0, 1e-9);
  }
  // The 2 deg wobble at 25 Hz is attenuated by 1 / (1 + (25/6)^4) ~ 1/300.
  EXPECT_LT(worst_angle, 0.05);
  // The spin turns 1.8 deg a frame; a glitch at a flip would be a jump of up to 360 deg.
  EXPECT_LT(worst_step, 2.5);
}

TEST(SmoothTrial, filters_translations_with_butterworth_filtfilt_and_keeps_the_other_records) {
  const Trial example = example_trial();
  const Trial smoothed = smooth_trial(example, 6.0);
  ASSERT_EQ(smoothed.records.size(), example.records.size());
  EXPECT_EQ(smoothed.preamble, example.preamble);
  std::size_t dofs = 0;
  for (std::size_t i = 0; i < example.records.size(); ++i) {
    const auto* before = std::get_if<DofRecord>(&example.records[i]);
    const auto* after = std::get_if<DofRecord>(&smoothed.records[i]);
    ASSERT_EQ(before == nullptr, after == nullptr) << "record " << i;
    if (before == nullptr) continue;
    ++dofs;
    EXPECT_EQ(after->segment, before->segment);
    EXPECT_EQ(after->header_fields, before->header_fields);
    EXPECT_EQ(after->interval, before->interval);
    EXPECT_EQ(after->third_field, before->third_field);
    ASSERT_EQ(after->rows.size(), before->rows.size());
    for (std::size_t c = 3; c < 6; ++c) {
      std::vector<double> x(before->frame_count());
      for (std::size_t n = 0; n < x.size(); ++n) x[n] = before->rows[6 * n + c];
      const std::vector<double> y = butterworth_filtfilt(x, 6.0, 1.0 / before->interval);
      for (std::size_t n = 0; n < x.size(); ++n) EXPECT_EQ(after->rows[6 * n + c], y[n]);
    }
    // Walking rotations change little at 6 Hz: within a few degrees of the raw ones.
    for (std::size_t n = 0; n < before->frame_count(); ++n) {
      EXPECT_LT(test::angle_between_degrees(dof_rotation(*after, n), dof_rotation(*before, n)), 3.0)
          << before->segment << " frame " << n;
    }
  }
  EXPECT_EQ(dofs, 7u);
}

TEST(SmoothTrial, rotations_with_small_angles_match_filtering_the_components) {
  // Near the identity the quaternion's vector part is theta / 2 to first
  // order, so filtering the quaternion is filtering the rotation vector.
  std::vector<double> rows;
  const std::vector<double> x = test_series(200);
  for (double v : x) rows.insert(rows.end(), {0.01 * v, -0.005 * v, 0.002 * v, 0.0, 0.0, 0.0});
  const Trial smoothed = smooth_trial(one_segment_trial(rows), 6.0);
  const auto& dof = std::get<DofRecord>(smoothed.records[1]);
  std::vector<double> first(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) first[n] = 0.01 * x[n];
  const std::vector<double> expected = butterworth_filtfilt(first, 6.0, 100.0);
  for (std::size_t n = 0; n < x.size(); ++n) EXPECT_NEAR(dof.rows[6 * n], expected[n], 1e-4) << "frame " << n;
}

struct BadTrial {
  std::size_t frames;
  double interval;
  double cutoff_hz;
  const char* message;
};

class SmoothTrialRefuses : public ::testing::TestWithParam<BadTrial> {};

TEST_P(SmoothTrialRefuses, a_record_it_cannot_filter_naming_the_segment) {
  const BadTrial c = GetParam();
  const Trial trial = one_segment_trial(std::vector<double>(6 * c.frames, 1.0), c.interval);
  try {
    smooth_trial(trial, c.cutoff_hz);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Records, SmoothTrialRefuses,
    ::testing::Values(BadTrial{9, 0.01, 6.0, "!DOFRTH: 9 frames at 100 Hz: Butterworth filter: 9 samples"},
                      BadTrial{100, 0.0, 6.0, "!DOFRTH: the interval between frames is 0 s"},
                      BadTrial{100, 0.01, 60.0, "!DOFRTH: 100 frames at 100 Hz: Butterworth filter: the cut-off"}));

}  // namespace
}  // namespace vakhum
