#pragma once
// `vakhum demo`: every chapter of the guide run on the synthetic subject
// (issue 9 §3), each measured against DOC/truth.json. The tour reads the
// repository the way a user would (archive members, the catalog, the
// readers of every chapter) and writes what it makes under one folder,
// named after what each file shows.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum::synthetic {

/// One line of the tour.
struct DemoChapter {
  std::string chapter;  ///< as the guide numbers it: "I", "II", ... "VII"
  std::string text;     ///< what was done and the error against the truth
  bool within_goal = true;  ///< the error is within the goal the issue sets
};

struct DemoTour {
  std::vector<DemoChapter> chapters;         ///< in the guide's order
  std::vector<std::filesystem::path> files;  ///< everything written under the output folder
};

/// Runs the tour on the repository at `root` (written by
/// write_synthetic_subject) and writes its products into `output` (which
/// must exist): <subject>_frontal.png (the frontal slice with the femur's
/// contour, Figure 1), <subject>_skeleton.wrl (chapter V, with its bones
/// folder), <trial>_poses.csv, <trial>_angles.csv and <trial>_angles.svg,
/// <trial>_bon_sm.glb and <trial>_seg.wrl (chapter VI). `progress` gets
/// (stage, done, total).
DemoTour run_demo_tour(const std::filesystem::path& root, const std::filesystem::path& output,
                       const std::function<void(std::string_view, std::size_t, std::size_t)>& progress = {});

}  // namespace vakhum::synthetic
