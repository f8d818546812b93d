#pragma once
// A synthetic PGD trial of a known subject, generated from known joint
// angles (issue 9 §1 "Kinematics (chapter VI)"; guide chapter VI, §6.1-6.3).
// The algorithm, its curves and what is a modelling choice are in
// docs/synthetic-gait.md. In short:
//  - anatomical frames (AFs) from the standing landmarks with the manual
//    protocol recipes of the §7.3 summary (landmarks/anatomical_frame.h);
//  - joints after the JCS note (Grood & Suntay, order z-x-y):
//    R_distal = R_proximal Rz(a) Rx(b) Ry(c), hip = pelvis -> thigh,
//    knee = thigh -> shank, ankle = shank -> foot; joint centres: hip = FH,
//    knee = mid(LE, ME), ankle = mid(LM, MM), each shared by the two
//    segments it joins;
//  - each angle = its value in the standing posture + a typical walking (or
//    sit-to-stand) curve, left = right half a cycle later, with three
//    closure corrections that keep the feet on the ground;
//  - the pelvis translation at each frame puts the stance anchor (heel from
//    heel strike, toe from heel-off, switching feet at double support) at
//    its world position, so that the stance foot does not slide;
//  - technical frames = AF composed with a fixed marker-cluster offset; CAL
//    = landmarks in the technical frame, URP = technical_to_global standing,
//    DOF = technical_to_global per frame refitted (Umeyama) to four virtual
//    markers with seeded Gaussian noise.
// Output is bit-identical for a seed on one platform (std::mt19937_64 and a
// Box-Muller transform of its bits; the libm's log/cos/sin are the only
// platform dependence).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/kinematics/jcs_angles.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum::synthetic {

/// The subject standing upright in the global frame (ERRATA "Reference
/// frames": y up, x anterior, z right; mm).
struct StandingSubject {
  /// Table 4 landmarks of both sides by name (RAS LAS RPS LPS IS2 ...,
  /// RFH RGT RLE RME ..., RTT RHF RMM RLM ..., RCA RFM RSM RVM ...). The AF
  /// recipes need RAS LAS RPS LPS and, per side, FH LE ME LM MM HF TT CA FM
  /// SM VM; every landmark that has a segment (segment_of_landmark) becomes
  /// a CAL record.
  std::map<std::string, Eigen::Vector3d, std::less<>> landmarks;
  /// Per side (0 right, 1 left): the points of the sole that touch the
  /// ground under the heel and under the metatarsal heads (the toe rocker).
  /// The ground is the horizontal plane through the right heel point.
  std::array<Eigen::Vector3d, 2> heel = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> toe = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

enum class GaitTask { walking, sit_to_stand };

/// "walking", "sit_to_stand" (the task words of the database names).
std::string_view gait_task_name(GaitTask task);

struct GaitOptions {
  GaitTask task = GaitTask::walking;
  double duration_s = 10.0;       ///< frames = round(duration * rate) + 1
  double cycle_s = 0.0;           ///< one gait cycle, or one rise and sit; 0: default_cycle_s(task)
  double frame_rate_hz = 100.0;   ///< DOF interval = 1 / rate
  double noise_mm = 0.5;          ///< sigma of each virtual marker coordinate; 0 = the exact trial
  std::uint64_t seed = 1;         ///< std::mt19937_64 seed of the marker noise
};

/// The default cycle of a task: 1.1 s walking, 4 s sit_to_stand.
double default_cycle_s(GaitTask task);

// Side and Joint are kinematics/jcs_angles.h's (right, left; hip, knee, ankle).
enum class ContactPoint : std::uint8_t { heel, toe };

/// What a foot does at a frame.
enum class FootContact : std::uint8_t {
  swing,  ///< off the ground
  heel,   ///< on the ground by its heel point (heel strike to heel-off)
  toe,    ///< on the ground by its toe point (heel-off to toe-off)
  flat    ///< heel and toe point both still (sit_to_stand)
};

/// The contact point whose world position fixes the pelvis translation.
struct StanceAnchor {
  Side side = Side::right;
  ContactPoint point = ContactPoint::heel;
};

/// What the trial was generated from, frame by frame.
struct GaitTruth {
  double interval_s = 0.01;
  std::size_t frame_count = 0;
  /// joint_angles[side][joint][frame] = (flexion, adduction, rotation),
  /// degrees, with the clinical signs of the JCS note: flexion = hip +a,
  /// knee -a, ankle +a; adduction = right +b, left -b; rotation = right +c,
  /// left -c, where Rz(a) Rx(b) Ry(c) = R_proximal^T R_distal.
  std::array<std::array<std::vector<Eigen::Vector3d>, 3>, 2> joint_angles;
  /// anatomical_to_global[segment][frame], segments in the order of
  /// segment_codes (IPE RTH RSH RFO LTH LSH LFO).
  std::array<std::vector<RigidTransform>, 7> anatomical_to_global;
  /// Each segment's fixed marker-cluster offset: technical_to_global =
  /// anatomical_to_global o technical_to_anatomical.
  std::array<RigidTransform, 7> technical_to_anatomical;
  /// The stance anchor that fixed each frame's pelvis translation (at a
  /// switch, the outgoing one: the incoming one stays where it then is).
  /// sit_to_stand: both feet are still; the right heel is named.
  std::vector<StanceAnchor> anchor;
  /// contact[side][frame].
  std::array<std::vector<FootContact>, 2> contact;
  /// The largest distance (mm) the closure corrections could not make up,
  /// over the trial: the trailing toe in double support (walking), the left
  /// heels (sit_to_stand). Below 0.1 mm for a subject of ordinary build
  /// (1e-9 walking); a foot or leg of odd proportions may leave more, and
  /// then that foot slides by as much.
  double closure_mm = 0.0;
  /// The subject's contact points in its foot's AF (heel, toe per side).
  std::array<Eigen::Vector3d, 2> heel_in_foot, toe_in_foot;
};

struct GaitTrial {
  Trial trial;      ///< CAL (every segment, both sides), URP and DOF of the 7 segments
  GaitTruth truth;
};

/// Generates the trial. Throws InputError when a landmark the recipes need
/// is missing or degenerate, or when an option is out of range (duration
/// and rate > 0, cycle >= 0 with at least 20 frames a cycle, noise >= 0, at
/// most 10^6 frames).
GaitTrial generate_gait_trial(const StandingSubject& subject, const GaitOptions& options);

}  // namespace vakhum::synthetic
