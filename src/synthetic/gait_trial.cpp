// Synthetic PGD trials from known joint angles: docs/synthetic-gait.md.
// Joint convention: /work notes "jcs-convention" = ERRATA frame annex,
// Grood & Suntay (J. Biomech. Eng. 105, 136-144, 1983), order z-x-y.
// Curves: typical adult walking (Perry & Burnfield, "Gait Analysis", 2010;
// Kadaba et al., J. Orthop. Res. 8, 383-392, 1990), read at 5 % steps.
// Marker-cluster refit: Umeyama, IEEE PAMI 13, 376-380, 1991 (Eigen::umeyama).
#include "vakhum/synthetic/gait_trial.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "vakhum/geometry/axis_rotation.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum::synthetic {
namespace {

using Pose = std::array<RigidTransform, 7>;                       // anatomical_to_global per segment
using Legs = std::array<std::array<Eigen::Vector3d, 3>, 2>;       // [side][joint] (a, b, c), radians

constexpr std::size_t max_frames = 1'000'000;

std::size_t thigh_of(int side) { return 1 + 3 * static_cast<std::size_t>(side); }
std::size_t proximal_of(int side, int joint) { return joint == 0 ? 0 : thigh_of(side) + static_cast<std::size_t>(joint) - 1; }
std::size_t distal_of(int side, int joint) { return thigh_of(side) + static_cast<std::size_t>(joint); }
std::size_t foot_of(int side) { return thigh_of(side) + 2; }
double side_sign(int side) { return side == 0 ? 1.0 : -1.0; }

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// ---- The JCS rotation and its inverse (the note's convention) -------------

Eigen::Matrix3d jcs_rotation(const Eigen::Vector3d& abc) {
  return rotation_about_z(abc.x()) * rotation_about_x(abc.y()) * rotation_about_y(abc.z());
}

// (a, b, c) with Rz(a) Rx(b) Ry(c) = r (kinematics/jcs_angles.h), radians.
// Used for the standing angles and the corrections that set a segment's
// orientation; the joint angles of the trial are generated forward.
Eigen::Vector3d jcs_angles_of(const Eigen::Matrix3d& r) {
  const JcsRotation jcs = jcs_decompose(r);
  return {jcs.a, jcs.b, jcs.c};
}

// ---- Typical curves -----------------------------------------------------

// A periodic curve: the first `harmonics` terms of the discrete Fourier
// series of 20 values at 0, 5, ..., 95 % of the cycle (the least-squares
// trigonometric fit of those values), degrees.
constexpr int harmonics = 6;
constexpr int knot_count = 20;
using Knots = std::array<double, knot_count>;

struct Curve {
  double mean = 0.0;
  std::array<double, harmonics> cosine{}, sine{};

