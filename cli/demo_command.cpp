// vakhum demo: the main job on the bundled example trial.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum::cli {

void add_demo_command(CLI::App& app, const Globals&, Action& run) {
  struct Options {
    std::string directory = "vakhum_demo";
    bool mkdir = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* demo = app.add_subcommand(
      "demo",
      "Motion simulation of the bundled example trial (a walking trial that carries the guide's\n"
      "§6.2-6.3 right-thigh example). Prints the pose table (URP of each segment, and R_n, d_n of\n"
      "Eq. 5 at the last frame) and writes the trial and the CSV of every landmark trajectory.\n"
      "Example: vakhum demo -o /tmp/demo");
  demo->add_option("-o,--output", o->directory, "Output folder (created if needed; the folders above it with --mkdir)")
      ->capture_default_str();
  demo->add_flag("--mkdir", o->mkdir, "Create the missing folders above the output folder");
  demo->callback([o, &run] {
    run = [o] {
      const std::filesystem::path folder(o->directory);
      const std::filesystem::path stem = std::filesystem::path(example_trial_name).stem();
      const std::filesystem::path poses = folder / (stem.string() + "_poses.csv");
      const std::filesystem::path landmarks = folder / (stem.string() + "_landmarks.csv");
      // The three files, checked first and committed together.
      check_output_dir(folder, o->mkdir);
      OutputSet outputs;
      const std::filesystem::path trial_at = outputs.add(folder / example_trial_name, {.create_parents = true});
      const std::filesystem::path poses_at = outputs.add(poses, {.create_parents = true});
      const std::filesystem::path landmarks_at = outputs.add(landmarks, {.create_parents = true});
      const Trial trial = example_trial();
      write_pgd(trial, trial_at);

      std::printf("%s: pose of every segment (Eq. 1, Eq. 5)\n", std::string(example_trial_name).c_str());
      std::printf("%-4s %6s | %-30s %-30s | %-30s %-36s\n", "seg", "frames", "theta_URP (deg)", "d_URP (mm)",
                  "theta_n, last frame (deg)", "d_n, last frame (mm)");
      for (const auto& segment : trial_segments(trial)) {
        const UrpRecord* urp = find_urp(trial, segment);
        const DofRecord* dof = find_dof(trial, segment);
        if (urp == nullptr || dof == nullptr || dof->frame_count() == 0) continue;
        const RigidTransform last = segment_motion(trial, segment, dof->frame_count() - 1);
        const Eigen::Vector3d theta_n = rotation_vector_from_matrix(last.rotation) * (180.0 / pi);
        std::printf("%-4s %6zu | %9.4f %9.4f %9.4f  %9.3f %9.3f %9.3f | %9.4f %9.4f %9.4f  %11.6f %11.6f %11.6f\n",
                    segment.c_str(), dof->frame_count(), urp->rotation_vector.x(), urp->rotation_vector.y(),
                    urp->rotation_vector.z(), urp->position.x(), urp->position.y(), urp->position.z(), theta_n.x(),
                    theta_n.y(), theta_n.z(), last.translation.x(), last.translation.y(), last.translation.z());
      }
      std::vector<std::string> moved;
      std::size_t pose_count = 0;
      for (const auto& segment : trial_segments(trial)) {
        if (const DofRecord* dof = find_dof(trial, segment)) {
          moved.push_back(segment);
          pose_count += dof->frame_count();
        }
      }
      write_pose_table_csv(trial, moved, poses_at);
      const SimulationSummary summary =
          write_landmark_trajectories_csv(trial, SegmentLandmarks::all, {}, landmarks_at);
      outputs.commit();
      std::printf("wrote %s, %s (%zu poses) and %s (%zu landmark positions, %zu frames)\n",
                  (folder / example_trial_name).string().c_str(), poses.string().c_str(),
                  pose_count, landmarks.string().c_str(), summary.rows, summary.frames);
    };
  });
}

}  // namespace vakhum::cli
