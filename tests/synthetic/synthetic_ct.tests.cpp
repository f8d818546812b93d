// The synthetic CT against the tissue model it is made from (issue 9):
// Table 1's plan, HU of each tissue, partial volume at the analytic bone
// surface, the noise's statistics, determinism, and the frames of the two
// datasets against C_low->up and Table 3.
#include "vakhum/synthetic/synthetic_ct.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vakhum/imaging/volume_sampler.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/subject_tables.h"

namespace vakhum::synthetic {
namespace {

using V = Eigen::Vector3d;

/// A slab of dataset1 through the knee: `count` 1 mm slices from standing
/// height `top` down (fast enough for a unit test).
CtDatasetPlan knee_slab(double top, std::size_t count) {
  CtDatasetPlan plan = plan_ct_datasets({})[0];
  plan.slice_z.clear();
  for (std::size_t i = 0; i < count; ++i) {
    plan.slice_z.push_back(plan.standing_to_ct(V(0, top - static_cast<double>(count - 1 - i), 0)).z());
  }
  plan.sequences = {CtSequence{1, "slab", 1.0, 0, count}};
  return plan;
}

TEST(SyntheticCt, plans_table1_datasets) {
  for (const CtDatasetPlan& plan : plan_ct_datasets({})) {
    ASSERT_EQ(plan.sequences.size(), 3u);
    EXPECT_LE(plan.slice_z.back() - plan.slice_z.front(), 1000.0);  // Table 1's footnote
    EXPECT_DOUBLE_EQ(plan.sequences[0].thickness, 1.0);
    EXPECT_DOUBLE_EQ(plan.sequences[1].thickness, 3.0);
    EXPECT_DOUBLE_EQ(plan.sequences[2].thickness, 1.0);
    EXPECT_EQ(plan.columns, 256u);
    EXPECT_NEAR(plan.pixel_spacing, 1.6, 1e-12);
    std::size_t total = 0;
    for (const CtSequence& s : plan.sequences) total += s.slice_count;
    EXPECT_EQ(total, plan.slice_z.size());
    // Continuous: slices increase, and no step is more than 3 mm.
    for (std::size_t i = 1; i < plan.slice_z.size(); ++i) {
      EXPECT_GT(plan.slice_z[i], plan.slice_z[i - 1]);
      EXPECT_LT(plan.slice_z[i] - plan.slice_z[i - 1], 3.0 + 1e-3);
    }
  }
  EXPECT_EQ(plan_ct_datasets({.full_size = true})[0].columns, 512u);
}

TEST(SyntheticCt, gives_each_tissue_its_hu) {
  const auto lm = standing_landmarks();
  EXPECT_EQ(tissue_hu(V(0, 700, 300)), -1000);                           // air beside the thigh
  EXPECT_NEAR(tissue_hu(V(6, 680, 108)), 25, 0.5);                        // the femur's marrow, mid-shaft
  EXPECT_NEAR(tissue_hu(V(6, 680, 108 + 13.5 - 1.0)), 1900, 1);           // its cortex
  EXPECT_EQ(tissue_hu(V(6, 680, 108 + 40)), 40);                          // thigh muscle
  EXPECT_GT(tissue_hu(lm.at("RFH")), 500);                                 // the head's trabecular bone
  EXPECT_LT(tissue_hu(lm.at("RFH")), 600.001);
  EXPECT_EQ(tissue_hu(fiducials()[0].centre), 2500);                      // aluminium
}

TEST(SyntheticCt, averages_the_tissues_at_the_bone_surface) {
  // Partial volume: at the analytic surface of the femoral condyles the CT
  // reads about halfway between cortical bone and muscle; 2 mm inside or
  // outside it reads the tissue.
  const CtDatasetPlan plan = knee_slab(520, 40);
  const Volume ct = synthetic_ct(plan, {.noise_hu = 0});
  const VolumeSampler sampler(ct);
  std::size_t hint = 0;
  int checked = 0;
  for (double angle = 0; angle < 2 * M_PI; angle += M_PI / 12) {
    const V centre(-10, 500, 114);  // the lateral condyle
    const V u(std::cos(angle), 0, std::sin(angle));
    double t = 0;
    while (bone_distance(Bone::femur, Side::right, centre + (t + 0.01) * u) < 0 && t < 100) t += 0.01;
    const V surface = centre + t * u;
    if (std::abs(bone_distance(Bone::femur, Side::left, surface)) < 5) continue;
    const V outside = surface + 2.5 * u, inside = surface - 2.5 * u;
    if (bone_distance(Bone::tibia, Side::right, outside) < 3 || bone_distance(Bone::patella, Side::right, outside) < 3 ||
        bone_distance(Bone::femur, Side::right, outside) < 2) {
      continue;  // a joint space or a concavity
    }
    const auto hu = [&](const V& p) { return sampler.at(plan.standing_to_ct(p), hint); };
    const double cortical = tissue_hu(surface - 0.3 * u), soft = tissue_hu(outside);
    EXPECT_NEAR(hu(surface), 0.5 * (cortical + soft), 0.3 * (cortical - soft)) << angle;
    EXPECT_GT(hu(inside), 0.5 * (cortical + soft) * 0.0 + 100) << angle;
    EXPECT_LT(hu(outside), 0.5 * (cortical + soft) * 0.2) << angle;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(SyntheticCt, adds_seeded_gaussian_noise) {
  const CtDatasetPlan plan = knee_slab(500, 6);
  const Volume clean = synthetic_ct(plan, {.noise_hu = 0});
  const Volume noisy = synthetic_ct(plan, {.noise_hu = 15, .seed = 7});
  double sum = 0, squares = 0;
  for (std::size_t i = 0; i < clean.voxels.size(); ++i) {
    const double d = noisy.voxels[i] - clean.voxels[i];
    sum += d;
    squares += d * d;
  }
  const double n = static_cast<double>(clean.voxels.size());
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  EXPECT_NEAR(std::sqrt(squares / n), std::sqrt(15.0 * 15.0 + 2.0 / 12.0), 0.2);  // + rounding of both
  EXPECT_EQ(synthetic_ct(plan, {.noise_hu = 15, .seed = 7}).voxels, noisy.voxels);
  EXPECT_NE(synthetic_ct(plan, {.noise_hu = 15, .seed = 8}).voxels, noisy.voxels);
}

TEST(SyntheticCt, low_to_up_is_the_stated_rigid_motion_between_the_datasets) {
  const RigidTransform c = low_to_up();
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(2.5 * M_PI / 180, V::UnitZ()) *
                                    Eigen::AngleAxisd(-1.5 * M_PI / 180, V::UnitY()) *
                                    Eigen::AngleAxisd(3.0 * M_PI / 180, V::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(c.rotation.isApprox(expected, 1e-12));
  // A landmark palpated in both datasets: C carries the low one onto the up one.
  const auto plans = plan_ct_datasets({});
  const LandmarkTable up = palpated_landmarks(plans[0], Side::right);
  const LandmarkTable low = palpated_landmarks(plans[1], Side::right);
  int both = 0;
  for (const LandmarkRow& u : up.rows) {
    for (const LandmarkRow& l : low.rows) {
      if (u.name != l.name) continue;
      EXPECT_LT((c(l.position) - u.position).norm(), 1e-9) << u.name;
      ++both;
    }
  }
  EXPECT_GE(both, 5);  // the knee's landmarks
}

TEST(SyntheticCt, table3_takes_the_palpated_landmarks_to_the_standing_posture) {
  const auto plans = plan_ct_datasets({});
  const RegistrationTable table = subject_registration("subject901", plans);
  const auto standing = standing_landmarks();
  const LandmarkTable up = palpated_landmarks(plans[0], Side::left);
  const LandmarkTable low = palpated_landmarks(plans[1], Side::left);
  const auto check = [&](const LandmarkTable& t, const char* name, const char* segment) {
    for (const LandmarkRow& row : t.rows) {
      if (row.name != name) continue;
      const RigidTransform eq9 = ct_to_kinematics(table, "subject901", segment);  // Eq. 2 and Eq. 9
      EXPECT_LT((eq9(row.position) - standing.at(name)).norm(), 1e-9) << name;
      return;
    }
    ADD_FAILURE() << name << " not palpated";
  };
  check(up, "LGT", "left_thigh");
  check(up, "LAS", "pelvis");
  check(low, "LMM", "left_shank");
  check(low, "LCA", "left_foot");
}

}  // namespace
}  // namespace vakhum::synthetic