  double operator()(double phase) const {
    double value = mean;
    for (int k = 1; k <= harmonics; ++k) {
      const double angle = 2.0 * pi * k * phase;
      value += cosine[k - 1] * std::cos(angle) + sine[k - 1] * std::sin(angle);
    }
    return value;
  }
};

Curve fourier_curve(const Knots& knots) {
  Curve curve;
  for (int j = 0; j < knot_count; ++j) curve.mean += knots[j] / knot_count;
  for (int k = 1; k <= harmonics; ++k) {
    for (int j = 0; j < knot_count; ++j) {
      const double angle = 2.0 * pi * k * j / knot_count;
      curve.cosine[k - 1] += 2.0 / knot_count * knots[j] * std::cos(angle);
      curve.sine[k - 1] += 2.0 / knot_count * knots[j] * std::sin(angle);
    }
  }
  return curve;
}

// Right side, clinical signs, degrees, 0 % = heel strike, 60 % = toe-off.
// The hip is the clinical curve less 10 deg, the hip flexion of quiet
// standing with its anterior pelvic tilt: these are deviations from the
// standing posture (docs/synthetic-gait.md).
struct WalkingCurves {
  // [joint] flexion, adduction, rotation
  std::array<std::array<Curve, 3>, 3> joint;
};

const WalkingCurves& walking_curves() {
  static const WalkingCurves curves = [] {
    const Knots hip_flexion = {22, 21, 19, 15.5, 11, 5.5, 0, -5.5, -10, -14.5, -19, -22, -19, -11, 0, 10, 17.5, 23, 24, 23};
    const Knots hip_adduction = {0, 3, 5, 6, 6, 5, 4, 3, 2, 1, 0, -2, -4, -5, -5, -4, -3, -2, -1, -0.5};
    const Knots hip_rotation = {0, 2, 4, 4, 4, 3, 3, 2, 1, 0, -1, -3, -4, -4, -3, -2, -1, 0, 0, 0};
    const Knots knee_flexion = {5, 13, 18, 20, 18, 14, 10, 7, 5, 6, 10, 20, 35, 48, 57, 60, 57, 45, 28, 12};
    const Knots knee_adduction = {0, 1, 2, 2, 2, 1.5, 1, 1, 1, 0.5, 0, -1, -2, -2.5, -2, -1.5, -1, -0.5, 0, 0};
    const Knots knee_rotation = {-2, 1, 4, 5, 4, 3, 2, 1, 0, -1, -2, -4, -5, -5, -4, -3, -2, -2, -2, -2};
    const Knots ankle_flexion = {0, -4, -5, -2, 2, 5, 7, 9, 10, 11, 9, 2, -10, -15, -8, 0, 5, 8, 6, 3};
    const Knots ankle_adduction = {2, 0, -2, -3, -3, -2, -1, 0, 1, 2, 3, 5, 6, 5, 3, 2, 2, 2, 2, 2};
    const Knots ankle_rotation = {0, -1, -2, -2, -2, -1, -1, 0, 0, 1, 1, 2, 3, 3, 2, 1, 1, 0, 0, 0};
    WalkingCurves c;
    c.joint[0] = {fourier_curve(hip_flexion), fourier_curve(hip_adduction), fourier_curve(hip_rotation)};
    c.joint[1] = {fourier_curve(knee_flexion), fourier_curve(knee_adduction), fourier_curve(knee_rotation)};
    c.joint[2] = {fourier_curve(ankle_flexion), fourier_curve(ankle_adduction), fourier_curve(ankle_rotation)};
    return c;
  }();
  return curves;
}

// Events of the walking cycle (fraction of a cycle from heel strike).
constexpr double foot_flat = 0.08;
constexpr double heel_off = 0.35;
constexpr double opposite_strike = 0.5;
constexpr double toe_off = 0.60;
constexpr double release = 0.10;          // the foot-flat and double-support corrections fade over 10 %
constexpr double landing_start = 0.85;    // the landing correction grows over 85-100 %
constexpr double landing_fade = 0.15;     // and fades over 0-15 %

// Clinical (flexion, adduction, rotation) -> JCS (a, b, c) and back.
Eigen::Vector3d jcs_of_clinical(int side, int joint, const Eigen::Vector3d& clinical) {
  const double flexion = joint == 1 ? -clinical.x() : clinical.x();
  return {flexion, side_sign(side) * clinical.y(), side_sign(side) * clinical.z()};
}
Eigen::Vector3d clinical_of_jcs(int side, int joint, const Eigen::Vector3d& abc) { return jcs_of_clinical(side, joint, abc); }

// ---- The standing model -------------------------------------------------

struct Model {
  Pose standing;  // AFs in the standing posture
  std::array<std::array<Eigen::Vector3d, 3>, 2> in_proximal, in_distal;  // joint centres, AF coordinates
  Legs standing_angles;
  std::array<Eigen::Vector3d, 2> heel, toe;  // contact points, foot AF coordinates
  std::array<Eigen::Vector3d, 2> heel_world;  // heel points, standing (global)
};

const Eigen::Vector3d& landmark(const StandingSubject& subject, const std::string& name) {
  const auto it = subject.landmarks.find(name);
  if (it == subject.landmarks.end()) {
    throw InputError("synthetic subject: landmark " + name + " is missing from the standing landmarks");
  }
  return it->second;
}

Model standing_model(const StandingSubject& subject) {
  // A manual-palpation table (Table 4 layout) of the standing landmarks: the
  // thigh's status-2 AC row is the hip centre FH, the point about which the
  // thigh turns (docs/synthetic-gait.md).
  LandmarkTable table;
  table.has_status = true;
  int number = 0;
  const auto add = [&](const std::string& name, int body, int status, const Eigen::Vector3d& p) {
    table.rows.push_back({++number, name, body, status, p});
  };
  for (const char* name : {"RAS", "LAS", "RPS", "LPS"}) add(name, 1, 1, landmark(subject, name));
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "R" : "L";
    const int base = 1 + 3 * side;
    for (const char* code : {"LE", "ME"}) add(s + code, base + 1, 1, landmark(subject, s + code));
    add(s + "AC", base + 1, 2, landmark(subject, s + "FH"));
    for (const char* code : {"LM", "MM", "HF", "TT"}) add(s + code, base + 2, 1, landmark(subject, s + code));
    for (const char* code : {"CA", "FM", "SM", "VM"}) add(s + code, base + 3, 1, landmark(subject, s + code));
  }
  const std::vector<AnatomicalFrame> frames = anatomical_frames(table, Protocol::manual_palpation);
  Model model;
  for (std::size_t i = 0; i < 7; ++i) model.standing[i] = frames[i].anatomical_to_table;
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "R" : "L";
    const std::array<Eigen::Vector3d, 3> centres = {
        landmark(subject, s + "FH"), 0.5 * (landmark(subject, s + "LE") + landmark(subject, s + "ME")),
        0.5 * (landmark(subject, s + "LM") + landmark(subject, s + "MM"))};
    for (int joint = 0; joint < 3; ++joint) {
      const RigidTransform& proximal = model.standing[proximal_of(side, joint)];
      const RigidTransform& distal = model.standing[distal_of(side, joint)];
      model.in_proximal[side][joint] = inverse(proximal)(centres[joint]);
      model.in_distal[side][joint] = inverse(distal)(centres[joint]);
      model.standing_angles[side][joint] = jcs_angles_of(proximal.rotation.transpose() * distal.rotation);
    }
    const RigidTransform global_to_foot = inverse(model.standing[foot_of(side)]);
    model.heel[side] = global_to_foot(subject.heel[side]);
    model.toe[side] = global_to_foot(subject.toe[side]);
    model.heel_world[side] = subject.heel[side];
  }
  return model;
}

