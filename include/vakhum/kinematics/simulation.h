#pragma once
// §6.3 put together: poses and landmark trajectories of a whole trial, and
// their CSV tables. Frames are numbered from 1 in every output, as in the
// guide; time is (frame - 1) * interval, in seconds from the first frame.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// Called now and then with the frames done so far and the total.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Eq. 4: the segment's landmarks at 0-based `frame`,
/// A_ref,n = R_n A_ref + d_n with A_ref from Eq. 1.
LandmarkSet landmarks_at_frame(const Trial& trial, std::string_view segment, std::size_t frame,
                               SegmentLandmarks option, const LandmarkAssignment& overrides = {});

/// Writes R_n and d_n (Eq. 5) of every frame of every listed segment:
///   frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz
/// rows ordered by frame, then segment in the given order. Atomic.
void write_pose_table_csv(const Trial& trial, const std::vector<std::string>& segments,
                          const std::filesystem::path& path, const ProgressCallback& progress = {});

/// What write_landmark_trajectories_csv simulated.
struct SimulationSummary {
  std::vector<std::string> segments;       ///< segments moved, in Eq. 6 order
  std::size_t frames = 0;                  ///< largest frame count
  std::size_t rows = 0;                    ///< data rows written
  std::vector<std::string> unmoved;        ///< landmarks whose segment has no DOF (or no URP) record
  std::vector<std::string> unassigned;     ///< landmarks with no segment (see segment_codes.h)
  std::vector<MissingMotion> without_motion;  ///< segments left out: no URP or DOF record (missing_motion.h)
};

/// Writes every landmark at every frame (Eq. 1 then Eq. 4):
///   frame,time,segment,landmark,x,y,z
/// for every segment that has URP and DOF records and landmarks; the
/// segments that lack one are left out and listed in `without_motion`
/// (a caller that must not lose them checks segments_without_motion first).
/// Atomic.
SimulationSummary write_landmark_trajectories_csv(const Trial& trial, SegmentLandmarks option,
                                                  const LandmarkAssignment& overrides,
                                                  const std::filesystem::path& path, const ProgressCallback& progress = {});

}  // namespace vakhum
