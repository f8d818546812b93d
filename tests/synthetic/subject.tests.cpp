// The procedures of chapters III, V and VI on the synthetic subject, each
// against the construction's truth (issue 9 §4): the bone surface from the
// CT against the analytic surface, the fiducial centres, C_low->up from the
// balls, the joint angles of the noise-free trial, the stance foot's slide.
#include "vakhum/synthetic/write_subject.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vakhum/imaging/find_fiducials.h"
#include "vakhum/imaging/isosurface.h"
#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/skeleton/fiducial_alignment.h"
#include "vakhum/surface/component_selection.h"
#include "vakhum/synthetic/anatomy.h"

namespace vakhum::synthetic {
namespace {

using V = Eigen::Vector3d;

/// `count` 1 mm slices of a dataset from standing height `top` down: the
/// knee, which both datasets cover.
CtDatasetPlan slab(int dataset, double top, std::size_t count) {
  CtDatasetPlan plan = plan_ct_datasets({})[static_cast<std::size_t>(dataset - 1)];
  const double z_top = plan.standing_to_ct(V(0, top, 0)).z();
  plan.slice_z.clear();
  for (std::size_t i = 0; i < count; ++i) plan.slice_z.push_back(z_top - static_cast<double>(count - 1 - i));
  plan.sequences = {CtSequence{1, "slab", 1.0, 0, count}};
  return plan;
}

struct KneeScans {
  CtDatasetPlan up = slab(1, 585, 200), low = slab(2, 585, 200);
  Volume up_ct = synthetic_ct(up, {}), low_ct = synthetic_ct(low, {});
  FiducialScan up_balls = find_fiducials(up_ct), low_balls = find_fiducials(low_ct);
};

const KneeScans& knee_scans() {
  static const KneeScans scans;
  return scans;
}

TEST(SyntheticSubject, ct_fiducials_finds_every_knee_ball_within_0_2_mm) {
  const KneeScans& s = knee_scans();
  for (const auto& [plan, scan] : {std::pair{&s.up, &s.up_balls}, std::pair{&s.low, &s.low_balls}}) {
    const FiducialScan& found = *scan;
    std::size_t expected = 0;
    for (const FiducialBall& ball : fiducials()) {
      const V truth = plan->standing_to_ct(ball.centre);
      if (truth.z() < plan->slice_z.front() + 4 || truth.z() > plan->slice_z.back() - 4) continue;
      ++expected;
      double nearest = 1e9;
      for (const Fiducial& f : found.fiducials) nearest = std::min(nearest, (f.centre - truth).norm());
      EXPECT_LT(nearest, 0.2) << ball.name << " in dataset" << plan->number;
    }
    EXPECT_EQ(found.fiducials.size(), expected);
    EXPECT_GE(expected, 8u);
  }
}

TEST(SyntheticSubject, skeleton_align_recovers_low_to_up) {
  const KneeScans& s = knee_scans();
  const FiducialAlignment found = align_fiducials_low_to_up(s.low_balls.fiducials, s.up_balls.fiducials);
  const RigidTransform truth = low_to_up();
  EXPECT_LT(Eigen::AngleAxisd(found.low_to_up.rotation.transpose() * truth.rotation).angle() * 180 / M_PI, 0.05);
  for (const FiducialPair& pair : found.pairs) {
    const V p = s.low_balls.fiducials[pair.low].centre;
    EXPECT_LT((found.low_to_up(p) - truth(p)).norm(), 0.1);
  }
  EXPECT_GE(found.pairs.size(), 8u);
}

TEST(SyntheticSubject, ct_surface_lies_within_one_voxel_diagonal_of_the_analytic_femur) {
  const KneeScans& s = knee_scans();
  Volume ct = s.up_ct;
  erase_fiducials(ct, s.up);
  const TriMesh femur =
      seeded_component(isosurface(ct, 250), s.up.standing_to_ct(interior_point(Bone::femur, Side::right) + V(-10, -383, 29))).mesh;  // the lateral condyle
  const RigidTransform ct_to_standing = inverse(s.up.standing_to_ct);
  const double diagonal = std::sqrt(1.6 * 1.6 * 2 + 1.0);
  double worst = 0;
  V worst_at = V::Zero();
  std::size_t checked = 0;
  for (const V& v : femur.vertices) {
    // The condyles only: the slab's top cuts the shaft and opens its marrow
    // canal, whose wall then belongs to the outer surface.
    if (ct_to_standing(v).y() > 555) continue;
    const double d = std::abs(bone_distance(Bone::femur, Side::right, ct_to_standing(v)));
    if (d > worst) {
      worst = d;
      worst_at = ct_to_standing(v);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, diagonal) << "at " << worst_at.transpose() << " (standing frame)";
}

TEST(SyntheticSubject, pgd_angles_recovers_the_exact_walking_trials_curves_within_0_01_deg) {
  GaitOptions options;
  options.duration_s = 2.2;
  options.noise_mm = 0;
  const GaitTrial walking = generate_gait_trial(standing_subject(), options);
  const JointAngles angles = joint_angles(walking.trial, {Side::right, Side::left});
  ASSERT_EQ(angles.series.size(), 6u);
  double worst = 0;
  for (const JointAngleSeries& series : angles.series) {
    const auto& truth = walking.truth.joint_angles[static_cast<std::size_t>(series.side)]
                                                  [static_cast<std::size_t>(series.joint)];
    ASSERT_EQ(series.flexion.size(), truth.size());
    for (std::size_t f = 0; f < truth.size(); ++f) {
      worst = std::max({worst, std::abs(series.flexion[f] - truth[f].x()), std::abs(series.adduction[f] - truth[f].y()),
                        std::abs(series.rotation[f] - truth[f].z())});
    }
  }
  EXPECT_LT(worst, 0.01);
}

TEST(SyntheticSubject, the_stance_foot_slides_less_than_2_cm) {
  GaitOptions options;
  options.duration_s = 3.3;  // the subject's walking trial, with its marker noise
  const StandingSubject subject = standing_subject();
  const GaitTrial walking = generate_gait_trial(subject, options);
  const GaitTruth& truth = walking.truth;
  for (Side side : {Side::right, Side::left}) {
    const std::size_t s = static_cast<std::size_t>(side);
    const std::size_t foot = side == Side::right ? 3 : 6;  // RFO, LFO in segment_codes order
    const DofRecord* dof = find_dof(walking.trial, segment_codes[foot]);
    ASSERT_NE(dof, nullptr);
    const RigidTransform anatomical_to_technical = inverse(truth.technical_to_anatomical[foot]);
    double worst = 0;
    for (const FootContact contact : {FootContact::heel, FootContact::toe}) {
      const V point = anatomical_to_technical(contact == FootContact::heel ? truth.heel_in_foot[s] : truth.toe_in_foot[s]);
      V start = V::Zero();
      bool in_contact = false;
      for (std::size_t f = 0; f < truth.frame_count; ++f) {
        if (truth.contact[s][f] != contact) {
          in_contact = false;
          continue;
        }
        const V world = technical_to_global(&dof->rows[6 * f])(point);
        if (!in_contact) start = world;
        in_contact = true;
        worst = std::max(worst, (world - start).norm());
      }
    }
    EXPECT_LT(worst, 20.0) << (side == Side::right ? "right" : "left");
  }
}

}  // namespace
}  // namespace vakhum::synthetic