// The AFs for a pelvis rotation and joint angles, pelvis origin at 0:
// R_distal = R_proximal Rz(a) Rx(b) Ry(c), the distal segment placed so
// that its joint centre is the proximal segment's.
Pose chain(const Model& model, const Eigen::Matrix3d& pelvis, const Legs& legs) {
  Pose pose;
  pose[0] = {pelvis, Eigen::Vector3d::Zero()};
  for (int side = 0; side < 2; ++side) {
    for (int joint = 0; joint < 3; ++joint) {
      const RigidTransform& proximal = pose[proximal_of(side, joint)];
      RigidTransform& distal = pose[distal_of(side, joint)];
      distal.rotation = proximal.rotation * jcs_rotation(legs[side][joint]);
      distal.translation = proximal(model.in_proximal[side][joint]) - distal.rotation * model.in_distal[side][joint];
    }
  }
  return pose;
}

Eigen::Vector3d contact_point(const Model& model, const Pose& pose, StanceAnchor anchor) {
  const int side = static_cast<int>(anchor.side);
  return pose[foot_of(side)](anchor.point == ContactPoint::heel ? model.heel[side] : model.toe[side]);
}

// The ankle angles that give the foot the orientation `foot` on this shank.
Eigen::Vector3d ankle_for(const Eigen::Matrix3d& shank, const Eigen::Matrix3d& foot) {
  return jcs_angles_of(shank.transpose() * foot);
}

// Corrections of one leg's hip a, hip b, knee a and ankle a (rad).
using Correction = Eigen::Vector4d;

// Damped least squares (Levenberg-Marquardt steps, numerical Jacobian) on
// a leg correction so that `point_of(correction)` reaches `target`: the
// smallest correction that does, and no blow-up where the leg is straight.
// Starts from `correction` and returns the solution; `residual` is raised
// to the distance left where the target is out of reach.
Correction solve_leg(const std::function<Eigen::Vector3d(const Correction&)>& point_of, const Eigen::Vector3d& target,
                     Correction correction, double& residual) {
  constexpr double step = 1e-6;       // rad
  constexpr double damping = 25.0;    // mm per rad: negligible unless the leg is near straight
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Eigen::Vector3d error = point_of(correction) - target;
    if (error.norm() < 1e-9) break;
    Eigen::Matrix<double, 3, 4> jacobian;
    for (int k = 0; k < 4; ++k) {
      Correction plus = correction, minus = correction;
      plus[k] += step;
      minus[k] -= step;
      jacobian.col(k) = (point_of(plus) - point_of(minus)) / (2.0 * step);
    }
    const Eigen::Matrix3d normal = jacobian * jacobian.transpose() + damping * damping * Eigen::Matrix3d::Identity();
    correction -= jacobian.transpose() * normal.ldlt().solve(error);
  }
  residual = std::max(residual, (point_of(correction) - target).norm());
  return correction;
}

