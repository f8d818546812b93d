#pragma once
// The joint angles of a trial (kinematics/joint_angles.h) as an OpenSim
// storage table (kinematics/opensim_storage.h), for `vakhum pgd angles -o
// angles.mot`. One column per angle, for each side in the order of
// JointAngles::series (s = r or l):
//
//   hip_flexion_s   hip_adduction_s    hip_rotation_s
//   knee_angle_s    knee_adduction_s   knee_rotation_s
//   ankle_angle_s   ankle_inversion_s  ankle_rotation_s
//
// The hip's three names, knee_angle and ankle_angle are the coordinates of
// OpenSim's gait models (gait2392, Rajagopal 2016), so that the file plays
// back on them; the other four are ours (those models have no such
// coordinate). Values are the clinical angles of kinematics/jcs_angles.h in
// degrees; the shared names then have the models' signs on both sides
// (flexion, adduction, internal rotation, dorsiflexion positive), except
// knee_angle in gait2392, gait2354 and gait10dof18musc, whose knee flexion
// is negative (range -120..10 deg): KneeFlexion::negative. What is known
// and what is guessed: docs/opensim.md.

#include <string>

#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/opensim_storage.h"

namespace vakhum {

/// The sign of knee flexion in the knee_angle columns.
enum class KneeFlexion {
  positive,  ///< ours (jcs_angles.h) and Rajagopal 2016's (range 0..120 deg)
  negative   ///< gait2392's, gait2354's, gait10dof18musc's (range -120..10 deg)
};

/// The storage table named `name`: time (frame - 1) * interval in s, then
/// the nine columns of each side, in degrees (inDegrees=yes).
OpenSimStorage joint_angles_storage(const JointAngles& angles, std::string name,
                                    KneeFlexion knee = KneeFlexion::positive);

}  // namespace vakhum
