#include "vakhum/kinematics/simulation.h"

#include <algorithm>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

constexpr std::size_t flush_threshold = 1 << 20;

void flush_if_full(std::string& buffer, AtomicOutput& out, const ProgressCallback& progress, std::size_t done,
                   std::size_t total) {
  if (buffer.size() >= flush_threshold) {
    out.write(buffer);
    buffer.clear();
    if (progress) progress(done, total);
  }
}

void append_frame_time(std::string& line, std::size_t frame, double interval) {
  line += std::to_string(frame + 1);
  line += ',';
  append_fixed(line, static_cast<double>(frame) * interval, 6);
}

}  // namespace

LandmarkSet landmarks_at_frame(const Trial& trial, std::string_view segment, std::size_t frame,
                               SegmentLandmarks option, const LandmarkAssignment& overrides) {
  LandmarkSet set = reference_posture(trial, segment, option, overrides);  // Eq. 1
  set.points = apply(segment_motion(trial, segment, frame), set.points);  // Eq. 4
  return set;
}

void write_pose_table_csv(const Trial& trial, const std::vector<std::string>& segments,
                          const std::filesystem::path& path, const ProgressCallback& progress) {
  std::vector<std::vector<RigidTransform>> motions;
  std::vector<double> intervals;
  std::size_t frames = 0;
  for (const auto& segment : segments) {
    motions.push_back(segment_motions(trial, segment));
    intervals.push_back(find_dof(trial, segment)->interval);
    frames = std::max(frames, motions.back().size());
  }
  AtomicOutput out(path);
  std::string buffer = "frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz\n";
  for (std::size_t n = 0; n < frames; ++n) {
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (n >= motions[s].size()) continue;
      const RigidTransform& pose = motions[s][n];
      append_frame_time(buffer, n, intervals[s]);
      buffer += ',';
      buffer += segments[s];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          buffer += ',';
          append_fixed(buffer, pose.rotation(i, j), 9);
        }
      }
      for (int i = 0; i < 3; ++i) {
        buffer += ',';
        append_fixed(buffer, pose.translation[i], 6);
      }
      buffer += '\n';
    }
    flush_if_full(buffer, out, progress, n + 1, frames);
  }
  out.write(buffer);
  out.commit();
  if (progress) progress(frames, frames);
}

SimulationSummary write_landmark_trajectories_csv(const Trial& trial, SegmentLandmarks option,
                                                  const LandmarkAssignment& overrides,
                                                  const std::filesystem::path& path, const ProgressCallback& progress) {
  SimulationSummary summary;
  std::vector<LandmarkSet> reference;  // Eq. 1, per moved segment
  std::vector<std::vector<RigidTransform>> motions;
  std::vector<double> intervals;
  for (const auto& segment : trial_segments(trial)) {
    if (find_dof(trial, segment) == nullptr) continue;
    LandmarkSet set = reference_posture(trial, segment, option, overrides);
    if (set.names.empty()) continue;
    summary.segments.push_back(segment);
    reference.push_back(std::move(set));
    motions.push_back(segment_motions(trial, segment));
    intervals.push_back(find_dof(trial, segment)->interval);
    summary.frames = std::max(summary.frames, motions.back().size());
  }
  for (const CalRecord* cal : calibration_landmarks(trial)) {
    const std::string segment = segment_of_landmark(cal->landmark, overrides);
    if (segment.empty()) {
      summary.unassigned.push_back(cal->landmark);
    } else if (std::find(summary.segments.begin(), summary.segments.end(), segment) == summary.segments.end()) {
      summary.unmoved.push_back(cal->landmark);
    }
  }

  AtomicOutput out(path);
  std::string buffer = "frame,time,segment,landmark,x,y,z\n";
  for (std::size_t n = 0; n < summary.frames; ++n) {
    for (std::size_t s = 0; s < summary.segments.size(); ++s) {
      if (n >= motions[s].size()) continue;
      const RigidTransform& reference_to_frame = motions[s][n];
      const LandmarkSet& set = reference[s];
      for (Eigen::Index k = 0; k < set.points.cols(); ++k) {
        const Eigen::Vector3d p = reference_to_frame(set.points.col(k));  // Eq. 4
        append_frame_time(buffer, n, intervals[s]);
        buffer += ',';
        buffer += summary.segments[s];
        buffer += ',';
        buffer += set.names[static_cast<std::size_t>(k)];
        for (int i = 0; i < 3; ++i) {
          buffer += ',';
          append_fixed(buffer, p[i], 6);
        }
        buffer += '\n';
        ++summary.rows;
      }
    }
    flush_if_full(buffer, out, progress, n + 1, summary.frames);
  }
  out.write(buffer);
  out.commit();
  if (progress) progress(summary.frames, summary.frames);
  return summary;
}

}  // namespace vakhum