Legs with_correction(Legs legs, int side, const Correction& correction) {
  legs[side][0].x() += correction[0];
  legs[side][0].y() += correction[1];
  legs[side][1].x() += correction[2];
  legs[side][2].x() += correction[3];
  return legs;
}

// ---- Walking ------------------------------------------------------------

struct SideState {
  double landing_hip = 0.0;  // rad of hip flexion added at heel strike
  bool landing_solved = false;
  Correction trailing = Correction::Zero();
  Correction trailing_at_toe_off = Correction::Zero();
  Eigen::Vector3d toe_target = Eigen::Vector3d::Zero();
  bool has_toe_target = false;
};

struct WalkState {
  std::array<SideState, 2> side;
  double closure_mm = 0.0;  // largest distance the double-support correction left
  bool started = false;
  StanceAnchor anchor;
  Eigen::Vector3d anchor_world = Eigen::Vector3d::Zero();
};

struct Frame {
  Pose pose;
  Legs legs;
  StanceAnchor anchor;
  std::array<FootContact, 2> contact{};
};

double wrap(double phase) { return phase - std::floor(phase); }

StanceAnchor walking_anchor(double phase) {
  if (phase < heel_off) return {Side::right, ContactPoint::heel};
  if (phase < opposite_strike) return {Side::right, ContactPoint::toe};
  if (phase < opposite_strike + heel_off) return {Side::left, ContactPoint::heel};
  return {Side::left, ContactPoint::toe};
}

bool same(StanceAnchor a, StanceAnchor b) { return a.side == b.side && a.point == b.point; }

double landing_weight(double phase) {
  if (phase >= landing_start) return smoothstep((phase - landing_start) / (1.0 - landing_start));
  if (phase < landing_fade) return 1.0 - smoothstep(phase / landing_fade);
  return 0.0;
}

Eigen::Matrix3d walking_pelvis(const Model& model, double phase) {
  // About the global axes, applied to the standing pelvis: tilt (twice a
  // cycle), obliquity (right side up in right loading response), rotation
  // (right side forward at right heel strike); degrees.
  const double tilt = 1.5 * std::sin(4.0 * pi * phase);
  const double obliquity = -4.0 * std::sin(2.0 * pi * (phase + 0.05));
  const double rotation = 5.0 * std::cos(2.0 * pi * phase);
  return jcs_rotation(Eigen::Vector3d(degrees_to_radians(tilt), degrees_to_radians(obliquity),
                                      degrees_to_radians(rotation))) *
         model.standing[0].rotation;
}

