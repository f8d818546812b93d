// The bones of VAKHUM subject S6 (../shared/reference/bones/vakhum_s6, in
// their CT frames as the guide ships them) registered with Table 3
// subject006 (guide §6.4, Eq. 9) must form a coherent right leg in the
// kinematics frame: y up, x anterior, z to the right (ERRATA.md).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>

#include "../test_support/skip.h"
#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/skeleton/bone_registration.h"

namespace vakhum {
namespace {

const std::filesystem::path bones_dir = std::filesystem::path(VAKHUM_REFERENCE_DIR) / "bones/vakhum_s6";

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

// The points within `band` mm of the lowest (low = true) or highest y.
std::vector<Eigen::Vector3d> end_of(const std::vector<Eigen::Vector3d>& points, bool low, double band) {
  double extreme = low ? INFINITY : -INFINITY;
  for (const auto& p : points) extreme = low ? std::min(extreme, p.y()) : std::max(extreme, p.y());
  std::vector<Eigen::Vector3d> end;
  for (const auto& p : points) {
    if (std::abs(p.y() - extreme) <= band) end.push_back(p);
  }
  return end;
}

Eigen::Vector3d long_axis(const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Vector3d c = centroid(points);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return solver.eigenvectors().col(2);  // the largest eigenvalue's
}

TEST(SkeletonConformance, s6_bones_with_table3_subject006_form_a_coherent_right_leg) {
  if (!std::filesystem::exists(bones_dir / "femur_r.stl")) {
    VAKHUM_SKIP_OR_FAIL("the reference bones are absent: " << bones_dir << " (../shared/reference)");
  }
  // Table 3 as typed into tests/data (guide §6.4).
  const RegistrationTable table = read_registration_table(std::filesystem::path(VAKHUM_TEST_DATA_DIR) / "table3.tsv");
  const std::vector<PosedBone> bones =
      register_bones(table, "subject006",
                     {bones_dir / "femur_r.stl", bones_dir / "tibia_r.stl", bones_dir / "patella_r.stl",
                      bones_dir / "talus_r.stl"});
  ASSERT_EQ(bones.size(), 4u);
  const auto& femur = bones[0].mesh.vertices;
  const auto& tibia = bones[1].mesh.vertices;
  const auto& patella = bones[2].mesh.vertices;
  const auto& talus = bones[3].mesh.vertices;
  EXPECT_EQ(bones[0].segment, "RTH");
  EXPECT_EQ(bones[1].segment, "RSH");
  EXPECT_EQ(bones[2].segment, "RTH");
  EXPECT_EQ(bones[3].segment, "RFO");

  const Eigen::Vector3d femur_c = centroid(femur), tibia_c = centroid(tibia), patella_c = centroid(patella),
                        talus_c = centroid(talus);
  // Knee gap: the closest approach of the tibia to the femur surface.
  const AabbTree femur_tree(femur, bones[0].mesh.triangles);
  double gap2 = INFINITY;
  for (const auto& p : end_of(tibia, false, 60.0)) gap2 = std::min(gap2, femur_tree.closest_point(p, gap2).squared_distance);
  const double knee_gap = std::sqrt(gap2);
  // Ankle gap: the closest approach of the talus to the tibia surface.
  const AabbTree tibia_tree(tibia, bones[1].mesh.triangles);
  gap2 = INFINITY;
  for (const auto& p : end_of(talus, false, 30.0)) gap2 = std::min(gap2, tibia_tree.closest_point(p, gap2).squared_distance);
  const double ankle_gap = std::sqrt(gap2);
  const Eigen::Vector3d distal_femur = centroid(end_of(femur, true, 40.0));
  const Eigen::Vector3d femoral_head = centroid(end_of(femur, false, 25.0));
  const Eigen::Vector3d axis = long_axis(femur);
  const double axis_angle = radians_to_degrees(std::acos(std::abs(axis.y())));
  const Eigen::Vector3d tibia_axis = long_axis(tibia);
  const double tibia_angle = radians_to_degrees(std::acos(std::abs(tibia_axis.y())));
  double tibia_low = INFINITY;
  for (const auto& p : tibia) tibia_low = std::min(tibia_low, p.y());

  std::printf("centroids (mm, kinematics frame): femur (%.1f %.1f %.1f) tibia (%.1f %.1f %.1f) "
              "patella (%.1f %.1f %.1f) talus (%.1f %.1f %.1f)\n",
              femur_c.x(), femur_c.y(), femur_c.z(), tibia_c.x(), tibia_c.y(), tibia_c.z(), patella_c.x(), patella_c.y(),
              patella_c.z(), talus_c.x(), talus_c.y(), talus_c.z());
  std::printf("knee gap %.2f mm, ankle gap %.2f mm; patella - distal femur (%.1f %.1f %.1f) mm; femur axis %.1f deg "
              "from y, tibia axis %.1f deg; tibia bottom (malleolus) y %.1f mm; femoral head (%.1f %.1f %.1f), "
              "distal femur (%.1f %.1f %.1f)\n",
              knee_gap, ankle_gap, patella_c.x() - distal_femur.x(), patella_c.y() - distal_femur.y(),
              patella_c.z() - distal_femur.z(), axis_angle, tibia_angle, tibia_low, femoral_head.x(),
              femoral_head.y(), femoral_head.z(), distal_femur.x(), distal_femur.y(), distal_femur.z());

  EXPECT_GT(femur_c.y(), tibia_c.y() + 200.0);  // femur above the tibia
  EXPECT_GT(knee_gap, 0.0);   // closest approach of the condyles and the plateau:
  EXPECT_LT(knee_gap, 10.0);  // no more than a few mm of cartilage
  EXPECT_GT(patella_c.x(), distal_femur.x() + 10.0);  // patella in front of the knee
  EXPECT_LT(std::abs(patella_c.y() - distal_femur.y()), 80.0);
  EXPECT_LT(talus_c.y(), tibia_c.y() - 150.0);  // talus below the tibia
  EXPECT_LT(talus_c.y(), tibia_low + 30.0);  // the talus sits in the mortise, its body below the plafond
  EXPECT_GT(ankle_gap, 0.0);
  EXPECT_LT(ankle_gap, 10.0);
  EXPECT_LT(axis_angle, 15.0);   // leg roughly vertical
  EXPECT_LT(tibia_angle, 15.0);
  EXPECT_GT(femoral_head.z(), 0.0);
}

}  // namespace
}  // namespace vakhum
