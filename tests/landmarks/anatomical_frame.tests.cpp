#include "vakhum/landmarks/anatomical_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>

#include "guide_tables.h"
#include "vakhum/geometry/axis_rotation.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/reframe.h"

namespace vakhum {
namespace {

const LandmarkRow& row_named(const LandmarkTable& table, const std::string& name, int body, int status = no_status) {
  const auto it = std::find_if(table.rows.begin(), table.rows.end(), [&](const LandmarkRow& r) {
    return r.name == name && r.body == body && (status == no_status || r.status == status);
  });
  if (it == table.rows.end()) throw std::logic_error("test table lacks " + name);
  return *it;
}

LandmarkTable without(LandmarkTable table, const std::string& name) {
  table.rows.erase(std::remove_if(table.rows.begin(), table.rows.end(), [&](const LandmarkRow& r) { return r.name == name; }),
                   table.rows.end());
  return table;
}

LandmarkRow& mutable_row(LandmarkTable& table, const std::string& name) {
  return *std::find_if(table.rows.begin(), table.rows.end(), [&](const LandmarkRow& r) { return r.name == name; });
}

std::string input_error_of(const LandmarkTable& table, Protocol protocol) {
  try {
    anatomical_frames(table, protocol);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

TEST(AnatomicalFrame, eq_10_to_12_builds_x_normal_to_the_plane_and_y_across_r) {
  // P1, P2, P3 in the z = 0 plane, counter-clockwise seen from +z: X = +z.
  const std::array<Eigen::Vector3d, 5> p = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0),
                                            Eigen::Vector3d(10, 5, 0), Eigen::Vector3d(0, 0, 0),
                                            Eigen::Vector3d(0, 7, 0)};
  const Eigen::Matrix3d rot = anatomical_rotation(p, Eigen::Matrix3d::Identity(), "test");
  EXPECT_TRUE(rot.col(0).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(rot.col(1).isApprox(Eigen::Vector3d(-1, 0, 0)));  // Y = X x R, R = +y
  EXPECT_TRUE(rot.col(2).isApprox(Eigen::Vector3d(0, -1, 0)));  // Z = X x Y
  // Rot+ multiplies on the right: Rot_AF = Rot15 * Rot+.
  const Eigen::Matrix3d plus = rotation_about_x(-3.14159265358979323846 / 2);
  EXPECT_TRUE(anatomical_rotation(p, plus, "test").isApprox(rot * plus));
  // X is normalised even though A and B are not orthogonal (ERRATA).
  const std::array<Eigen::Vector3d, 5> skew = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0),
                                               Eigen::Vector3d(20, 1, 0), Eigen::Vector3d(0, 0, 0),
                                               Eigen::Vector3d(3, 7, 1)};
  const Eigen::Matrix3d r2 = anatomical_rotation(skew, Eigen::Matrix3d::Identity(), "test");
  EXPECT_NEAR((r2.transpose() * r2 - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r2.determinant(), 1.0, 1e-14);
}

TEST(AnatomicalFrame, table_6_reframed_reproduces_table_7_for_all_78_landmarks) {
  const LandmarkTable table6 = test::guide_table(6);
  const LandmarkTable table7 = test::guide_table(7);
  ASSERT_EQ(table6.rows.size(), 78u);
  ASSERT_EQ(table7.rows.size(), 78u);
  ASSERT_EQ(infer_protocol(table6), Protocol::virtual_palpation);
  const LandmarkTable ours = reframe_landmarks(table6, Protocol::virtual_palpation);
  ASSERT_EQ(ours.rows.size(), 78u);
  std::map<int, double> worst_by_body;
  for (std::size_t i = 0; i < ours.rows.size(); ++i) {
    const LandmarkRow& got = ours.rows[i];
    const LandmarkRow& printed = table7.rows[i];
    ASSERT_EQ(got.number, printed.number);
    ASSERT_EQ(got.name, printed.name);
    ASSERT_EQ(got.body, printed.body);
    const double error = (got.position - printed.position).cwiseAbs().maxCoeff();
    worst_by_body[got.body] = std::max(worst_by_body[got.body], error);
    EXPECT_LT(error, 0.002) << "N=" << got.number << " " << got.name << ": ours " << got.position.transpose()
                            << ", Table 7 " << printed.position.transpose();
  }
  for (const auto& [body, error] : worst_by_body) {
    std::printf("  body %d: max |ours - Table 7| = %.6f mm\n", body, error);
  }
}

TEST(AnatomicalFrame, patella_frames_put_p1_p2_in_the_x0_plane_and_p3_on_the_y_axis) {
  const LandmarkTable ours = reframe_landmarks(test::guide_table(6), Protocol::virtual_palpation);
  for (const auto& [side, body] : {std::pair{std::string("R"), 5}, std::pair{std::string("L"), 9}}) {
    const Eigen::Vector3d p1 = row_named(ours, side + "P1", body).position;
    const Eigen::Vector3d p2 = row_named(ours, side + "P2", body).position;
    const Eigen::Vector3d p3 = row_named(ours, side + "P3", body).position;
    EXPECT_NEAR(p1.x(), 0.0, 1e-9);
    EXPECT_NEAR(p2.x(), 0.0, 1e-9);
    EXPECT_NEAR((p1 + p2).norm(), 0.0, 1e-9);  // symmetric about the origin
    EXPECT_NEAR(p3.x(), 0.0, 1e-9);
    EXPECT_NEAR(p3.z(), 0.0, 1e-9);
    EXPECT_GT(p3.y(), 0.0);
    EXPECT_GT(p1.z(), 0.0) << side;  // Table 7: RP1 and LP1 both at z > 0
  }
}

TEST(AnatomicalFrame, table_4_frames_are_orthonormal_and_right_handed) {
  const LandmarkTable table4 = test::guide_table(4);
  ASSERT_EQ(infer_protocol(table4), Protocol::manual_palpation);
  const auto frames = anatomical_frames(table4, Protocol::manual_palpation);
  ASSERT_EQ(frames.size(), 7u);
  const std::vector<std::string> segments = {"IPELVI", "RTHIGH", "RSHANK", "RFOOT_", "LTHIGH", "LSHANK", "LFOOT_"};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Matrix3d& r = frames[i].anatomical_to_table.rotation;
    EXPECT_EQ(frames[i].segment, segments[i]);
    EXPECT_EQ(frames[i].body, static_cast<int>(i) + 1);
    EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << frames[i].segment;
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << frames[i].segment;
    EXPECT_TRUE(r.col(0).cross(r.col(1)).isApprox(r.col(2), 1e-12)) << frames[i].segment;
  }
  // Origins: mid(RAS,LAS), MI of the epicondyles, MI of the malleoli, CA.
  EXPECT_TRUE(frames[0].anatomical_to_table.translation.isApprox(
      0.5 * (row_named(table4, "RAS", 1).position + row_named(table4, "LAS", 1).position)));
  EXPECT_TRUE(frames[1].anatomical_to_table.translation.isApprox(Eigen::Vector3d(280.25, 39.3, 73.7)));
  EXPECT_TRUE(frames[2].anatomical_to_table.translation.isApprox(Eigen::Vector3d(318.6, 5.15, 104.5)));
  EXPECT_TRUE(frames[3].anatomical_to_table.translation.isApprox(Eigen::Vector3d(119.4, 121.6, 84.2)));
}

TEST(AnatomicalFrame, table_4_reexpressed_puts_each_recipe_landmark_where_the_frame_convention_says) {
  const LandmarkTable table4 = test::guide_table(4);
  const LandmarkTable table5 = reframe_landmarks(table4, Protocol::manual_palpation);
  ASSERT_EQ(table5.rows.size(), table4.rows.size());
  EXPECT_TRUE(table5.has_status);
  const auto at = [&](const std::string& name, int body, int status = no_status) {
    return row_named(table5, name, body, status).position;
  };
  constexpr double tol = 1e-9;
  // Pelvis: RAS, LAS on the z axis, symmetric, RAS to the right (+z); MSA in
  // the quasi-transverse plane y = 0, behind (x < 0).
  const double half_width = 0.5 * (row_named(table4, "RAS", 1).position - row_named(table4, "LAS", 1).position).norm();
  EXPECT_NEAR(at("RAS", 1).x(), 0.0, tol);
  EXPECT_NEAR(at("RAS", 1).y(), 0.0, tol);
  EXPECT_NEAR(at("RAS", 1).z(), half_width, tol);
  EXPECT_NEAR(at("LAS", 1).z(), -half_width, tol);
  EXPECT_NEAR(at("MSA", 1).y(), 0.0, 1e-6);
  EXPECT_LT(at("MSA", 1).x(), -100.0);
  // Right thigh: LE, ME in x = 0, LE lateral (+z); MI at the origin; the
  // status-2 RAC (not the pelvis's RAC) on the +y axis.
  EXPECT_NEAR(at("RLE", 2).x(), 0.0, tol);
  EXPECT_NEAR(at("RME", 2).x(), 0.0, tol);
  EXPECT_GT(at("RLE", 2).z(), 40.0);
  EXPECT_NEAR(at("RMI", 2).norm(), 0.0, 1e-6);
  const Eigen::Vector3d rac = at("RAC", 2, 2);
  EXPECT_NEAR(rac.x(), 0.0, tol);
  EXPECT_NEAR(rac.z(), 0.0, tol);
  EXPECT_GT(rac.y(), 400.0);
  // Left thigh: LLE lateral is -z (z points to the subject's right).
  EXPECT_LT(at("LLE", 5).z(), -40.0);
  EXPECT_GT(at("LME", 5).z(), 40.0);
  EXPECT_GT(at("LAC", 5, 2).y(), 400.0);
  // Right shank: malleoli, HF in x = 0, MI at the origin, TT in z = 0, above.
  EXPECT_NEAR(at("RLM", 3).x(), 0.0, tol);
  EXPECT_NEAR(at("RHF", 3).x(), 0.0, tol);
  EXPECT_GT(at("RLM", 3).z(), 0.0);
  EXPECT_NEAR(at("RTT", 3).z(), 0.0, tol);
  EXPECT_GT(at("RTT", 3).y(), 300.0);
  // Right foot: VM, FM, CA in y = 0, CA at the origin, SM in z = 0, forward.
  EXPECT_NEAR(at("RVM", 4).y(), 0.0, tol);
  EXPECT_NEAR(at("RFM", 4).y(), 0.0, tol);
  EXPECT_NEAR(at("RCA", 4).norm(), 0.0, tol);
  EXPECT_NEAR(at("RSM", 4).z(), 0.0, tol);
  EXPECT_GT(at("RSM", 4).x(), 100.0);
  EXPECT_GT(at("RVM", 4).z(), 0.0);  // fifth metatarsal lateral
  EXPECT_LT(at("LVM", 7).z(), 0.0);
}

TEST(AnatomicalFrame, the_thigh_uses_fh_under_virtual_palpation_and_ac_under_manual) {
  const auto& virtual_thigh = frame_recipes(Protocol::virtual_palpation)[1];
  const auto& manual_thigh = frame_recipes(Protocol::manual_palpation)[1];
  EXPECT_EQ(virtual_thigh.points[2].landmark, "RFH");
  EXPECT_FALSE(virtual_thigh.points[2].neighbour);
  EXPECT_EQ(manual_thigh.points[2].landmark, "RAC");
  EXPECT_TRUE(manual_thigh.points[2].neighbour);
  // Without its status-2 AC the manual thigh cannot be built, even though
  // the pelvis still has an RAC.
  LandmarkTable table4 = test::guide_table(4);
  table4.rows.erase(std::remove_if(table4.rows.begin(), table4.rows.end(),
                                   [](const LandmarkRow& r) { return r.name == "RAC" && r.status == 2; }),
                    table4.rows.end());
  const std::string message = input_error_of(table4, Protocol::manual_palpation);
  EXPECT_NE(message.find("right thigh"), std::string::npos) << message;
  EXPECT_NE(message.find("RAC"), std::string::npos) << message;
}

TEST(AnatomicalFrame, midpoints_are_computed_when_the_table_lacks_them) {
  const LandmarkTable table4 = test::guide_table(4);
  const auto with = anatomical_frames(table4, Protocol::manual_palpation);
  const auto without_mid = anatomical_frames(without(without(table4, "MSA"), "RMI"), Protocol::manual_palpation);
  for (std::size_t i = 0; i < with.size(); ++i) {
    EXPECT_TRUE(with[i].anatomical_to_table.rotation.isApprox(without_mid[i].anatomical_to_table.rotation, 1e-6));
    EXPECT_TRUE(with[i].anatomical_to_table.translation.isApprox(without_mid[i].anatomical_to_table.translation, 1e-6));
  }
}

TEST(AnatomicalFrame, a_missing_landmark_names_the_segment_and_the_landmark) {
  const LandmarkTable table6 = test::guide_table(6);
  std::string message = input_error_of(without(table6, "RPS"), Protocol::virtual_palpation);
  EXPECT_NE(message.find("pelvis"), std::string::npos) << message;
  EXPECT_NE(message.find("RPS"), std::string::npos) << message;
  message = input_error_of(without(table6, "LHF"), Protocol::virtual_palpation);
  EXPECT_NE(message.find("left shank"), std::string::npos) << message;
  EXPECT_NE(message.find("LHF"), std::string::npos) << message;
  message = input_error_of(without(table6, "RP3"), Protocol::virtual_palpation);
  EXPECT_NE(message.find("right patella"), std::string::npos) << message;
  EXPECT_NE(message.find("RP3"), std::string::npos) << message;
}

TEST(AnatomicalFrame, coincident_landmarks_name_the_segment_and_the_landmarks) {
  LandmarkTable table6 = test::guide_table(6);
  mutable_row(table6, "RME").position = mutable_row(table6, "RLE").position;
  const std::string message = input_error_of(table6, Protocol::virtual_palpation);
  EXPECT_NE(message.find("right thigh"), std::string::npos) << message;
  EXPECT_NE(message.find("RLE"), std::string::npos) << message;
  EXPECT_NE(message.find("RME"), std::string::npos) << message;
  EXPECT_NE(message.find("coincide"), std::string::npos) << message;
}

TEST(AnatomicalFrame, collinear_landmarks_name_the_segment_and_the_landmarks) {
  LandmarkTable table6 = test::guide_table(6);
  const Eigen::Vector3d vm = mutable_row(table6, "LVM").position, fm = mutable_row(table6, "LFM").position;
  mutable_row(table6, "LCA").position = vm + 2.5 * (vm - fm);
  const std::string message = input_error_of(table6, Protocol::virtual_palpation);
  EXPECT_NE(message.find("left foot"), std::string::npos) << message;
  EXPECT_NE(message.find("LCA"), std::string::npos) << message;
  EXPECT_NE(message.find("collinear"), std::string::npos) << message;
}

TEST(AnatomicalFrame, protocol_is_inferred_from_the_layout_and_ambiguity_is_an_error) {
  EXPECT_EQ(infer_protocol(test::guide_table(6)), Protocol::virtual_palpation);
  EXPECT_EQ(infer_protocol(test::guide_table(7)), Protocol::virtual_palpation);
  EXPECT_EQ(infer_protocol(test::guide_table(4)), Protocol::manual_palpation);
  EXPECT_EQ(infer_protocol(test::guide_table(8)), Protocol::manual_palpation);
  LandmarkTable with_status = test::guide_table(6);
  with_status.has_status = true;
  EXPECT_THROW(infer_protocol(with_status), InputError);
  LandmarkTable seven_bodies = test::guide_table(4);
  seven_bodies.has_status = false;
  EXPECT_THROW(infer_protocol(seven_bodies), InputError);
}

}  // namespace
}  // namespace vakhum