// One frame at right-side phase `phase`; updates the state.
Frame walking_frame(const Model& model, double phase, double ground_y, WalkState& state) {
  const WalkingCurves& curves = walking_curves();
  Frame frame;
  const Eigen::Matrix3d pelvis = walking_pelvis(model, phase);
  std::array<double, 2> phases = {phase, wrap(phase + 0.5)};
  Legs& legs = frame.legs;
  for (int side = 0; side < 2; ++side) {
    const double p = phases[side];
    for (int joint = 0; joint < 3; ++joint) {
      const Eigen::Vector3d clinical(curves.joint[joint][0](p), curves.joint[joint][1](p), curves.joint[joint][2](p));
      Eigen::Vector3d abc = jcs_of_clinical(side, joint, clinical);
      for (int k = 0; k < 3; ++k) abc[k] = degrees_to_radians(abc[k]);
      legs[side][joint] = model.standing_angles[side][joint] + abc;
    }
    legs[side][0].x() += landing_weight(p) * state.side[side].landing_hip;
    frame.contact[side] = p < heel_off ? FootContact::heel : p < toe_off ? FootContact::toe : FootContact::swing;
  }
  // Foot flat: from foot-flat to heel-off the stance foot lies as it stands.
  for (int side = 0; side < 2; ++side) {
    const double p = phases[side];
    if (p >= heel_off + release) continue;
    const double weight = p < foot_flat ? smoothstep(p / foot_flat)
                          : p < heel_off ? 1.0
                                         : 1.0 - smoothstep((p - heel_off) / release);
    const Eigen::Matrix3d shank =
        pelvis * jcs_rotation(legs[side][0]) * jcs_rotation(legs[side][1]);
    const Eigen::Vector3d flat = ankle_for(shank, model.standing[foot_of(side)].rotation);
    legs[side][2] = (1.0 - weight) * legs[side][2] + weight * flat;
  }
  const StanceAnchor scheduled = walking_anchor(phase);
  // The anchor that fixes this frame's translation: the previous one when
  // the schedule switches (the new anchor then stays where it is).
  const StanceAnchor fixing = state.started ? state.anchor : scheduled;
  const int fixing_side = static_cast<int>(fixing.side);
  Pose pose = chain(model, pelvis, legs);
  if (!state.started) {
    state.anchor_world = model.heel_world[0];
    state.anchor_world.y() = ground_y;
  }
  const Eigen::Vector3d translation = state.anchor_world - contact_point(model, pose, fixing);
  // Double support: the trailing toe stays where it was anchored.
  for (int side = 0; side < 2; ++side) {
    SideState& s = state.side[side];
    const double p = phases[side];
    if (p >= opposite_strike && p < toe_off && side != fixing_side) {
      const StanceAnchor toe{static_cast<Side>(side), ContactPoint::toe};
      if (!s.has_toe_target) {
        s.toe_target = contact_point(model, pose, toe) + translation;
        s.has_toe_target = true;
      }
      s.trailing = solve_leg(
          [&](const Correction& delta) -> Eigen::Vector3d {
            return contact_point(model, chain(model, pelvis, with_correction(legs, side, delta)), toe) + translation;
          },
          s.toe_target, s.trailing, state.closure_mm);
      s.trailing_at_toe_off = s.trailing;
    } else if (p >= toe_off && p < toe_off + release) {
      s.trailing = (1.0 - smoothstep((p - toe_off) / release)) * s.trailing_at_toe_off;
    } else if (p < opposite_strike) {
      s.trailing.setZero();
    }
    legs = with_correction(legs, side, s.trailing);
  }
  pose = chain(model, pelvis, legs);
  for (RigidTransform& segment : pose) segment.translation += translation;
  if (!state.started || !same(scheduled, state.anchor)) {
    if (state.started) state.anchor_world = contact_point(model, pose, scheduled);
    if (scheduled.point == ContactPoint::toe) {
      SideState& s = state.side[static_cast<int>(scheduled.side)];
      s.toe_target = state.anchor_world;
      s.has_toe_target = true;
    }
    state.anchor = scheduled;
    state.started = true;
  }
  frame.anchor = fixing;
  frame.pose = pose;
  return frame;
}

std::vector<Frame> walking_frames(const Model& model, std::size_t warm_up, std::size_t count, double rate,
                                  double cycle, double& closure_mm) {
  const double ground_y = model.heel_world[0].y();
  const auto phase_of = [&](std::size_t n) {
    // (1e-9 of a cycle late, so that an event on a frame is on it, not a rounding before it)
    const double t = (static_cast<double>(n) - static_cast<double>(warm_up)) / rate;
    return wrap(t / cycle + 1e-9);
  };
  WalkState state;
  std::vector<Frame> frames;
  frames.reserve(count);
  for (std::size_t n = 0; n < warm_up + count; ++n) {
    const double phase = phase_of(n);
    Frame frame = walking_frame(model, phase, ground_y, state);
    // Landing: once the swing leg's hip starts its landing correction,
    // solve it so that the heel touches the ground at heel strike (the
    // pelvis of that frame depends only on the other foot).
    for (int side = 0; side < 2; ++side) {
      SideState& s = state.side[side];
      const double p = wrap(phase + 0.5 * side);
      if (p >= landing_fade && p < landing_start) s.landing_solved = false;
      if (p < landing_start || s.landing_solved) continue;
      std::size_t strike = n + 1;
      while (wrap(phase_of(strike) + 0.5 * side) >= wrap(phase_of(strike - 1) + 0.5 * side)) ++strike;
      const double strike_phase = phase_of(strike);
      const auto heel_height = [&](double hip) {
        WalkState trial = state;
        trial.side[side].landing_hip = hip;
        const Frame at_strike = walking_frame(model, strike_phase, ground_y, trial);
        return contact_point(model, at_strike.pose, {static_cast<Side>(side), ContactPoint::heel}).y() - ground_y;
      };
      double x0 = 0.0, x1 = degrees_to_radians(2.0);
      double f0 = heel_height(x0), f1 = heel_height(x1);
      for (int iteration = 0; iteration < 30 && std::abs(f1) > 1e-9 && f1 != f0; ++iteration) {
        const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
        x0 = x1;
        f0 = f1;
        x1 = x2;
        f1 = heel_height(x1);
      }
      s.landing_hip = x1;
      s.landing_solved = true;
    }
    if (n >= warm_up) {
      frames.push_back(std::move(frame));
      closure_mm = std::max(closure_mm, state.closure_mm);
    }
    state.closure_mm = 0.0;
  }
  return frames;
}

