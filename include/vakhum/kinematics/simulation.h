#pragma once
// §6.3 put together: landmark trajectories of a whole trial, their CSV
// table, and the trajectories as TRC markers (kinematics/trc.h); the poses'
// table is kinematics/pose_table.h. Frames are numbered from 1 in every
// output, as in the guide; time is (frame - 1) * interval, in seconds from
// the first frame.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/trc.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// Called now and then with the frames done so far and the total.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Eq. 4: the segment's landmarks at 0-based `frame`,
/// A_ref,n = R_n A_ref + d_n with A_ref from Eq. 1.
LandmarkSet landmarks_at_frame(const Trial& trial, std::string_view segment, std::size_t frame,
                               SegmentLandmarks option, const LandmarkAssignment& overrides = {});

/// What a landmark simulation moves and leaves out.
struct SimulationSummary {
  std::vector<std::string> segments;       ///< segments moved, in Eq. 6 order
  std::size_t frames = 0;                  ///< largest frame count
  std::size_t rows = 0;                    ///< landmark positions (CSV data rows): frames x landmarks per segment
  std::vector<std::string> unmoved;        ///< landmarks whose segment has no DOF (or no URP) record
  std::vector<std::string> unassigned;     ///< landmarks with no segment (see segment_codes.h)
  std::vector<MissingMotion> without_motion;  ///< segments left out: no URP or DOF record (missing_motion.h)
};

/// A segment whose landmarks move: it has URP and DOF records and landmarks.
struct MovingSegmentLandmarks {
  std::string segment;
  const DofRecord* dof = nullptr;                ///< the trial's (which must outlive this)
  RigidTransform technical_to_global_reference;  ///< its URP
  LandmarkSet reference;                         ///< its landmarks in the reference posture (Eq. 1)

  /// Eq. 5 at 0-based frame n < dof->frame_count(): reference posture -> frame n.
  RigidTransform reference_to_frame(std::size_t n) const;
};

/// The landmarks of a trial that move, and what cannot.
struct LandmarkSimulation {
  std::vector<MovingSegmentLandmarks> moving;  ///< in Eq. 6 order
  SimulationSummary summary;
};

/// Eq. 1 for every segment that has URP and DOF records and landmarks; the
/// segments that lack one are left out and listed in summary.without_motion
/// (a caller that must not lose them checks segments_without_motion first).
LandmarkSimulation landmark_simulation(const Trial& trial, SegmentLandmarks option,
                                       const LandmarkAssignment& overrides = {});

/// Every landmark of the simulation at every frame (Eq. 4), mm, global frame:
/// the markers in the order of a frame's CSV rows (segment, then landmark),
/// frame n at time (n - 1) * interval, rate 1 / interval; a landmark whose
/// segment has fewer frames than the longest is NaN (not seen) after them.
/// InputError if the moving segments' sampling intervals differ or one is
/// not positive (a TRC file has one time column).
MarkerTrajectories landmark_trajectories(const LandmarkSimulation& simulation);

/// Writes every landmark of landmark_simulation(trial, option, overrides)
/// at every frame (Eq. 1 then Eq. 4):
///   frame,time,segment,landmark,x,y,z
/// Atomic. Returns the simulation's summary.
SimulationSummary write_landmark_trajectories_csv(const Trial& trial, SegmentLandmarks option,
                                                  const LandmarkAssignment& overrides,
                                                  const std::filesystem::path& path, const ProgressCallback& progress = {});

}  // namespace vakhum
