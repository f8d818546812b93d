// Joint angles (kinematics/joint_angles.h) against trials whose angles are
// known by construction, against scipy's Euler decomposition, and on the
// bundled example trial.
#include "vakhum/kinematics/joint_angles.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/skip.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/jcs_angles.h"
#include "vakhum/kinematics/joint_angles_csv.h"
#include "vakhum/kinematics/joint_angles_file.h"
#include "vakhum/kinematics/joint_angles_storage.h"
#include "vakhum/kinematics/segment_anatomical_frame.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

// The note's elementary rotations, written here from their definition.
Eigen::Matrix3d rz(double degrees) { return Eigen::AngleAxisd(degrees * deg, Eigen::Vector3d::UnitZ()).matrix(); }
Eigen::Matrix3d rx(double degrees) { return Eigen::AngleAxisd(degrees * deg, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d ry(double degrees) { return Eigen::AngleAxisd(degrees * deg, Eigen::Vector3d::UnitY()).matrix(); }
// R_distal = R_proximal * Rz(a) Rx(b) Ry(c)
Eigen::Matrix3d jcs(double a, double b, double c) { return rz(a) * rx(b) * ry(c); }

// Landmarks in each segment's own anatomical frame (x anterior, y up, z
// right), placed so that the §7.3 recipe gives exactly that frame, derived
// by hand from Eq. 10-12:
//  pelvis: RAS, LAS, MSA = mid(RPS, LPS) span the horizontal plane (X15 up),
//    R = LAS - RAS (Y15 = X15 x R = -x), then Rot_Z(-90): AF = [-Y15 X15 Z15] = I.
//  thighs: ME, LE on the z axis and FH on +y: X15 = +x, AF y = (FH - MI) = +y.
//  shanks: MM, LM on the z axis, HF in the x = 0 plane, TT anterior with its
//    y along +y (only its part normal to X15 counts).
//  feet: VM, FM, CA in the horizontal plane (X15 up), SM in front of CA:
//    Rot_X(-90) Rot_Z(-90) = [z x y], AF = [Z15 X15 Y15] = I.
const std::map<std::string, std::vector<std::pair<std::string, Eigen::Vector3d>>>& local_landmarks() {
  static const std::map<std::string, std::vector<std::pair<std::string, Eigen::Vector3d>>> table = {
      {"IPE",
       {{"RAS", {0, 0, 120}}, {"LAS", {0, 0, -120}}, {"RPS", {-150, 0, 45}}, {"LPS", {-150, 0, -45}},
        {"RAC", {-60, -80, 85}}, {"LAC", {-60, -80, -85}}}},
      {"RTH", {{"RFH", {0, 400, 0}}, {"RLE", {0, 0, 40}}, {"RME", {0, 0, -40}}, {"RGT", {-5, 390, 60}}}},
      {"LTH", {{"LFH", {0, 400, 0}}, {"LLE", {0, 0, -40}}, {"LME", {0, 0, 40}}, {"LGT", {-5, 390, -60}}}},
      {"RSH", {{"RLM", {0, 0, 30}}, {"RMM", {0, 0, -30}}, {"RHF", {0, 350, 40}}, {"RTT", {25, 380, 0}}}},
      {"LSH", {{"LLM", {0, 0, -30}}, {"LMM", {0, 0, 30}}, {"LHF", {0, 350, -40}}, {"LTT", {25, 380, 0}}}},
      {"RFO", {{"RCA", {0, 0, 0}}, {"RVM", {170, 0, 35}}, {"RFM", {180, 0, -25}}, {"RSM", {200, 10, 0}}}},
      {"LFO", {{"LCA", {0, 0, 0}}, {"LVM", {170, 0, -35}}, {"LFM", {180, 0, 25}}, {"LSM", {200, 10, 0}}}},
  };
  return table;
}

// The segment's technical frame seen from its anatomical frame (an
// arbitrary, different rigid offset per segment): p_technical = M (p_AF).
Eigen::Isometry3d anatomical_to_technical(const std::string& segment) {
  const double k = static_cast<double>(segment[0] + segment[1] + segment[2]);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = (Eigen::AngleAxisd(0.3 + 0.01 * k, Eigen::Vector3d(1, 2, 3).normalized()) *
                Eigen::AngleAxisd(-0.2 * std::sin(k), Eigen::Vector3d::UnitY()))
                   .matrix();
  m.translation() = Eigen::Vector3d(10 + std::fmod(k, 7), -30 + std::fmod(k, 11), 5 * std::cos(k));
  return m;
}

// A trial whose anatomical frames are at `af_to_global[segment][frame]`
// (origins made up): CAL = M(local), DOF_n = AF_n o M^-1.
Trial composed_trial(const std::map<std::string, std::vector<Eigen::Matrix3d>>& af_to_global) {
  Trial trial;
  for (const auto& [segment, landmarks] : local_landmarks()) {
    const Eigen::Isometry3d m = anatomical_to_technical(segment);
    for (const auto& [name, p] : landmarks) trial.records.emplace_back(CalRecord{name, "-3 -2", m * p});
  }
  for (const auto& [segment, frames] : af_to_global) {
    const Eigen::Isometry3d m_inverse = anatomical_to_technical(segment).inverse();
    DofRecord dof;
    dof.segment = segment;
    dof.header_fields = "-3 -2";
    dof.interval = 0.01;
    for (std::size_t n = 0; n < frames.size(); ++n) {
      Eigen::Isometry3d af = Eigen::Isometry3d::Identity();
      af.linear() = frames[n];
      af.translation() = Eigen::Vector3d(1000.0 * static_cast<double>(n) / 100.0, 900, segment[0] == 'L' ? -90 : 90);
      const Eigen::Isometry3d dof_pose = af * m_inverse;
      const Eigen::Vector3d theta = rotation_vector_from_matrix(dof_pose.linear()) / deg;
      for (int i = 0; i < 3; ++i) dof.rows.push_back(theta[i]);
      for (int i = 0; i < 3; ++i) dof.rows.push_back(dof_pose.translation()[i]);
    }
    trial.records.emplace_back(std::move(dof));
  }
  return trial;
}

struct KnownAngles {  // JCS a, b, c of each joint, degrees, per frame
  std::map<std::string, std::vector<std::array<double, 3>>> joint;  // "Rhip", "Lknee", ...
};

// Pelvis turning through large angles; every joint follows its own curve,
// R_distal = R_proximal Rz(a) Rx(b) Ry(c).
std::map<std::string, std::vector<Eigen::Matrix3d>> compose(std::size_t frames, KnownAngles& known) {
  std::map<std::string, std::vector<Eigen::Matrix3d>> af;
  for (std::size_t n = 0; n < frames; ++n) {
    const double u = static_cast<double>(n) / static_cast<double>(frames - 1) * 2 * 3.14159265358979323846;
    const Eigen::Matrix3d pelvis =
        Eigen::AngleAxisd(0.4 + 0.3 * std::sin(u), Eigen::Vector3d(0.2, 1, -0.3).normalized()).matrix() * rx(20) *
        rz(-35);
    af["IPE"].push_back(pelvis);
    for (const char side : {'R', 'L'}) {
      const double s = side == 'R' ? 1.0 : -1.3;
      const std::array<double, 3> hip = {35 * std::sin(u) + 5, 12 * s * std::cos(u), -25 * s * std::sin(2 * u)};
      const std::array<double, 3> knee = {-70 + 65 * std::cos(u), 7 * s * std::sin(u), 15 * s * std::cos(3 * u)};
      const std::array<double, 3> ankle = {25 * std::sin(2 * u), -18 * s * std::sin(u), 11 * s * std::cos(u)};
      const std::string p(1, side);
      known.joint[p + "hip"].push_back(hip);
      known.joint[p + "knee"].push_back(knee);
      known.joint[p + "ankle"].push_back(ankle);
      const Eigen::Matrix3d thigh = pelvis * jcs(hip[0], hip[1], hip[2]);
      const Eigen::Matrix3d shank = thigh * jcs(knee[0], knee[1], knee[2]);
      const Eigen::Matrix3d foot = shank * jcs(ankle[0], ankle[1], ankle[2]);
      af[p + "TH"].push_back(thigh);
      af[p + "SH"].push_back(shank);
      af[p + "FO"].push_back(foot);
    }
  }
  return af;
}

const JointAngleSeries& series_of(const JointAngles& angles, Side side, Joint joint) {
  for (const auto& s : angles.series) {
    if (s.side == side && s.joint == joint) return s;
  }
  throw std::runtime_error("no series");
}

TEST(SegmentAnatomicalFrame, the_recipes_give_the_frames_the_landmarks_were_placed_in) {
  KnownAngles known;
  const Trial trial = composed_trial(compose(3, known));
  for (const auto& [segment, landmarks] : local_landmarks()) {
    const AnatomicalFrame frame = segment_anatomical_frame(trial, segment);
    const Eigen::Isometry3d m = anatomical_to_technical(segment);
    EXPECT_LT((frame.anatomical_to_table.rotation - m.linear()).norm(), 1e-12) << segment;
    EXPECT_LT((frame.anatomical_to_table.translation - m.translation()).norm(), 1e-9) << segment;
  }
}

TEST(JointAngles, composed_rotations_are_recovered_within_0_01_degree) {
  KnownAngles known;
  const std::size_t frames = 60;
  const Trial trial = composed_trial(compose(frames, known));
  const JointAngles angles = joint_angles(trial, {Side::right, Side::left});
  ASSERT_EQ(angles.frames, frames);
  ASSERT_EQ(angles.series.size(), 6u);
  EXPECT_DOUBLE_EQ(angles.interval, 0.01);
  double worst = 0;
  for (const Side side : {Side::right, Side::left}) {
    const double m = side == Side::right ? 1.0 : -1.0;  // the note: left b and c change sign
    for (const Joint joint : {Joint::hip, Joint::knee, Joint::ankle}) {
      const JointAngleSeries& s = series_of(angles, side, joint);
      const std::string key = (side == Side::right ? "R" : "L") + std::string(joint_name(joint));
      const double flexion_sign = joint == Joint::knee ? -1.0 : 1.0;  // knee flexion = -a
      for (std::size_t n = 0; n < frames; ++n) {
        const auto& abc = known.joint.at(key)[n];
        worst = std::max({worst, std::abs(s.flexion[n] - flexion_sign * abc[0]), std::abs(s.adduction[n] - m * abc[1]),
                          std::abs(s.rotation[n] - m * abc[2])});
        ASSERT_NEAR(s.flexion[n], flexion_sign * abc[0], 0.01) << key << " frame " << n;
        ASSERT_NEAR(s.adduction[n], m * abc[1], 0.01) << key << " frame " << n;
        ASSERT_NEAR(s.rotation[n], m * abc[2], 0.01) << key << " frame " << n;
      }
    }
  }
  EXPECT_LT(worst, 1e-8);  // exact data: only rounding remains
  const JointAngles left_only = joint_angles(trial, {Side::left});
  ASSERT_EQ(left_only.series.size(), 3u);
  EXPECT_EQ(left_only.series[0].side, Side::left);
  EXPECT_EQ(left_only.series[2].rotation, series_of(angles, Side::left, Joint::ankle).rotation);
}

// The physical meaning of each sign, posed directly in the global frame
// (the note's "check of the signs"), the pelvis upright.
TEST(JointAngles, signs_mean_flexion_adduction_and_internal_rotation_on_both_sides) {
  const Eigen::Matrix3d upright = Eigen::Matrix3d::Identity();
  const auto pose = [&](const Eigen::Matrix3d& thigh_r, const Eigen::Matrix3d& thigh_l, const Eigen::Matrix3d& shank,
                        const Eigen::Matrix3d& foot) {
    std::map<std::string, std::vector<Eigen::Matrix3d>> af = {{"IPE", {upright}}, {"RTH", {thigh_r}},
                                                              {"LTH", {thigh_l}}};
    af["RSH"] = {thigh_r * shank};
    af["LSH"] = {thigh_l * shank};
    af["RFO"] = {thigh_r * shank * foot};
    af["LFO"] = {thigh_l * shank * foot};
    return joint_angles(composed_trial(af), {Side::right, Side::left});
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  // The knee end of each thigh (its -y) forward (+x): hip flexion.
  {
    const Eigen::Matrix3d forward = Eigen::AngleAxisd(30 * deg, z).matrix();
    ASSERT_GT((forward * -y).x(), 0.4);
    const JointAngles a = pose(forward, forward, upright, upright);
    EXPECT_NEAR(series_of(a, Side::right, Joint::hip).flexion[0], 30, 1e-9);
    EXPECT_NEAR(series_of(a, Side::left, Joint::hip).flexion[0], 30, 1e-9);
  }
  // Each knee moved medially (right knee to -z, left knee to +z): hip adduction.
  {
    const Eigen::Matrix3d right = Eigen::AngleAxisd(10 * deg, x).matrix(), left = right.transpose();
    ASSERT_LT((right * -y).z(), -0.1);
    ASSERT_GT((left * -y).z(), 0.1);
    const JointAngles a = pose(right, left, upright, upright);
    EXPECT_NEAR(series_of(a, Side::right, Joint::hip).adduction[0], 10, 1e-9);
    EXPECT_NEAR(series_of(a, Side::left, Joint::hip).adduction[0], 10, 1e-9);
  }
  // The anterior face of each thigh (+x) turned medially: internal rotation.
  {
    const Eigen::Matrix3d right = Eigen::AngleAxisd(15 * deg, y).matrix(), left = right.transpose();
    ASSERT_LT((right * x).z(), -0.1);
    ASSERT_GT((left * x).z(), 0.1);
    const JointAngles a = pose(right, left, upright, upright);
    EXPECT_NEAR(series_of(a, Side::right, Joint::hip).rotation[0], 15, 1e-9);
    EXPECT_NEAR(series_of(a, Side::left, Joint::hip).rotation[0], 15, 1e-9);
  }
  // The ankle end of the shank (its -y) backward: knee flexion; the toes (+x) up: dorsiflexion.
  {
    const Eigen::Matrix3d back = Eigen::AngleAxisd(-40 * deg, z).matrix(), toes_up = Eigen::AngleAxisd(12 * deg, z).matrix();
    ASSERT_LT((back * -y).x(), -0.5);
    ASSERT_GT((toes_up * x).y(), 0.1);
    const JointAngles a = pose(upright, upright, back, toes_up);
    for (const Side side : {Side::right, Side::left}) {
      EXPECT_NEAR(series_of(a, side, Joint::knee).flexion[0], 40, 1e-9);
      EXPECT_NEAR(series_of(a, side, Joint::ankle).flexion[0], 12, 1e-9);
      EXPECT_NEAR(series_of(a, side, Joint::hip).flexion[0], 0, 1e-9);
    }
  }
}

TEST(JcsAngles, gimbal_lock_is_refused_and_its_neighbourhood_recovered) {
  EXPECT_THROW(jcs_decompose(jcs(10, 90, 20)), InputError);
  EXPECT_THROW(jcs_decompose(jcs(-30, -90, 5)), InputError);
  try {
    jcs_decompose(jcs(10, 90, 20));
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("gimbal lock"), std::string::npos) << error.what();
  }
  const JcsRotation near = jcs_decompose(jcs(10, 89.9, 20));
  EXPECT_NEAR(near.a / deg, 10, 1e-6);
  EXPECT_NEAR(near.b / deg, 89.9, 1e-9);
  EXPECT_NEAR(near.c / deg, 20, 1e-6);
  const JcsRotation large = jcs_decompose(jcs(170, -60, -175));
  EXPECT_NEAR(large.a / deg, 170, 1e-9);
  EXPECT_NEAR(large.b / deg, -60, 1e-9);
  EXPECT_NEAR(large.c / deg, -175, 1e-9);
}

TEST(JointAngles, gimbal_lock_in_a_trial_names_the_frame_side_and_joint) {
  const Eigen::Matrix3d i = Eigen::Matrix3d::Identity();
  std::map<std::string, std::vector<Eigen::Matrix3d>> af = {{"IPE", {i, i}}, {"RTH", {i, i}}, {"RSH", {i, i}},
                                                            {"RFO", {i, i}}, {"LTH", {i, i}}, {"LSH", {i, i}},
                                                            {"LFO", {i, i}}};
  af["LSH"][1] = jcs(0, 90, 0);  // the left knee locked at frame 2
  af["LFO"][1] = af["LSH"][1];
  const Trial trial = composed_trial(af);
  EXPECT_NO_THROW(joint_angles(trial, {Side::right}));
  try {
    joint_angles(trial, {Side::right, Side::left});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("frame 2, left knee"), std::string::npos) << what;
    EXPECT_NE(what.find("gimbal lock"), std::string::npos) << what;
  }
}

// The message of joint_angles on a trial, or "" if it succeeds.
std::string input_error_of(const Trial& trial, std::vector<Side> sides = {Side::right, Side::left}) {
  try {
    joint_angles(trial, sides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

Trial without(Trial trial, const std::string& cal_or_dof) {
  std::erase_if(trial.records, [&](const PgdRecord& record) {
    if (const auto* cal = std::get_if<CalRecord>(&record)) return cal->landmark == cal_or_dof;
    if (const auto* dof = std::get_if<DofRecord>(&record)) return "DOF" + dof->segment == cal_or_dof;
    return false;
  });
  return trial;
}

TEST(JointAngles, a_missing_landmark_or_dof_record_is_named) {
  const Trial trial = example_trial();
  ASSERT_EQ(input_error_of(trial), "");
  const std::string no_fh = input_error_of(without(trial, "RFH"));
  EXPECT_NE(no_fh.find("RTH"), std::string::npos) << no_fh;
  EXPECT_NE(no_fh.find("RFH"), std::string::npos) << no_fh;
  const std::string no_le = input_error_of(without(trial, "LLE"));
  EXPECT_NE(no_le.find("LTH"), std::string::npos) << no_le;
  EXPECT_NE(no_le.find("LLE"), std::string::npos) << no_le;
  const std::string no_tt = input_error_of(without(trial, "RTT"));
  EXPECT_NE(no_tt.find("RSH"), std::string::npos) << no_tt;
  EXPECT_NE(no_tt.find("RTT"), std::string::npos) << no_tt;
  const std::string no_ps = input_error_of(without(trial, "LPS"));
  EXPECT_NE(no_ps.find("IPE"), std::string::npos) << no_ps;
  EXPECT_NE(no_ps.find("LPS"), std::string::npos) << no_ps;
  const std::string no_dof = input_error_of(without(trial, "DOFLFO"));
  EXPECT_NE(no_dof.find("LFO"), std::string::npos) << no_dof;
  EXPECT_NE(no_dof.find("DOF"), std::string::npos) << no_dof;
  // A side not asked for needs none of its records.
  EXPECT_EQ(input_error_of(without(trial, "DOFLFO"), {Side::right}), "");
}

// URP records for the composed trial that put each thigh's hip centre on
// the pelvis's: pelvis upright at the origin; each thigh with its AF
// upright and its FH at the pelvis's xAC, so that the AC carried into the
// thigh through the URPs is FH itself. Then --hip-centre ac gives the FH frames.
void add_urps_with_ac_on_fh(Trial& trial) {
  const auto technical_to_global = [](const std::string& segment, const Eigen::Vector3d& af_origin) {
    Eigen::Isometry3d af = Eigen::Isometry3d::Identity();
    af.translation() = af_origin;
    return af * anatomical_to_technical(segment).inverse();
  };
  const auto local = [](const std::string& segment, const std::string& name) {
    for (const auto& [n, p] : local_landmarks().at(segment)) {
      if (n == name) return p;
    }
    throw std::runtime_error(name);
  };
  for (const std::string segment : {"IPE", "RTH", "LTH"}) {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    if (segment != "IPE") origin = local("IPE", segment.substr(0, 1) + "AC") - local(segment, segment.substr(0, 1) + "FH");
    const Eigen::Isometry3d urp = technical_to_global(segment, origin);
    trial.records.emplace_back(
        UrpRecord{segment, "-3 -2", false, rotation_vector_from_matrix(urp.linear()) / deg, urp.translation()});
  }
}

TEST(JointAngles, the_hip_centre_from_the_acetabulum_through_the_urps) {
  KnownAngles known;
  Trial trial = composed_trial(compose(20, known));
  // No URP records: the acetabulum cannot be carried into the thigh.
  const std::string no_urp = [&] {
    try {
      joint_angles(trial, {Side::right}, {}, HipCentre::acetabulum);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  }();
  EXPECT_NE(no_urp.find("URP"), std::string::npos) << no_urp;
  add_urps_with_ac_on_fh(trial);
  const JointAngles fh = joint_angles(trial, {Side::right, Side::left});
  const JointAngles ac = joint_angles(trial, {Side::right, Side::left}, {}, HipCentre::acetabulum);
  for (std::size_t i = 0; i < fh.series.size(); ++i) {
    for (std::size_t n = 0; n < fh.frames; ++n) {
      EXPECT_NEAR(ac.series[i].flexion[n], fh.series[i].flexion[n], 1e-9);
      EXPECT_NEAR(ac.series[i].adduction[n], fh.series[i].adduction[n], 1e-9);
      EXPECT_NEAR(ac.series[i].rotation[n], fh.series[i].rotation[n], 1e-9);
    }
  }
  // The example's RAC lies 14 mm from its RFH (Table 6): the thigh frames
  // turn by a few degrees, and the knees no longer turn about z alone.
  const JointAngles example_fh = joint_angles(example_trial(), {Side::right});
  const JointAngles example_ac = joint_angles(example_trial(), {Side::right}, {}, HipCentre::acetabulum);
  const double knee_rotation_change = std::abs(example_ac.series[1].rotation[0] - example_fh.series[1].rotation[0]);
  EXPECT_GT(knee_rotation_change, 0.3);
  EXPECT_LT(knee_rotation_change, 10);
  const std::string no_rac = input_error_of(without(example_trial(), "RAC"));
  EXPECT_EQ(no_rac, "");  // the default needs no RAC
  try {
    joint_angles(without(example_trial(), "RAC"), {Side::right}, {}, HipCentre::acetabulum);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("RAC"), std::string::npos) << error.what();
  }
}

TEST(JointAngles, frame_counts_that_differ_are_refused) {
  Trial trial = example_trial();
  for (auto& record : trial.records) {
    if (auto* dof = std::get_if<DofRecord>(&record); dof && dof->segment == "RSH") dof->rows.resize(dof->rows.size() - 6);
  }
  const std::string what = input_error_of(trial);
  EXPECT_NE(what.find("RSH"), std::string::npos) << what;
  EXPECT_NE(what.find("173"), std::string::npos) << what;
}

// Normal adult walking (e.g. Winter, "The biomechanics and motor control of
// human gait", 1991; Kadaba et al. 1990): knee flexion about 0-5 deg at heel
// strike to about 60-70 deg in swing; hip flexion/extension over about 40
// deg; ankle over about 25-30 deg. The example trial (tools/make_example_trial.py)
// builds its frames from Table 6's subject, whose landmarks set static
// offsets: its pelvic AF is tilted about 30 deg against the legs (hip
// flexion offset), and the ankle and knee AFs differ by the subject's tibial
// torsion; so only the knee's flexion is checked absolutely, the others by
// their ranges.
TEST(JointAngles, the_example_trial_gives_walking_ranges) {
  const JointAngles angles = joint_angles(example_trial(), {Side::right, Side::left});
  ASSERT_EQ(angles.frames, 174u);
  const auto range = [](const std::vector<double>& v) {
    return std::make_pair(*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  };
  for (const Side side : {Side::right, Side::left}) {
    SCOPED_TRACE(std::string(side_name(side)));
    const auto [knee_low, knee_high] = range(series_of(angles, side, Joint::knee).flexion);
    EXPECT_GT(knee_low, -5);
    EXPECT_LT(knee_low, 10);
    EXPECT_GT(knee_high, 50);
    EXPECT_LT(knee_high, 75);
    const auto [hip_low, hip_high] = range(series_of(angles, side, Joint::hip).flexion);
    EXPECT_GT(hip_high - hip_low, 25);
    EXPECT_LT(hip_high - hip_low, 55);
    const auto [ankle_low, ankle_high] = range(series_of(angles, side, Joint::ankle).flexion);
    EXPECT_GT(ankle_high - ankle_low, 15);
    EXPECT_LT(ankle_high - ankle_low, 45);
    for (const Joint joint : {Joint::hip, Joint::knee, Joint::ankle}) {
      const auto [add_low, add_high] = range(series_of(angles, side, joint).adduction);
      const auto [rot_low, rot_high] = range(series_of(angles, side, joint).rotation);
      EXPECT_GT(add_low, -30) << joint_name(joint);
      EXPECT_LT(add_high, 30) << joint_name(joint);
      EXPECT_GT(rot_low, -40) << joint_name(joint);
      EXPECT_LT(rot_high, 40) << joint_name(joint);
    }
  }
}

// tools/make_example_trial.py turns each shank about the thigh AF's z axis
// and each foot about the shank AF's z axis (its flexion_axes, built from FH
// as here): in the JCS those are pure a rotations, so the knees' and ankles'
// adduction and rotation stay constant over the trial while their flexion moves.
TEST(JointAngles, the_example_knees_and_ankles_turn_about_the_proximal_z_only) {
  const JointAngles angles = joint_angles(example_trial(), {Side::right, Side::left});
  for (const auto& s : angles.series) {
    if (s.joint == Joint::hip) continue;
    SCOPED_TRACE(std::string(side_name(s.side)) + " " + std::string(joint_name(s.joint)));
    const auto spread = [](const std::vector<double>& v) {
      return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
    };
    // The file prints 6 decimals: its rows are exact to about 1e-6 deg.
    EXPECT_LT(spread(s.adduction), 1e-4);
    EXPECT_LT(spread(s.rotation), 1e-4);
    EXPECT_GT(spread(s.flexion), 15);
  }
}

// The relative rotations of the example trial, decomposed by scipy
// (Rotation.from_matrix(R).as_euler('ZXY'), intrinsic), give the same angles.
TEST(JointAngles, scipy_as_euler_ZXY_agrees_on_the_example_trial) {
  if (!test::python_has("scipy.spatial.transform")) {
    VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no scipy (Debian python3-scipy)");
  }
  const Trial trial = example_trial();
  const JointAngles angles = joint_angles(trial, {Side::right, Side::left});
  // R_rel of every frame, side and joint, from the AFs and the DOF rows.
  std::ostringstream matrices;
  matrices.precision(17);
  const auto global = [&](const std::string& segment, std::size_t n) {
    return (technical_to_global(&segment_dof(trial, segment).rows[6 * n]).rotation *
            segment_anatomical_frame(trial, segment).anatomical_to_table.rotation)
        .eval();
  };
  for (std::size_t n = 0; n < angles.frames; ++n) {
    for (const std::string side : {"R", "L"}) {
      const std::array<Eigen::Matrix3d, 4> chain = {global("IPE", n), global(side + "TH", n), global(side + "SH", n),
                                                    global(side + "FO", n)};
      for (std::size_t j = 0; j < 3; ++j) {
        const Eigen::Matrix3d r = chain[j].transpose() * chain[j + 1];
        for (int i = 0; i < 9; ++i) matrices << r(i / 3, i % 3) << ' ';
        matrices << '\n';
      }
    }
  }
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vakhum_joint_angles_scipy";
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / "matrices.txt", matrices.str());
  bool ok = false;
  const std::string out = test::run_python(folder,
                                           "import numpy as np\n"
                                           "from scipy.spatial.transform import Rotation\n"
                                           "m = np.loadtxt('" + (folder / "matrices.txt").string() + "').reshape(-1, 3, 3)\n"
                                           "for a, b, c in Rotation.from_matrix(m).as_euler('ZXY', degrees=True):\n"
                                           "    print('%.12f %.12f %.12f' % (a, b, c))\n",
                                           ok);
  std::filesystem::remove_all(folder);
  ASSERT_TRUE(ok) << out;
  std::istringstream lines(out);
  double worst = 0;
  for (std::size_t n = 0; n < angles.frames; ++n) {
    for (const Side side : {Side::right, Side::left}) {
      const double m = side == Side::right ? 1.0 : -1.0;
      for (const Joint joint : {Joint::hip, Joint::knee, Joint::ankle}) {
        double a = 0, b = 0, c = 0;
        ASSERT_TRUE(lines >> a >> b >> c) << out.substr(0, 400);
        const JointAngleSeries& s = series_of(angles, side, joint);
        const double flexion = joint == Joint::knee ? -a : a;
        worst = std::max({worst, std::abs(s.flexion[n] - flexion), std::abs(s.adduction[n] - m * b),
                          std::abs(s.rotation[n] - m * c)});
      }
    }
  }
  EXPECT_LT(worst, 1e-6) << "largest difference from scipy, degrees";
}

TEST(JointAnglesCsv, header_order_and_numbers) {
  JointAngles angles;
  angles.frames = 2;
  angles.interval = 0.01;
  angles.series.push_back({Side::left, Joint::knee, {1.5, -2.25}, {0.125, 0}, {-0.0000004, 3}});
  EXPECT_EQ(format_joint_angles_csv(angles),
            "frame,time,side,joint,flexion,adduction,rotation\n"
            "1,0.000000,left,knee,1.500000,0.125000,0.000000\n"
            "2,0.010000,left,knee,-2.250000,0.000000,3.000000\n");
}

// The OpenSim columns (joint_angles_storage.h) of the composed trial: the
// names, and the values against the known JCS angles. The hip is checked
// through OpenSim's gait2392 model itself: its CustomJoint hip_r turns about
// z, x, y and hip_l about z, -x, -y (axes as its .osim file gives them), so
// those rotations of the file's coordinates must give R_rel. Its knee_angle
// turns about z with flexion negative (range -120..10 deg): the JCS a.
TEST(JointAnglesStorage, composed_angles_land_in_gait2392s_coordinates) {
  KnownAngles known;
  const std::size_t frames = 20;
  const Trial trial = composed_trial(compose(frames, known));
  const JointAngles angles = joint_angles(trial, {Side::right, Side::left});
  const OpenSimStorage storage = joint_angles_storage(angles, "composed.mot", KneeFlexion::negative);
  EXPECT_EQ(storage.name, "composed.mot");
  EXPECT_TRUE(storage.in_degrees);
  EXPECT_EQ(storage.columns,
            (std::vector<std::string>{"hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r",
                                      "knee_adduction_r", "knee_rotation_r", "ankle_angle_r", "ankle_inversion_r",
                                      "ankle_rotation_r", "hip_flexion_l", "hip_adduction_l", "hip_rotation_l",
                                      "knee_angle_l", "knee_adduction_l", "knee_rotation_l", "ankle_angle_l",
                                      "ankle_inversion_l", "ankle_rotation_l"}));
  ASSERT_EQ(storage.row_count(), frames);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  for (std::size_t n = 0; n < frames; ++n) {
    EXPECT_NEAR(storage.time[n], 0.01 * static_cast<double>(n), 1e-12);
    for (const char side : {'R', 'L'}) {
      const std::size_t first = side == 'R' ? 0 : 9;
      const double m = side == 'R' ? 1.0 : -1.0;
      const auto q = [&](std::size_t c) { return storage.value(n, first + c); };
      const std::string p(1, side);
      const auto& hip = known.joint.at(p + "hip")[n];
      const Eigen::Matrix3d gait2392_hip = (Eigen::AngleAxisd(q(0) * deg, z) * Eigen::AngleAxisd(q(1) * deg, m * x) *
                                            Eigen::AngleAxisd(q(2) * deg, m * y))
                                               .matrix();
      EXPECT_LT((gait2392_hip - jcs(hip[0], hip[1], hip[2])).norm(), 1e-8) << side << " hip, frame " << n;
      const auto& knee = known.joint.at(p + "knee")[n];
      const auto& ankle = known.joint.at(p + "ankle")[n];
      EXPECT_NEAR(q(3), knee[0], 1e-6) << side << " knee_angle, frame " << n;
      EXPECT_NEAR(q(4), m * knee[1], 1e-6);
      EXPECT_NEAR(q(5), m * knee[2], 1e-6);
      EXPECT_NEAR(q(6), ankle[0], 1e-6) << side << " ankle_angle, frame " << n;
      EXPECT_NEAR(q(7), m * ankle[1], 1e-6);
      EXPECT_NEAR(q(8), m * ankle[2], 1e-6);
    }
  }
  // By default knee_angle is our knee flexion (positive), as in the CSV.
  const OpenSimStorage ours = joint_angles_storage(angles, "composed.mot");
  for (std::size_t n = 0; n < frames; ++n) {
    EXPECT_EQ(ours.value(n, 3), series_of(angles, Side::right, Joint::knee).flexion[n]);
    EXPECT_EQ(ours.value(n, 12), -storage.value(n, 12));
    EXPECT_EQ(ours.value(n, 0), storage.value(n, 0));
  }
}

TEST(JointAnglesFile, the_extension_chooses_the_format) {
  EXPECT_EQ(joint_angles_format("a.csv"), JointAnglesFormat::csv);
  EXPECT_EQ(joint_angles_format("b.MOT"), JointAnglesFormat::opensim_storage);
  EXPECT_EQ(joint_angles_format("c.sto"), JointAnglesFormat::opensim_storage);
  EXPECT_THROW(joint_angles_format("d.txt"), InputError);
  EXPECT_THROW(joint_angles_format("mot"), InputError);

  KnownAngles known;
  const JointAngles angles = joint_angles(composed_trial(compose(5, known)), {Side::left});
  const auto folder = std::filesystem::temp_directory_path() / ("vakhum_angles_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  write_joint_angles(folder / "left.sto", angles, {.knee = KneeFlexion::negative});
  write_joint_angles(folder / "left.csv", angles, {.knee = KneeFlexion::negative});  // the CSV keeps ours
  const OpenSimStorage back = read_opensim_storage(folder / "left.sto");
  std::ifstream csv(folder / "left.csv");
  std::string header;
  std::getline(csv, header);
  std::filesystem::remove_all(folder);
  EXPECT_EQ(back.name, "left.sto");
  ASSERT_EQ(back.columns.size(), 9u);
  EXPECT_EQ(back.columns[3], "knee_angle_l");
  EXPECT_NEAR(back.value(4, 3), -series_of(angles, Side::left, Joint::knee).flexion[4], 1e-6);
  EXPECT_EQ(header, "frame,time,side,joint,flexion,adduction,rotation");
}

}  // namespace
}  // namespace vakhum
