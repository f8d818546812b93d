// Joint angles of a PGD trial: AFs from CAL (§6.1, §7.3, Eq. 10-12) carried
// by the DOF rows (§6.3), decomposed in the Grood & Suntay JCS (z-x-y).
#include "vakhum/kinematics/joint_angles.h"

#include <array>
#include <string>

#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

// A segment's AF and DOF record: its AF in the global frame at each frame.
struct MovingFrame {
  Eigen::Matrix3d anatomical_to_technical;
  const DofRecord* dof = nullptr;

  Eigen::Matrix3d anatomical_to_global(std::size_t frame) const {
    return technical_to_global(&dof->rows[6 * frame]).rotation * anatomical_to_technical;
  }
};

MovingFrame moving_frame(const Trial& trial, std::string_view segment, const LandmarkAssignment& overrides,
                         HipCentre hip_centre) {
  return {segment_anatomical_frame(trial, segment, overrides, hip_centre).anatomical_to_table.rotation,
          &segment_dof(trial, segment)};
}

}  // namespace

JointAngles joint_angles(const Trial& trial, const std::vector<Side>& sides, const LandmarkAssignment& overrides,
                         HipCentre hip_centre) {
  const MovingFrame pelvis = moving_frame(trial, "IPE", overrides, hip_centre);
  JointAngles result;
  result.frames = pelvis.dof->frame_count();
  result.interval = pelvis.dof->interval;
  for (const Side side : sides) {
    const std::string s = side == Side::right ? "R" : "L";
    const std::array<MovingFrame, 4> chain = {pelvis, moving_frame(trial, s + "TH", overrides, hip_centre),
                                              moving_frame(trial, s + "SH", overrides, hip_centre),
                                              moving_frame(trial, s + "FO", overrides, hip_centre)};
    for (std::size_t i = 1; i < chain.size(); ++i) {
      if (chain[i].dof->frame_count() != result.frames) {
        throw InputError("segment " + chain[i].dof->segment + " (" + std::string(segment_name(chain[i].dof->segment)) +
                         ") has " + std::to_string(chain[i].dof->frame_count()) +
                         " DOF frames and the pelvis (IPE) " + std::to_string(result.frames) +
                         ": the joint angles need every segment at every frame");
      }
    }
    const std::size_t first = result.series.size();
    for (const Joint joint : {Joint::hip, Joint::knee, Joint::ankle}) {
      JointAngleSeries series;
      series.side = side;
      series.joint = joint;
      series.flexion.reserve(result.frames);
      series.adduction.reserve(result.frames);
      series.rotation.reserve(result.frames);
      result.series.push_back(std::move(series));
    }
    for (std::size_t n = 0; n < result.frames; ++n) {
      std::array<Eigen::Matrix3d, 4> global;
      for (std::size_t i = 0; i < chain.size(); ++i) global[i] = chain[i].anatomical_to_global(n);
      for (std::size_t j = 0; j < 3; ++j) {
        JointAngleSeries& series = result.series[first + j];
        JcsRotation jcs;
        try {
          jcs = jcs_decompose(global[j].transpose() * global[j + 1]);
        } catch (const InputError& error) {
          throw InputError("frame " + std::to_string(n + 1) + ", " + std::string(side_name(side)) + " " +
                           std::string(joint_name(series.joint)) + ": " + error.what());
        }
        const ClinicalAngles angles = clinical_angles(series.joint, side, jcs);
        series.flexion.push_back(angles.flexion);
        series.adduction.push_back(angles.adduction);
        series.rotation.push_back(angles.rotation);
      }
    }
  }
  return result;
}

}  // namespace vakhum
