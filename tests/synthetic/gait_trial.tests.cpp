#include "vakhum/synthetic/gait_trial.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/simulation.h"
#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum::synthetic {
namespace {

// A subject built by hand: adult dimensions, ground at y = 0, the right
// side at +z, the left its mirror image.
StandingSubject hand_built_subject() {
  const std::vector<std::pair<std::string, Eigen::Vector3d>> right = {
      {"FH", {0, 900, 90}},    {"GT", {-10, 880, 165}},  {"LE", {-5, 470, 140}},   {"ME", {-5, 470, 50}},
      {"LC", {-25, 450, 120}}, {"MC", {-25, 450, 70}},   {"LP", {25, 480, 120}},   {"MP", {25, 480, 75}},
      {"AT", {30, 520, 95}},   {"TT", {35, 420, 95}},    {"HF", {-20, 440, 140}},  {"MR", {0, 455, 60}},
      {"LR", {-5, 455, 130}},  {"YT", {10, 440, 100}},   {"MM", {5, 80, 70}},      {"LM", {-10, 70, 125}},
      {"CA", {-60, 40, 100}},  {"ST", {-20, 60, 75}},    {"TN", {20, 70, 70}},     {"FM", {130, 20, 70}},
      {"SM", {140, 20, 95}},   {"VM", {115, 20, 130}},   {"VT", {60, 25, 135}},    {"PT", {-10, 45, 125}},
      {"IT", {-60, 860, 60}},  {"AS", {60, 1000, 120}},  {"PS", {-100, 1030, 40}}, {"PI", {-90, 960, 50}},
      {"AC", {0, 900, 90}}};
  StandingSubject subject;
  for (const auto& [code, p] : right) {
    subject.landmarks["R" + code] = p;
    subject.landmarks["L" + code] = Eigen::Vector3d(p.x(), p.y(), -p.z());
  }
  subject.landmarks["IS2"] = {-110, 1000, 0};
  subject.landmarks["IPY"] = {40, 910, 0};
  subject.heel = {Eigen::Vector3d(-45, 0, 100), Eigen::Vector3d(-45, 0, -100)};
  subject.toe = {Eigen::Vector3d(135, 0, 100), Eigen::Vector3d(135, 0, -100)};
  return subject;
}

// The bundled example trial's standing posture (URP * CAL), with contact
// points under the calcaneus and the metatarsal heads, 10 mm below the
// lowest foot landmark.
StandingSubject example_subject() {
  const Trial example = example_trial();
  StandingSubject subject;
  for (const auto segment : segment_codes) {
    const LandmarkSet set = reference_posture(example, segment, SegmentLandmarks::all);
    for (std::size_t i = 0; i < set.names.size(); ++i) subject.landmarks[set.names[i]] = set.points.col(static_cast<Eigen::Index>(i));
  }
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "R" : "L";
    double sole = 1e9;
    for (const char* code : {"CA", "FM", "SM", "VM", "ST", "TN", "VT", "PT"}) {
      sole = std::min(sole, subject.landmarks.at(s + code).y());
    }
    const Eigen::Vector3d ca = subject.landmarks.at(s + "CA");
    const Eigen::Vector3d heads = 0.5 * (subject.landmarks.at(s + "FM") + subject.landmarks.at(s + "VM"));
    subject.heel[side] = Eigen::Vector3d(ca.x() + 15, sole - 10, ca.z());
    subject.toe[side] = Eigen::Vector3d(heads.x(), sole - 10, heads.z());
  }
  return subject;
}

GaitOptions exact(GaitTask task = GaitTask::walking) {
  GaitOptions options;
  options.task = task;
  options.noise_mm = 0.0;
  return options;
}

// The test's own decomposition (the JCS note): Rz(a) Rx(b) Ry(c) = R has
// R(2,1) = sin b, R(0,1) = -sin a cos b, R(1,1) = cos a cos b,
// R(2,0) = -cos b sin c, R(2,2) = cos b cos c.
Eigen::Vector3d decompose(const Eigen::Matrix3d& r) {
  return {std::atan2(-r(0, 1), r(1, 1)), std::asin(r(2, 1)), std::atan2(-r(2, 0), r(2, 2))};
}

