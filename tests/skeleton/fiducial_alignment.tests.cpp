// align_fiducials_low_to_up against a known C_low->up: balls in any order,
// some seen by one dataset only, noise on the centres; and the layouts that
// cannot give C (too few, on one line, symmetric, mirrored).
#include "vakhum/skeleton/fiducial_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

std::vector<Fiducial> balls(const std::vector<Eigen::Vector3d>& centres) {
  std::vector<Fiducial> out;
  for (const auto& c : centres) out.push_back({out.size() + 1, c, 2.5, 2500, 40});
  return out;
}

// The true C_low->up: 3.7 degrees about a tilted axis, tens of mm.
RigidTransform true_low_to_up() {
  RigidTransform c;
  c.rotation = Eigen::AngleAxisd(3.7 / degrees_per_radian, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  c.translation = {12.5, -31.0, 47.25};
  return c;
}

// Knee balls of the up dataset, CT frame (the knee is some 450 mm below the
// crest): 8 balls on the femoral condyles and the tibial plateau, over the
// 100 mm both datasets cover.
std::vector<Eigen::Vector3d> knee_balls_up() {
  return {{-115, 20, -440}, {-30, -25, -445}, {-70, 40, -470},  {-110, -30, -490},
          {-25, 15, -500},  {-95, 25, -530},  {-45, -35, -545}, {-65, 0, -520}};
}

std::string error_of(const std::vector<Fiducial>& low, const std::vector<Fiducial>& up) {
  try {
    align_fiducials_low_to_up(low, up);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// One trial: the knee balls seen from the low frame with noise of `rms` mm
// per ball, shuffled, an extra ball in each list. Returns the rotation
// error (degrees) and the largest displacement error over the knee (mm).
std::pair<double, double> noisy_trial(std::mt19937& random, double rms, bool check_pairs) {
  const RigidTransform c = true_low_to_up();
  const RigidTransform up_to_low = inverse(c);
  std::vector<Eigen::Vector3d> up = knee_balls_up();
  std::normal_distribution<double> noise(0.0, rms / std::sqrt(3.0));
  std::vector<Eigen::Vector3d> low;
  for (const auto& p : up) low.push_back(up_to_low(p) + Eigen::Vector3d(noise(random), noise(random), noise(random)));
  // An extra ball in each list: one seen only in the up dataset (thigh), one only in the low (shank).
  up.push_back({-70.0, 0.0, -380.0});
  low.push_back(up_to_low({-66.0, 12.0, -620.0}));
  std::vector<std::size_t> order(low.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), random);
  std::vector<Eigen::Vector3d> shuffled;
  for (const std::size_t i : order) shuffled.push_back(low[i]);

  const FiducialAlignment fit = align_fiducials_low_to_up(balls(shuffled), balls(up));
  const std::size_t n = knee_balls_up().size();
  if (check_pairs) {
    EXPECT_EQ(fit.pairs.size(), n);
    for (const auto& pair : fit.pairs) EXPECT_EQ(order[pair.low], pair.up);  // the right ball
    EXPECT_EQ(fit.unmatched_up, std::vector<std::size_t>{n});
    EXPECT_EQ(fit.unmatched_low.size(), 1u);
    if (fit.unmatched_low.size() == 1) {
      EXPECT_EQ(order[fit.unmatched_low[0]], n);
    }
    double sum = 0;
    for (const auto& pair : fit.pairs) sum += pair.residual * pair.residual;
    EXPECT_NEAR(fit.rms, std::sqrt(sum / static_cast<double>(n)), 1e-12);
    EXPECT_GT(fit.rms, 0.0);
  }
  const double angle = Eigen::AngleAxisd(fit.low_to_up.rotation * c.rotation.transpose()).angle() * degrees_per_radian;
  double worst = 0;  // displacement error over the knee region both datasets cover
  for (double x = -110; x <= -30; x += 20) {
    for (double y = -40; y <= 40; y += 20) {
      for (double z = -540; z <= -440; z += 25) {
        const Eigen::Vector3d p_low = up_to_low({x, y, z});
        worst = std::max(worst, (fit.low_to_up(p_low) - c(p_low)).norm());
      }
    }
  }
  return {angle, worst};
}

// The goal (issue 9): C within 0.05 degrees and 0.1 mm with 0.1 mm of
// noise on the centres. That is a mean: the error of a least-squares
// rotation from n balls at distance rho from their centroid is about
// sigma / (rho sqrt(n)), so single trials scatter around it.
TEST(AlignFiducials, recovers_c_within_0_05_degrees_and_0_1_mm_from_shuffled_noisy_balls_with_extras) {
  std::mt19937 random(2024);
  const int trials = 200;
  std::vector<double> angles, displacements;
  for (int t = 0; t < trials; ++t) {
    const auto [angle, worst] = noisy_trial(random, 0.1, t == 0);
    angles.push_back(angle);
    displacements.push_back(worst);
  }
  const auto mean = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  std::sort(angles.begin(), angles.end());
  std::sort(displacements.begin(), displacements.end());
  std::printf(
      "0.1 mm noise, %d trials: rotation error mean %.4f deg (95th percentile %.4f), largest displacement "
      "in the knee mean %.4f mm (95th percentile %.4f)\n",
      trials, mean(angles), angles[trials * 95 / 100], mean(displacements), displacements[trials * 95 / 100]);
  EXPECT_LE(mean(angles), 0.05);
  EXPECT_LE(mean(displacements), 0.1);
  // With the centre errors ct fiducials reaches (at most 0.04 mm RMS in 1 mm slices) every trial meets the goal.
  double worst_angle = 0, worst_displacement = 0;
  for (int t = 0; t < trials; ++t) {
    const auto [angle, worst] = noisy_trial(random, 0.04, false);
    worst_angle = std::max(worst_angle, angle);
    worst_displacement = std::max(worst_displacement, worst);
  }
  std::printf("0.04 mm noise, %d trials: worst rotation error %.4f deg, worst displacement %.4f mm\n", trials,
              worst_angle, worst_displacement);
  EXPECT_LE(worst_angle, 0.05);
  EXPECT_LE(worst_displacement, 0.1);
}

TEST(AlignFiducials, exact_balls_give_c_to_rounding) {
  const RigidTransform c = true_low_to_up();
  const std::vector<Eigen::Vector3d> up = knee_balls_up();
  std::vector<Eigen::Vector3d> low;
  for (const auto& p : up) low.push_back(inverse(c)(p));
  const FiducialAlignment fit = align_fiducials_low_to_up(balls(low), balls(up));
  EXPECT_LT((fit.low_to_up.rotation - c.rotation).norm(), 1e-12);
  EXPECT_LT((fit.low_to_up.translation - c.translation).norm(), 1e-9);
  EXPECT_LT(fit.rms, 1e-9);
}

TEST(AlignFiducials, fewer_than_three_balls_are_refused) {
  const std::vector<Eigen::Vector3d> up = knee_balls_up();
  const std::string two = error_of(balls({up[0], up[1]}), balls(up));
  EXPECT_NE(two.find("the low dataset has 2 fiducial ball(s)"), std::string::npos) << two;
  // Two balls in common, the others elsewhere.
  const std::string apart = error_of(balls({up[0], up[1], {300, 300, 300}, {-300, 250, 100}}), balls(up));
  EXPECT_NE(apart.find("no 3 balls of one dataset are placed as 3 of the other"), std::string::npos) << apart;
  EXPECT_NE(apart.find("at least 3 balls seen by both datasets"), std::string::npos) << apart;
}

TEST(AlignFiducials, balls_on_one_line_are_refused) {
  const Eigen::Vector3d a(-80, 0, -450), u = Eigen::Vector3d(0.2, 0.1, -1).normalized();
  const std::vector<Eigen::Vector3d> up = {a, a + 17 * u, a + 41 * u, a + 88 * u};
  std::vector<Eigen::Vector3d> low;
  for (const auto& p : up) low.push_back(inverse(true_low_to_up())(p));
  const std::string message = error_of(balls(low), balls(up));
  EXPECT_NE(message.find("they lie on one line"), std::string::npos) << message;
}

TEST(AlignFiducials, a_symmetric_layout_is_ambiguous) {
  // The corners of a 40 x 60 mm rectangle: a half turn maps it onto itself.
  const std::vector<Eigen::Vector3d> up = {{0, 0, -450}, {40, 0, -450}, {40, 60, -450}, {0, 60, -450}};
  std::vector<Eigen::Vector3d> low;
  for (const auto& p : up) low.push_back(inverse(true_low_to_up())(p));
  const std::string message = error_of(balls(low), balls(up));
  EXPECT_NE(message.find("the balls match in more than one way"), std::string::npos) << message;
  // A fifth ball off the symmetry decides.
  std::vector<Eigen::Vector3d> up5 = up, low5 = low;
  up5.push_back({13, 21, -470});
  low5.push_back(inverse(true_low_to_up())(up5.back()));
  EXPECT_EQ(align_fiducials_low_to_up(balls(low5), balls(up5)).pairs.size(), 5u);
}

TEST(AlignFiducials, a_mirror_image_has_the_distances_but_no_rotation) {
  const std::vector<Eigen::Vector3d> up = knee_balls_up();
  std::vector<Eigen::Vector3d> low;
  for (const auto& p : up) low.push_back({-p.x(), p.y(), p.z()});
  const std::string message = error_of(balls(low), balls(up));
  EXPECT_NE(message.find("8 balls agree in their distances (within 1 mm), but no rotation and translation maps them"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("a mirror image"), std::string::npos) << message;
}

}  // namespace
}  // namespace vakhum