// ---- Sit to stand -------------------------------------------------------

// Standing fraction over one cycle: seated 0-10 %, rise 10-45 %, standing
// 45-60 %, sit down 60-95 %, seated 95-100 %.
struct SitToStand {
  double standing;  // 0 seated .. 1 standing
  double bend;      // 0 .. 1 .. 0 over each rise and sit down
};

SitToStand sit_to_stand_profile(double phase) {
  if (phase >= 0.1 && phase < 0.45) {
    const double x = (phase - 0.1) / 0.35;
    return {smoothstep(x), std::sin(pi * x) * std::sin(pi * x)};
  }
  if (phase >= 0.45 && phase < 0.6) return {1.0, 0.0};
  if (phase >= 0.6 && phase < 0.95) {
    const double x = (phase - 0.6) / 0.35;
    return {1.0 - smoothstep(x), std::sin(pi * x) * std::sin(pi * x)};
  }
  return {0.0, 0.0};
}

// Both feet stay as they stand. Prescribed: knee flexion 100 deg seated,
// ankle dorsiflexion 15 deg seated (+5 during the movement), pelvis
// anterior tilt 10 deg seated (+15 during the movement); the hips follow.
std::vector<Frame> sit_to_stand_frames(const Model& model, std::size_t count, double rate, double cycle,
                                       double& closure_mm) {
  std::vector<Frame> frames;
  frames.reserve(count);
  std::array<Correction, 2> corrections = {Correction::Zero(), Correction::Zero()};
  for (std::size_t n = 0; n < count; ++n) {
    const double phase = wrap(static_cast<double>(n) / rate / cycle);
    const SitToStand profile = sit_to_stand_profile(phase);
    const double seated = 1.0 - profile.standing;
    const double tilt = -degrees_to_radians(10.0 * seated + 15.0 * profile.bend);  // anterior: -a
    const Eigen::Matrix3d pelvis = rotation_about_z(tilt) * model.standing[0].rotation;
    Frame frame;
    Legs& legs = frame.legs;
    for (int side = 0; side < 2; ++side) {
      legs[side][1] = model.standing_angles[side][1] +
                      jcs_of_clinical(side, 1, Eigen::Vector3d(degrees_to_radians(100.0 * seated), 0, 0));
      legs[side][2] = model.standing_angles[side][2] +
                      jcs_of_clinical(side, 2, Eigen::Vector3d(degrees_to_radians(15.0 * seated + 5.0 * profile.bend), 0, 0));
      // The thigh that puts the foot as it stands, and the hip between it
      // and the pelvis.
      const Eigen::Matrix3d thigh = model.standing[foot_of(side)].rotation * jcs_rotation(legs[side][2]).transpose() *
                                    jcs_rotation(legs[side][1]).transpose();
      legs[side][0] = jcs_angles_of(pelvis.transpose() * thigh);
      frame.contact[side] = FootContact::flat;
    }
    // The pelvis translation that best fits both heels, then each leg
    // closes on its own heel: hip a, hip b and knee a corrected, the ankle
    // keeping the foot as it stands.
    const Pose uncorrected = chain(model, pelvis, legs);
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    for (int side = 0; side < 2; ++side) {
      translation += 0.5 * (model.heel_world[side] - contact_point(model, uncorrected, {static_cast<Side>(side), ContactPoint::heel}));
    }
    for (int side = 0; side < 2; ++side) {
      const auto corrected_legs = [&](const Correction& d) {
        Legs corrected = with_correction(legs, side, d);
        const Eigen::Matrix3d shank = pelvis * jcs_rotation(corrected[side][0]) * jcs_rotation(corrected[side][1]);
        corrected[side][2] = ankle_for(shank, model.standing[foot_of(side)].rotation);
        return corrected;
      };
      const StanceAnchor heel{static_cast<Side>(side), ContactPoint::heel};
      corrections[side] = solve_leg(
          [&](const Correction& d) -> Eigen::Vector3d {
            return contact_point(model, chain(model, pelvis, corrected_legs(d)), heel) + translation;
          },
          model.heel_world[side], corrections[side], closure_mm);
      legs = corrected_legs(corrections[side]);
    }
    frame.pose = chain(model, pelvis, legs);
    for (RigidTransform& segment : frame.pose) segment.translation += translation;
    frame.anchor = {Side::right, ContactPoint::heel};  // both feet are still; the right heel is named
    frames.push_back(std::move(frame));
  }
  return frames;
}