// AFs of every segment from global landmarks and the manual-protocol
// recipes; the thigh's status-2 AC row is its own FH (the hip centre).
std::vector<AnatomicalFrame> frames_of(const std::map<std::string, Eigen::Vector3d, std::less<>>& landmarks) {
  LandmarkTable table;
  table.has_status = true;
  int number = 0;
  for (std::size_t segment = 0; segment < 7; ++segment) {
    const int body = static_cast<int>(segment) + 1;
    for (const auto& [name, p] : landmarks) {
      if (segment_of_landmark(name) != segment_codes[segment]) continue;
      table.rows.push_back({++number, name, body, 1, p});
      if (name.substr(1) == "FH") table.rows.push_back({++number, name.substr(0, 1) + "AC", body, 2, p});
    }
  }
  return anatomical_frames(table, Protocol::manual_palpation);
}

// The same at a frame of a trial, from its CAL landmarks moved by Eq. 4.
std::vector<AnatomicalFrame> frames_at(const Trial& trial, std::size_t frame) {
  std::map<std::string, Eigen::Vector3d, std::less<>> landmarks;
  for (const auto segment : segment_codes) {
    const LandmarkSet set = landmarks_at_frame(trial, segment, frame, SegmentLandmarks::all);
    for (std::size_t i = 0; i < set.names.size(); ++i) landmarks[set.names[i]] = set.points.col(static_cast<Eigen::Index>(i));
  }
  return frames_of(landmarks);
}

// Clinical (flexion, adduction, rotation) of one joint between two AFs, degrees.
Eigen::Vector3d clinical_angles(const std::vector<AnatomicalFrame>& frames, int side, int joint) {
  const std::size_t thigh = 1 + 3 * static_cast<std::size_t>(side);
  const std::array<std::size_t, 4> chain = {0, thigh, thigh + 1, thigh + 2};
  const Eigen::Vector3d abc = decompose(frames[chain[joint]].anatomical_to_table.rotation.transpose() *
                                        frames[chain[joint + 1]].anatomical_to_table.rotation);
  const double sign = side == 0 ? 1.0 : -1.0;
  return {radians_to_degrees(joint == 1 ? -abc.x() : abc.x()), radians_to_degrees(sign * abc.y()),
          radians_to_degrees(sign * abc.z())};
}

// Largest angle difference (deg) between the truth and the decomposition
// of the trial's AFs, over every frame, side, joint and component.
double largest_angle_error(const GaitTrial& generated, const Trial& trial) {
  double largest = 0.0;
  for (std::size_t n = 0; n < generated.truth.frame_count; ++n) {
    const std::vector<AnatomicalFrame> frames = frames_at(trial, n);
    for (int side = 0; side < 2; ++side) {
      for (int joint = 0; joint < 3; ++joint) {
        const Eigen::Vector3d truth = generated.truth.joint_angles[side][joint][n];
        largest = std::max(largest, (clinical_angles(frames, side, joint) - truth).cwiseAbs().maxCoeff());
      }
    }
  }
  return largest;
}

// The contact points in the foot's technical frame, from the URP (not the truth).
struct ContactSlide {
  double largest_mm = 0.0;  // largest displacement of a contact point within one contact run
  double strike_height_mm = 0.0;  // largest |height above the ground| at the start of a run
  int runs = 0;
};

ContactSlide contact_slide(const StandingSubject& subject, const GaitTrial& generated, const Trial& trial) {
  ContactSlide result;
  const double ground = subject.heel[0].y();
  for (int side = 0; side < 2; ++side) {
    const std::string foot = side == 0 ? "RFO" : "LFO";
    const RigidTransform global_to_technical = inverse(reference_pose(trial, foot));
    const Eigen::Vector3d heel = global_to_technical(subject.heel[side]);
    const Eigen::Vector3d toe = global_to_technical(subject.toe[side]);
    const DofRecord& dof = *find_dof(trial, foot);
    const std::vector<FootContact>& contact = generated.truth.contact[side];
    std::size_t n = 0;
    while (n < contact.size()) {
      if (contact[n] == FootContact::swing) {
        ++n;
        continue;
      }
      std::size_t end = n;
      while (end < contact.size() && contact[end] == contact[n]) ++end;
      // Runs cut by the trial's ends are not whole stances.
      if (n > 0 && end < contact.size()) {
        const Eigen::Vector3d& local = contact[n] == FootContact::toe ? toe : heel;
        const Eigen::Vector3d first = technical_to_global(&dof.rows[6 * n])(local);
        for (std::size_t k = n; k < end; ++k) {
          result.largest_mm = std::max(result.largest_mm, (technical_to_global(&dof.rows[6 * k])(local) - first).norm());
          if (contact[n] == FootContact::flat) {
            const Eigen::Vector3d first_toe = technical_to_global(&dof.rows[6 * n])(toe);
            result.largest_mm =
                std::max(result.largest_mm, (technical_to_global(&dof.rows[6 * k])(toe) - first_toe).norm());
          }
        }
        result.strike_height_mm = std::max(result.strike_height_mm, std::abs(first.y() - ground));
        ++result.runs;
      }
      n = end;
    }
  }
  return result;
}

