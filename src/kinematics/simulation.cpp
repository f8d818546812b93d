#include "vakhum/kinematics/simulation.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

// Writes a CSV of `frames` frames: `format_block(begin, end, text)` appends
// the rows of frames [begin, end). Blocks are formatted on every thread and
// written in order (parallel_ordered), so the output is the same as a
// sequential run.
void write_blocks(AtomicOutput& out, std::size_t frames,
                  const std::function<void(std::size_t, std::size_t, std::string&)>& format_block,
                  const ProgressCallback& progress) {
  constexpr std::size_t block_frames = 512;
  const std::size_t blocks = (frames + block_frames - 1) / block_frames;
  const std::size_t threads = default_thread_count();
  std::vector<std::string> buffers(threads);
  parallel_ordered(
      blocks, threads,
      [&](std::size_t block, std::size_t thread) {
        buffers[thread].clear();
        const std::size_t begin = block * block_frames;
        format_block(begin, std::min(frames, begin + block_frames), buffers[thread]);
      },
      [&](std::size_t block, std::size_t thread) {
        out.write(buffers[thread]);
        if (progress) progress(std::min(frames, (block + 1) * block_frames), frames);
      });
  if (progress) progress(frames, frames);
}

// "frame,time" of 0-based frame n: frames count from 1, time from 0.
void append_frame_time(std::string& text, std::size_t frame, double interval) {
  char buffer[24 + max_fixed_chars];
  char* p = std::to_chars(buffer, buffer + 24, frame + 1).ptr;
  *p++ = ',';
  text.append(buffer, write_fixed(p, static_cast<double>(frame) * interval, 6));
}

// Appends ",v1,v2,...,vk\n": the numbers of a row, built in one buffer.
void append_numbers(std::string& text, const double* values, const int* decimals, int count) {
  char buffer[16 * (max_fixed_chars + 1)];
  char* p = buffer;
  for (int i = 0; i < count; ++i) {
    *p++ = ',';
    p = write_fixed(p, values[i], decimals[i]);
  }
  *p++ = '\n';
  text.append(buffer, p);
}

}  // namespace

LandmarkSet landmarks_at_frame(const Trial& trial, std::string_view segment, std::size_t frame,
                               SegmentLandmarks option, const LandmarkAssignment& overrides) {
  LandmarkSet set = reference_posture(trial, segment, option, overrides);  // Eq. 1
  set.points = apply(segment_motion(trial, segment, frame), set.points);  // Eq. 4
  return set;
}

RigidTransform MovingSegmentLandmarks::reference_to_frame(std::size_t n) const {
  return relative_motion(technical_to_global(dof->rows.data() + 6 * n), technical_to_global_reference);  // Eq. 5
}

LandmarkSimulation landmark_simulation(const Trial& trial, SegmentLandmarks option,
                                       const LandmarkAssignment& overrides) {
  LandmarkSimulation simulation;
  SimulationSummary& summary = simulation.summary;
  summary.without_motion = segments_without_motion(trial, overrides);
  for (const auto& segment : trial_segments(trial)) {
    const DofRecord* dof = find_dof(trial, segment);
    if (dof == nullptr || find_urp(trial, segment) == nullptr) continue;  // listed in without_motion
    LandmarkSet set = reference_posture(trial, segment, option, overrides);  // Eq. 1
    if (set.names.empty()) continue;
    summary.segments.push_back(segment);
    summary.frames = std::max(summary.frames, dof->frame_count());
    summary.rows += dof->frame_count() * set.names.size();
    simulation.moving.push_back({segment, dof, reference_pose(trial, segment), std::move(set)});
  }
  for (const CalRecord* cal : calibration_landmarks(trial)) {
    const std::string segment = segment_of_landmark(cal->landmark, overrides);
    if (segment.empty()) {
      summary.unassigned.push_back(cal->landmark);
    } else if (std::find(summary.segments.begin(), summary.segments.end(), segment) == summary.segments.end()) {
      summary.unmoved.push_back(cal->landmark);
    }
  }
  return simulation;
}

MarkerTrajectories landmark_trajectories(const LandmarkSimulation& simulation) {
  MarkerTrajectories trajectories;
  double interval = 0.0;
  const MovingSegmentLandmarks* first = nullptr;
  for (const MovingSegmentLandmarks& segment : simulation.moving) {
    if (!(segment.dof->interval > 0)) {
      throw InputError("!DOF" + segment.segment + ": the sampling interval is " + format_shortest(segment.dof->interval) +
                       " s; a marker file needs a positive one");
    }
    if (first == nullptr) {
      first = &segment;
      interval = segment.dof->interval;
    } else if (segment.dof->interval != interval) {
      throw InputError("!DOF" + segment.segment + " is sampled every " + format_shortest(segment.dof->interval) +
                       " s but !DOF" + first->segment + " every " + format_shortest(interval) +
                       " s; a marker file has one time column");
    }
    trajectories.names.insert(trajectories.names.end(), segment.reference.names.begin(), segment.reference.names.end());
  }
  const std::size_t frames = simulation.summary.frames;
  const auto markers = static_cast<Eigen::Index>(trajectories.names.size());
  trajectories.rate = interval > 0 ? 1.0 / interval : 0.0;
  trajectories.positions.setConstant(3, static_cast<Eigen::Index>(frames) * markers,
                                     std::numeric_limits<double>::quiet_NaN());
  for (std::size_t n = 0; n < frames; ++n) {
    trajectories.time.push_back(static_cast<double>(n) * interval);
    Eigen::Index column = static_cast<Eigen::Index>(n) * markers;
    for (const MovingSegmentLandmarks& segment : simulation.moving) {
      const Eigen::Index count = segment.reference.points.cols();
      if (n < segment.dof->frame_count()) {
        const RigidTransform reference_to_frame = segment.reference_to_frame(n);
        for (Eigen::Index k = 0; k < count; ++k) {
          trajectories.positions.col(column + k) = reference_to_frame(segment.reference.points.col(k));  // Eq. 4
        }
      }
      column += count;
    }
  }
  return trajectories;
}

SimulationSummary write_landmark_trajectories_csv(const Trial& trial, SegmentLandmarks option,
                                                  const LandmarkAssignment& overrides,
                                                  const std::filesystem::path& path,
                                                  const ProgressCallback& progress) {
  const LandmarkSimulation simulation = landmark_simulation(trial, option, overrides);
  AtomicOutput out(path);
  out.write("frame,time,segment,landmark,x,y,z\n");
  write_blocks(out, simulation.summary.frames, [&](std::size_t begin, std::size_t end, std::string& text) {
    for (std::size_t n = begin; n < end; ++n) {
      for (const MovingSegmentLandmarks& segment : simulation.moving) {
        if (n >= segment.dof->frame_count()) continue;
        const RigidTransform reference_to_frame = segment.reference_to_frame(n);
        const LandmarkSet& set = segment.reference;
        std::string prefix;  // "frame,time,segment," of every row of this segment and frame
        append_frame_time(prefix, n, segment.dof->interval);
        prefix += ',';
        prefix += segment.segment;
        prefix += ',';
        for (Eigen::Index k = 0; k < set.points.cols(); ++k) {
          const Eigen::Vector3d p = reference_to_frame(set.points.col(k));  // Eq. 4
          static constexpr int decimals[3] = {6, 6, 6};
          text += prefix;
          text += set.names[static_cast<std::size_t>(k)];
          append_numbers(text, p.data(), decimals, 3);
        }
      }
    }
  }, progress);
  out.commit();
  return simulation.summary;
}

}  // namespace vakhum