// ---- Technical frames, noise and the PGD --------------------------------

// The marker cluster of each segment, a fixed offset from its AF
// (technical_to_anatomical): rotation vector (deg) and origin (mm, AF
// coordinates); z and the x, y rotation components mirrored on the left.
RigidTransform cluster_offset(std::size_t segment) {
  struct Offset {
    double rx, ry, rz, x, y, z;
  };
  static constexpr std::array<Offset, 4> offsets = {{
      {6.0, -12.0, 8.0, -140.0, 20.0, 0.0},   // pelvis: sacral cluster
      {-8.0, 15.0, 12.0, 20.0, 220.0, 70.0},  // thigh: lateral, mid-thigh
      {10.0, -14.0, 6.0, 30.0, 200.0, 50.0},  // shank: lateral, mid-shank
      {-6.0, 9.0, -10.0, 80.0, 45.0, 10.0},   // foot: dorsum
  }};
  const bool left = segment >= 4;
  const Offset& o = offsets[segment == 0 ? 0 : (segment - 1) % 3 + 1];
  const double m = left ? -1.0 : 1.0;
  return rigid_transform_from_vector(
      Eigen::Vector3d(degrees_to_radians(m * o.rx), degrees_to_radians(m * o.ry), degrees_to_radians(o.rz)),
      Eigen::Vector3d(o.x, o.y, m * o.z));
}

// Four virtual markers in the technical frame: a regular tetrahedron of
// 40 * sqrt(3) mm radius centred on the origin.
Eigen::Matrix<double, 3, 4> cluster_markers() {
  Eigen::Matrix<double, 3, 4> markers;
  markers << 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1, 1;
  return 40.0 * markers;
}

// Standard normal deviates, deterministic for a seed: std::mt19937_64
// (fully specified by the standard), 53-bit uniforms u = (bits >> 11 + 1) / 2^53
// in (0, 1], and the Box-Muller transform sqrt(-2 ln u1) (cos, sin)(2 pi u2).
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : engine_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * pi * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * pi * u2);
  }

 private:
  double uniform() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

void write_six(std::vector<double>& rows, const RigidTransform& transform) {
  const Eigen::Vector3d rotation = rotation_vector_from_matrix(transform.rotation);
  for (int k = 0; k < 3; ++k) rows.push_back(radians_to_degrees(rotation[k]));
  for (int k = 0; k < 3; ++k) rows.push_back(transform.translation[k]);
}

double cycle_of(const GaitOptions& options) {
  return options.cycle_s == 0.0 ? default_cycle_s(options.task) : options.cycle_s;
}

void check_options(const GaitOptions& options) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(options.duration_s)) throw InputError("synthetic trial: the duration must be > 0 s");
  if (!positive(options.frame_rate_hz)) throw InputError("synthetic trial: the frame rate must be > 0 Hz");
  const double cycle = cycle_of(options);
  if (!positive(cycle) || cycle * options.frame_rate_hz < 20.0) {
    throw InputError("synthetic trial: the cycle must last at least 20 frames (" + std::to_string(20.0 / options.frame_rate_hz) +
                     " s at this rate)");
  }
  if (!std::isfinite(options.noise_mm) || options.noise_mm < 0.0) {
    throw InputError("synthetic trial: the marker noise must be >= 0 mm");
  }
  if (options.duration_s * options.frame_rate_hz + 1.0 > static_cast<double>(max_frames)) {
    throw InputError("synthetic trial: more than " + std::to_string(max_frames) + " frames");
  }
}

}  // namespace

std::string_view gait_task_name(GaitTask task) { return task == GaitTask::walking ? "walking" : "sit_to_stand"; }

double default_cycle_s(GaitTask task) { return task == GaitTask::walking ? 1.1 : 4.0; }