Trial written_and_read(const Trial& trial) {
  ScratchDirectory scratch;
  const auto path = scratch / "subject_walking1.pgd";
  write_pgd(trial, path);
  return read_pgd(path);
}

TEST(GaitTrial, exact_walking_recovers_the_joint_angles_from_the_written_pgd) {
  for (const StandingSubject& subject : {hand_built_subject(), example_subject()}) {
    GaitOptions options = exact();
    options.duration_s = 3.0;
    const GaitTrial generated = generate_gait_trial(subject, options);
    const Trial trial = written_and_read(generated.trial);
    EXPECT_LT(largest_angle_error(generated, trial), 1e-6);
  }
}

// The JCS note's peer: scipy's Rotation.from_matrix(R_rel).as_euler('ZXY')
// (intrinsic z, x', y'') is (a, b, c), from AFs rebuilt from the re-read PGD.
TEST(GaitTrial, scipy_reads_the_same_angles) {
  if (!test::python_has("scipy.spatial.transform")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no scipy (Debian python3-scipy)");
  GaitOptions options = exact();
  options.duration_s = 2.0;
  const GaitTrial generated = generate_gait_trial(hand_built_subject(), options);
  ScratchDirectory scratch;
  const Trial trial = written_and_read(generated.trial);
  std::ostringstream script, expected;
  script.precision(17);
  expected.precision(17);
  script << "from scipy.spatial.transform import Rotation\nimport numpy as np\nrows = [\n";
  for (std::size_t n = 0; n < generated.truth.frame_count; n += 10) {
    const std::vector<AnatomicalFrame> frames = frames_at(trial, n);
    for (int side = 0; side < 2; ++side) {
      const std::size_t thigh = 1 + 3 * static_cast<std::size_t>(side);
      const std::array<std::size_t, 4> chain = {0, thigh, thigh + 1, thigh + 2};
      for (int joint = 0; joint < 3; ++joint) {
        const Eigen::Matrix3d r = frames[chain[joint]].anatomical_to_table.rotation.transpose() *
                                  frames[chain[joint + 1]].anatomical_to_table.rotation;
        script << "  [" << side << ", " << joint << ", [";
        for (int i = 0; i < 9; ++i) script << r(i / 3, i % 3) << (i < 8 ? ", " : "]],\n");
        const Eigen::Vector3d& truth = generated.truth.joint_angles[side][joint][n];
        expected << truth.x() << " " << truth.y() << " " << truth.z() << "\n";
      }
    }
  }
  script << "]\nfor side, joint, m in rows:\n"
            "    a, b, c = Rotation.from_matrix(np.array(m).reshape(3, 3)).as_euler('ZXY', degrees=True)\n"
            "    s = 1 if side == 0 else -1\n"
            "    print(repr(-a if joint == 1 else a), repr(s * b), repr(s * c))\n";
  bool ok = false;
  std::istringstream peer(test::run_python(scratch / "", script.str(), ok));
  ASSERT_TRUE(ok) << peer.str();
  std::istringstream truth(expected.str());
  int compared = 0;
  for (double want; truth >> want; ++compared) {
    double got = 0.0;
    ASSERT_TRUE(peer >> got);
    EXPECT_NEAR(got, want, 1e-6);
  }
  EXPECT_EQ(compared, 3 * 3 * 2 * 21);
}

TEST(GaitTrial, exact_sit_to_stand_recovers_the_joint_angles) {
  GaitOptions options = exact(GaitTask::sit_to_stand);
  options.duration_s = 4.0;
  const GaitTrial generated = generate_gait_trial(hand_built_subject(), options);
  EXPECT_LT(largest_angle_error(generated, written_and_read(generated.trial)), 1e-6);
  // Seated (frame 0): knee about 100 deg, hip about 90 more than standing
  // (frame 200). The closure corrections change the knee by a few tenths.
  const auto& knee = generated.truth.joint_angles[0][1];
  const auto& hip = generated.truth.joint_angles[0][0];
  EXPECT_NEAR(knee[0].x(), 100.0 + knee[200].x(), 1.0);
  EXPECT_GT(hip[0].x(), 80.0);
  EXPECT_LT(hip[0].x(), 110.0);
}

// The largest displacement of a foot's heel and toe points over a whole sit-to-stand trial.
double largest_foot_displacement(const StandingSubject& subject, const GaitTrial& generated, const Trial& trial) {
  double largest = 0.0;
  for (int side = 0; side < 2; ++side) {
    const std::string foot = side == 0 ? "RFO" : "LFO";
    const RigidTransform global_to_technical = inverse(reference_pose(trial, foot));
    for (const Eigen::Vector3d& point : {subject.heel[side], subject.toe[side]}) {
      const Eigen::Vector3d local = global_to_technical(point);
      for (std::size_t n = 0; n < generated.truth.frame_count; ++n) {
        largest = std::max(largest, (technical_to_global(&find_dof(trial, foot)->rows[6 * n])(local) - point).norm());
      }
    }
  }
  return largest;
}

TEST(GaitTrial, stance_foot_slides_less_than_2_cm) {
  const StandingSubject subject = hand_built_subject();
  for (double noise : {0.0, 0.5}) {
    GaitOptions options = exact();
    options.noise_mm = noise;
    const GaitTrial generated = generate_gait_trial(subject, options);
    const ContactSlide slide = contact_slide(subject, generated, written_and_read(generated.trial));
    std::printf("walking, noise %.1f mm: %d contact runs, largest slide %.4f mm, contact height at its start %.4f mm, "
                "closure %.2g mm\n",
                noise, slide.runs, slide.largest_mm, slide.strike_height_mm, generated.truth.closure_mm);
    EXPECT_GE(slide.runs, 30);
    EXPECT_LT(slide.largest_mm, noise == 0.0 ? 1e-6 : 20.0);
    // The heel lands on the ground; the toe takes over within 0.1 mm of it
    // (the foot is flat at heel-off, to the frame).
    EXPECT_LT(slide.strike_height_mm, noise == 0.0 ? 0.1 : 3.0);
    EXPECT_LT(generated.truth.closure_mm, 1e-6);
  }
  {
    // The example's odd foot (the contact points 7 cm below its calcaneus)
    // cannot always close the double support: the slide is what the
    // generator reports it could not make up.
    const StandingSubject example = example_subject();
    const GaitTrial generated = generate_gait_trial(example, exact());
    const ContactSlide slide = contact_slide(example, generated, written_and_read(generated.trial));
    std::printf("walking, example subject: largest slide %.3f mm, closure %.3f mm\n", slide.largest_mm,
                generated.truth.closure_mm);
    EXPECT_LT(slide.largest_mm, generated.truth.closure_mm + 1e-6);
  }
  for (const StandingSubject& standing : {hand_built_subject(), example_subject()}) {
    GaitOptions options = exact(GaitTask::sit_to_stand);
    options.duration_s = 8.0;
    const GaitTrial generated = generate_gait_trial(standing, options);
    const double largest = largest_foot_displacement(standing, generated, written_and_read(generated.trial));
    std::printf("sit to stand: largest foot displacement %.6f mm, closure %.6f mm\n", largest, generated.truth.closure_mm);
    EXPECT_LT(largest, generated.truth.closure_mm + 1e-6);
    EXPECT_LT(largest, 20.0);
  }
  // Near standing a straight leg cannot quite both abduct and keep its heel
  // down: a few hundredths of a millimetre.
  const GaitTrial symmetric = generate_gait_trial(hand_built_subject(), exact(GaitTask::sit_to_stand));
  EXPECT_LT(symmetric.truth.closure_mm, 0.05);
}

TEST(GaitTrial, walks_forward_at_about_1_2_m_per_s_without_vertical_drift) {
  for (const bool hand_built : {true, false}) {
    const StandingSubject subject = hand_built ? hand_built_subject() : example_subject();
    const auto start = std::chrono::steady_clock::now();
    const GaitTrial generated = generate_gait_trial(subject, GaitOptions{});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& pelvis = generated.truth.anatomical_to_global[0];
    // Whole cycles: 110 frames each.
    const std::size_t cycles = (pelvis.size() - 1) / 110;
    const Eigen::Vector3d travel = pelvis[110 * cycles].translation - pelvis[0].translation;
    const double speed = travel.x() / (110.0 * static_cast<double>(cycles) * 0.01) / 1000.0;
    double low = 1e9, high = -1e9;
    for (const RigidTransform& p : pelvis) {
      low = std::min(low, p.translation.y());
      high = std::max(high, p.translation.y());
    }
    std::printf("walking 10 s: %.3f m/s, drift over %zu cycles: y %.4f mm z %.4f mm, pelvis height range %.1f mm, "
                "generated in %.3f s\n",
                speed, cycles, travel.y(), travel.z(), high - low, seconds);
    EXPECT_GT(speed, 1.0);
    EXPECT_LT(speed, 1.4);
    EXPECT_LT(std::abs(travel.y()), 1.0);
    EXPECT_LT(high - low, 80.0);
    // The example's asymmetric legs walk a straight line a few degrees off x.
    if (hand_built) {
      EXPECT_LT(std::abs(travel.z()), 10.0);
    }
  }
}

TEST(GaitTrial, curves_are_typical_walking_curves) {
  const StandingSubject subject = hand_built_subject();
  const GaitTrial generated = generate_gait_trial(subject, exact());
  const std::vector<AnatomicalFrame> standing = frames_of(subject.landmarks);
  for (int side = 0; side < 2; ++side) {
    std::array<Eigen::Vector3d, 3> low, high;
    for (int joint = 0; joint < 3; ++joint) {
      low[joint] = Eigen::Vector3d::Constant(1e9);
      high[joint] = Eigen::Vector3d::Constant(-1e9);
      for (const Eigen::Vector3d& v : generated.truth.joint_angles[side][joint]) {
        low[joint] = low[joint].cwiseMin(v);
        high[joint] = high[joint].cwiseMax(v);
      }
      std::printf("side %d joint %d: flexion %.1f..%.1f adduction %.1f..%.1f rotation %.1f..%.1f\n", side, joint,
                  low[joint].x(), high[joint].x(), low[joint].y(), high[joint].y(), low[joint].z(), high[joint].z());
    }
    // The issue's ranges: knee 5-60, hip +30..-10; the ankle +-15 about its
    // standing angle (this foot's AF stands 7 deg plantarflexed).
    EXPECT_NEAR(low[1].x(), 5.0, 6.0);
    EXPECT_NEAR(high[1].x(), 60.0, 6.0);
    EXPECT_NEAR(high[0].x(), 30.0, 6.0);
    EXPECT_NEAR(low[0].x(), -10.0, 6.0);
    const double ankle = clinical_angles(standing, side, 2).x();
    EXPECT_NEAR(low[2].x() - ankle, -15.0, 6.0);
    EXPECT_NEAR(high[2].x() - ankle, 15.0, 6.0);
    // A few degrees elsewhere, about the standing angles; the ankle's
    // rotation also takes up the pelvis, hip and knee rotations while the
    // foot lies flat.
    for (int joint = 0; joint < 3; ++joint) {
      const Eigen::Vector3d at_rest = clinical_angles(standing, side, joint);
      for (int k = 1; k < 3; ++k) {
        const double limit = joint == 2 && k == 2 ? 16.0 : 10.0;
        EXPECT_LT(high[joint][k] - at_rest[k], limit) << joint << k;
        EXPECT_GT(low[joint][k] - at_rest[k], -limit) << joint << k;
      }
    }
  }
  // Left = right half a cycle (55 frames) later, to within the closure corrections.
  const auto& right = generated.truth.joint_angles[0][1];
  const auto& left = generated.truth.joint_angles[1][1];
  for (std::size_t n = 0; n + 55 < right.size(); n += 7) EXPECT_NEAR(left[n + 55].x(), right[n].x(), 3.0) << n;
}

TEST(GaitTrial, swing_foot_clears_the_ground) {
  const StandingSubject subject = hand_built_subject();
  const GaitTrial generated = generate_gait_trial(subject, exact());
  double lowest = 1e9;
  for (int side = 0; side < 2; ++side) {
    for (std::size_t n = 0; n < generated.truth.frame_count; ++n) {
      if (generated.truth.contact[side][n] != FootContact::swing) continue;
      const RigidTransform& foot = generated.truth.anatomical_to_global[3 + 3 * static_cast<std::size_t>(side)][n];
      lowest = std::min({lowest, foot(generated.truth.heel_in_foot[side]).y(), foot(generated.truth.toe_in_foot[side]).y()});
    }
  }
  std::printf("lowest heel or toe point in swing: %.2f mm above the ground\n", lowest - subject.heel[0].y());
  EXPECT_GT(lowest, subject.heel[0].y());
}

TEST(GaitTrial, is_bit_identical_for_a_seed) {
  GaitOptions options;
  options.duration_s = 2.0;
  const StandingSubject subject = hand_built_subject();
  const std::string first = format_pgd(generate_gait_trial(subject, options).trial);
  EXPECT_EQ(first, format_pgd(generate_gait_trial(subject, options).trial));
  options.seed = 2;
  EXPECT_NE(first, format_pgd(generate_gait_trial(subject, options).trial));
}

TEST(GaitTrial, pgd_round_trip_keeps_every_record) {
  GaitOptions options;
  options.duration_s = 1.0;
  const GaitTrial generated = generate_gait_trial(example_subject(), options);
  const std::string text = format_pgd(generated.trial);
  EXPECT_EQ(format_pgd(written_and_read(generated.trial)), text);
  const Trial& trial = generated.trial;
  EXPECT_EQ(trial_segments(trial).size(), 7u);
  for (const auto segment : segment_codes) {
    ASSERT_NE(find_dof(trial, segment), nullptr);
    EXPECT_EQ(find_dof(trial, segment)->frame_count(), 101u);
    EXPECT_DOUBLE_EQ(find_dof(trial, segment)->interval, 0.01);
    ASSERT_NE(find_urp(trial, segment), nullptr);
  }
  // Every landmark of the example with a segment, foot included.
  EXPECT_EQ(calibration_landmarks(trial).size(), calibration_landmarks(example_trial()).size());
}

TEST(GaitTrial, marker_noise_has_the_asked_sigma) {
  GaitOptions options;
  options.noise_mm = 0.5;
  const GaitTrial generated = generate_gait_trial(hand_built_subject(), options);
  // The cluster's four markers are centred on the technical origin, so the
  // refitted origin is off by the mean of four marker errors: sigma / 2 per axis.
  double sum = 0.0, squares = 0.0;
  std::size_t count = 0;
  double angle_squares = 0.0;
  for (std::size_t segment = 0; segment < 7; ++segment) {
    const DofRecord& dof = *find_dof(generated.trial, segment_codes[segment]);
    for (std::size_t n = 0; n < generated.truth.frame_count; ++n) {
      const RigidTransform exact_frame =
          compose(generated.truth.anatomical_to_global[segment][n], generated.truth.technical_to_anatomical[segment]);
      const RigidTransform noisy = technical_to_global(&dof.rows[6 * n]);
      for (int k = 0; k < 3; ++k) {
        const double e = noisy.translation[k] - exact_frame.translation[k];
        sum += e;
        squares += e * e;
        ++count;
      }
      const double angle = Eigen::AngleAxisd(noisy.rotation * exact_frame.rotation.transpose()).angle();
      angle_squares += angle * angle;
    }
  }
  const double mean = sum / static_cast<double>(count);
  const double sigma = std::sqrt(squares / static_cast<double>(count) - mean * mean);
  std::printf("origin error: mean %.4f mm, sigma %.4f mm (expected 0.25); rotation rms %.4f deg\n", mean, sigma,
              radians_to_degrees(std::sqrt(angle_squares / static_cast<double>(7 * generated.truth.frame_count))));
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sigma, 0.25, 0.25 * 0.05);
  options.noise_mm = 0.0;
  const GaitTrial exact_trial = generate_gait_trial(hand_built_subject(), options);
  EXPECT_NEAR(find_dof(exact_trial.trial, "RTH")->rows[3],
              compose(exact_trial.truth.anatomical_to_global[1][0], exact_trial.truth.technical_to_anatomical[1]).translation.x(),
              1e-9);
}

TEST(GaitTrial, refuses_missing_landmarks_and_bad_options) {
  StandingSubject subject = hand_built_subject();
  subject.landmarks.erase("LMM");
  try {
    generate_gait_trial(subject, GaitOptions{});
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("LMM"), std::string::npos) << error.what();
  }
  GaitOptions options;
  options.frame_rate_hz = 0.0;
  EXPECT_THROW(generate_gait_trial(hand_built_subject(), options), InputError);
  options = GaitOptions{};
  options.noise_mm = -1.0;
  EXPECT_THROW(generate_gait_trial(hand_built_subject(), options), InputError);
  options = GaitOptions{};
  options.cycle_s = 0.15;  // 15 frames
  EXPECT_THROW(generate_gait_trial(hand_built_subject(), options), InputError);
}

}  // namespace
}  // namespace vakhum::synthetic
