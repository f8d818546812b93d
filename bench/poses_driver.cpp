// The library's own time for what vakhum.read_pgd + Trial.poses do from
// Python, for bench/python_bench.py (issue 12: Python costs <= 5 % over it):
//
//   poses_driver FILE [REPEAT]  -> {"seconds": best of REPEAT, "frames": ..., "segments": ...}
//
// One run: read_pgd(FILE), then segment_motions (Eq. 5 at every frame) of
// every segment that has a DOF record, kept until the run ends as the
// Python arrays are.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/segment_motion.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [REPEAT]\n", argv[0]);
    return 2;
  }
  try {
    const int repeat = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    double best = 1e300;
    std::size_t frames = 0, segments = 0;
    for (int r = 0; r < repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const vakhum::Trial trial = vakhum::read_pgd(argv[1]);
      std::vector<std::vector<vakhum::RigidTransform>> poses;
      for (const auto& segment : vakhum::trial_segments(trial)) {
        if (vakhum::find_dof(trial, segment) != nullptr) poses.push_back(vakhum::segment_motions(trial, segment));
      }
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      segments = poses.size();
      frames = poses.empty() ? 0 : poses.front().size();
    }
    std::printf("{\"seconds\": %.6f, \"frames\": %zu, \"segments\": %zu}\n", best, frames, segments);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