GaitTrial generate_gait_trial(const StandingSubject& subject, const GaitOptions& options) {
  check_options(options);
  const Model model = standing_model(subject);
  const double rate = options.frame_rate_hz;
  const double cycle = cycle_of(options);
  const std::size_t count = static_cast<std::size_t>(std::llround(options.duration_s * rate)) + 1;
  GaitTrial result;
  std::vector<Frame> frames;
  if (options.task == GaitTask::walking) {
    // Two cycles before the first frame, so that the trial starts at a
    // right heel strike in the steady state.
    const std::size_t warm_up = static_cast<std::size_t>(std::llround(2.0 * cycle * rate));
    frames = walking_frames(model, warm_up, count, rate, cycle, result.truth.closure_mm);
    // Progression starts where the subject stands.
    const Eigen::Vector3d shift(model.standing[0].translation.x() - frames.front().pose[0].translation.x(), 0.0,
                                model.standing[0].translation.z() - frames.front().pose[0].translation.z());
    for (Frame& frame : frames) {
      for (RigidTransform& segment : frame.pose) segment.translation += shift;
    }
  } else {
    frames = sit_to_stand_frames(model, count, rate, cycle, result.truth.closure_mm);
  }

  GaitTruth& truth = result.truth;
  truth.interval_s = 1.0 / rate;
  truth.frame_count = count;
  truth.heel_in_foot = model.heel;
  truth.toe_in_foot = model.toe;
  for (std::size_t segment = 0; segment < 7; ++segment) {
    truth.technical_to_anatomical[segment] = cluster_offset(segment);
    truth.anatomical_to_global[segment].reserve(count);
  }
  for (const Frame& frame : frames) {
    for (std::size_t segment = 0; segment < 7; ++segment) truth.anatomical_to_global[segment].push_back(frame.pose[segment]);
    for (int side = 0; side < 2; ++side) {
      for (int joint = 0; joint < 3; ++joint) {
        Eigen::Vector3d clinical = clinical_of_jcs(side, joint, frame.legs[side][joint]);
        for (int k = 0; k < 3; ++k) clinical[k] = radians_to_degrees(clinical[k]);
        truth.joint_angles[side][joint].push_back(clinical);
      }
      truth.contact[side].push_back(frame.contact[side]);
    }
    truth.anchor.push_back(frame.anchor);
  }

  // The PGD: CAL of every landmark with a segment, URP and DOF per segment.
  Trial& trial = result.trial;
  const std::string header = "-3 -2";
  std::array<RigidTransform, 7> standing_technical;
  for (std::size_t segment = 0; segment < 7; ++segment) {
    standing_technical[segment] = compose(model.standing[segment], truth.technical_to_anatomical[segment]);
  }
  for (std::size_t segment = 0; segment < 7; ++segment) {
    const RigidTransform global_to_technical = inverse(standing_technical[segment]);
    for (const auto& [name, position] : subject.landmarks) {
      if (segment_of_landmark(name) != segment_codes[segment]) continue;
      trial.records.emplace_back(CalRecord{name, header, global_to_technical(position)});
    }
  }
  for (std::size_t segment = 0; segment < 7; ++segment) {
    std::vector<double> six;
    write_six(six, standing_technical[segment]);
    trial.records.emplace_back(UrpRecord{std::string(segment_codes[segment]), header, false,
                                         Eigen::Vector3d(six[0], six[1], six[2]),
                                         Eigen::Vector3d(six[3], six[4], six[5])});
  }
  std::array<DofRecord, 7> dofs;
  for (std::size_t segment = 0; segment < 7; ++segment) {
    dofs[segment].segment = std::string(segment_codes[segment]);
    dofs[segment].header_fields = header;
    dofs[segment].interval = truth.interval_s;
    dofs[segment].third_field = 0.0;
    dofs[segment].rows.reserve(6 * count);
  }
  NormalDeviates normal(options.seed);
  const Eigen::Matrix<double, 3, 4> markers = cluster_markers();
  for (std::size_t n = 0; n < count; ++n) {
    for (std::size_t segment = 0; segment < 7; ++segment) {
      const RigidTransform technical =
          compose(truth.anatomical_to_global[segment][n], truth.technical_to_anatomical[segment]);
      if (options.noise_mm == 0.0) {
        write_six(dofs[segment].rows, technical);
        continue;
      }
      Eigen::Matrix<double, 3, 4> measured = (technical.rotation * markers).colwise() + technical.translation;
      for (int marker = 0; marker < 4; ++marker) {
        for (int k = 0; k < 3; ++k) measured(k, marker) += options.noise_mm * normal.next();
      }
      const Eigen::Matrix4d fit = Eigen::umeyama(markers, measured, false);
      write_six(dofs[segment].rows, {fit.topLeftCorner<3, 3>(), fit.topRightCorner<3, 1>()});
    }
  }
  for (DofRecord& dof : dofs) trial.records.emplace_back(std::move(dof));
  return result;
}

}  // namespace vakhum
