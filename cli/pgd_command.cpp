// vakhum pgd info|pose|simulate|format (angles, export: pgd_angles_command.cpp, pgd_export_command.cpp):
// chapter VI from the command line.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/pose_table.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"

namespace vakhum::cli {
namespace {

nlohmann::json matrix_json(const Eigen::Matrix3d& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({r(i, 0), r(i, 1), r(i, 2)});
  return rows;
}

// The landmarks of each segment, by the default rule and the overrides.
std::map<std::string, std::vector<std::string>> landmarks_by_segment(const Trial& trial,
                                                                     const LandmarkAssignment& overrides) {
  std::map<std::string, std::vector<std::string>> result;
  for (const CalRecord* cal : calibration_landmarks(trial)) {
    result[segment_of_landmark(cal->landmark, overrides)].push_back(cal->landmark);
  }
  return result;
}

void print_info(const std::string& file, const LandmarkAssignment& overrides, bool json) {
  const Trial trial = read_pgd(file);
  const auto landmarks = landmarks_by_segment(trial, overrides);
  std::size_t frames = 0;
  double interval = 0.0;
  for (const auto& segment : trial_segments(trial)) {
    if (const DofRecord* dof = find_dof(trial, segment); dof && dof->frame_count() > frames) {
      frames = dof->frame_count();
      interval = dof->interval;
    }
  }
  const double duration = frames > 0 ? static_cast<double>(frames - 1) * interval : 0.0;
  const auto landmarks_of = [&](const std::string& segment) {
    const auto it = landmarks.find(segment);
    return it == landmarks.end() ? std::vector<std::string>{} : it->second;
  };

  if (json) {
    nlohmann::json segments = nlohmann::json::array();
    for (const auto& segment : trial_segments(trial)) {
      const DofRecord* dof = find_dof(trial, segment);
      segments.push_back({{"segment", segment},
                          {"name", std::string(segment_name(segment))},
                          {"has_urp", find_urp(trial, segment) != nullptr},
                          {"frames", dof ? dof->frame_count() : 0},
                          {"interval", dof ? dof->interval : 0.0},
                          {"landmarks", landmarks_of(segment)}});
    }
    nlohmann::json out = {{"file", file},        {"frames", frames},     {"interval", interval},
                          {"duration", duration}, {"segments", segments}, {"unassigned", landmarks_of("")}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::printf("%s\n", file.c_str());
  std::printf("  frames %zu, sampling interval %.6g s (%.6g Hz), duration %.6g s\n", frames, interval,
              interval > 0 ? 1.0 / interval : 0.0, duration);
  std::printf("  %-4s %-12s %4s %7s  %s\n", "seg", "name", "URP", "frames", "landmarks (CAL)");
  for (const auto& segment : trial_segments(trial)) {
    const DofRecord* dof = find_dof(trial, segment);
    std::string names;
    for (const auto& name : landmarks_of(segment)) names += (names.empty() ? "" : " ") + name;
    std::printf("  %-4s %-12s %4s %7zu  %s\n", segment.c_str(), std::string(segment_name(segment)).c_str(),
                find_urp(trial, segment) ? "yes" : "no", dof ? dof->frame_count() : 0, names.c_str());
  }
  for (const auto& [segment, names] : landmarks) {
    if (segment.empty() || find_dof(trial, segment) || find_urp(trial, segment)) continue;
    std::string list;
    for (const auto& name : names) list += " " + name;
    std::printf("  landmarks of segment %s (no URP/DOF record):%s\n", segment.c_str(), list.c_str());
  }
  if (!landmarks_of("").empty()) {
    std::string list;
    for (const auto& name : landmarks_of("")) list += " " + name;
    std::printf("  landmarks without a segment (use --assign LANDMARK=SEGMENT):%s\n", list.c_str());
  }
}

// The --segment codes, or every segment with a DOF record. A code that is
// neither one of the seven nor a segment of the trial is a typing mistake
// (exit 2); one of the seven that the trial lacks is unusable input (exit 4,
// from segment_dof).
std::vector<std::string> chosen_segments(const Trial& trial, const std::vector<std::string>& options) {
  std::vector<std::string> segments;
  std::copy_if(options.begin(), options.end(), std::back_inserter(segments), [](const std::string& code) {
    return !code.empty();  // "RTH,,LTH"
  });
  const std::vector<std::string> in_trial = trial_segments(trial);
  for (const std::string& code : segments) {
    const bool standard = std::find(segment_codes.begin(), segment_codes.end(), code) != segment_codes.end();
    if (standard || std::find(in_trial.begin(), in_trial.end(), code) != in_trial.end()) continue;
    std::string known;
    for (const auto c : segment_codes) known += " " + std::string(c);
    std::string others;
    for (const auto& c : in_trial) {
      if (std::find(segment_codes.begin(), segment_codes.end(), c) == segment_codes.end()) others += " " + c;
    }
    throw CLI::ValidationError("--segment", "unknown segment code '" + code + "': expected" + known +
                                                (others.empty() ? "" : " or a segment of the trial:" + others));
  }
  if (segments.empty()) {
    for (const auto& segment : in_trial) {
      if (find_dof(trial, segment) != nullptr) segments.push_back(segment);
    }
  }
  return segments;
}

// R_n, d_n of Eq. 5 at one frame, as text.
void print_pose(const std::string& segment, std::size_t frame, const RigidTransform& pose) {
  const std::string sub = std::string(segment_subscript(segment)) + std::to_string(frame);
  std::printf("segment %s (%s), frame %zu: Eq. 5, reference posture -> frame\n", segment.c_str(),
              std::string(segment_name(segment)).c_str(), frame);
  std::printf("R_%s =\n", sub.c_str());
  for (int i = 0; i < 3; ++i) {
    std::printf("  % .9f % .9f % .9f\n", pose.rotation(i, 0), pose.rotation(i, 1), pose.rotation(i, 2));
  }
  std::printf("d_%s = % .6f % .6f % .6f mm\n", sub.c_str(), pose.translation.x(), pose.translation.y(),
              pose.translation.z());
}

nlohmann::ordered_json pose_json(const std::string& segment, std::size_t frame, const RigidTransform& pose) {
  return {{"segment", segment},
          {"frame", frame},
          {"rotation", matrix_json(pose.rotation)},
          {"translation", {pose.translation.x(), pose.translation.y(), pose.translation.z()}}};
}

}  // namespace

void check_missing_motion(const std::vector<MissingMotion>& missing, const std::string& file, bool allow,
                          const Globals& globals, const std::string& consequence) {
  if (missing.empty()) return;
  if (allow) {
    for (const MissingMotion& m : missing) note(globals, "note: " + file + ": " + describe_missing_motion(m) + ": " + consequence);
    return;
  }
  std::string what;
  for (const MissingMotion& m : missing) what += (what.empty() ? "" : "; ") + describe_missing_motion(m);
  throw InputError(file + ": " + what + ": " + (missing.size() == 1 ? "it cannot" : "they cannot") +
                   " move (Eq. 4-5 need both records); --allow-missing goes on without " +
                   (missing.size() == 1 ? "it" : "them"));
}

void add_landmark_assign_option(CLI::App& command, std::vector<std::string>& assign) {
  command.add_option("--assign", assign,
                     "Override the landmark-to-segment rule (Table 4), e.g. --assign RAC=RTH,RP1=RTH")
      ->delimiter(',');
}

void add_landmark_simulation_options(CLI::App& command, std::string& landmarks, bool& allow_missing,
                                     std::vector<std::string>& assign) {
  command.add_option("--landmarks", landmarks,
                     "all: every CAL landmark (first option of §6.1); subset: the 4 of the second option")
      ->check(CLI::IsMember({"all", "subset"}));
  command.add_flag("--allow-missing", allow_missing,
                   "Leave out the landmarks of a segment without a URP or DOF record, with one note per\n"
                   "segment (refused by default: exit 4 naming each segment)");
  add_landmark_assign_option(command, assign);
}

namespace {

void add_pgd_info_command(CLI::App& pgd, Action& run) {
  struct Options {
    std::string file;
    std::vector<std::string> assign;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* info = pgd.add_subcommand(
      "info", "Segments, frame count, sampling interval, duration and the landmarks of each segment.\n"
              "Example: vakhum pgd info vakhum_example-walking.pgd --json");
  info->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  info->add_flag("--json", o->json, "Machine-readable output");
  add_landmark_assign_option(*info, o->assign);
  info->callback([o, &run] {
    run = [o] {
      const LandmarkAssignment overrides = option_value("--assign", [&] { return parse_landmark_assignment(o->assign); });
      print_info(o->file, overrides, o->json);
    };
  });
}

struct PoseOptions {
  std::string file;
  std::string output;
  std::vector<std::string> segments;
  std::size_t frame = 0;
  bool json = false;
};

// pgd pose --frame N: R_n and d_n printed, as text or JSON.
void print_poses(const PoseOptions& o) {
  const Trial trial = read_pgd(o.file);
  const std::vector<std::string> segments = chosen_segments(trial, o.segments);
  if (segments.empty()) throw InputError(o.file + ": no segment has a DOF record");
  std::vector<RigidTransform> poses;
  for (const auto& segment : segments) poses.push_back(segment_motion(trial, segment, o.frame - 1));
  if (o.json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < segments.size(); ++i) out.push_back(pose_json(segments[i], o.frame, poses[i]));
    std::cout << (o.segments.size() == 1 ? out[0] : out).dump() << '\n';
    return;
  }
  for (std::size_t i = 0; i < segments.size(); ++i) print_pose(segments[i], o.frame, poses[i]);
}

// pgd pose -o: every frame into a CSV, .npy or .bin (kinematics/pose_table.h).
void write_poses(const Globals& globals, const PoseOptions& o) {
  OutputSet outputs;
  const std::filesystem::path table = add_output(outputs, o.output, {.extensions = pose_table_extensions});
  const PoseTableFormat format = pose_table_format(o.output);
  if (format == PoseTableFormat::npy) {
    for (auto it = o.segments.begin(); it != o.segments.end(); ++it) {
      if (!it->empty() && std::find(o.segments.begin(), it, *it) != it) {
        throw CLI::ValidationError("--segment", *it + " is given twice: the fields of a .npy are named by segment");
      }
    }
  }
  const Trial trial = read_pgd(o.file);
  const std::vector<std::string> segments = chosen_segments(trial, o.segments);
  write_pose_table(trial, segments, table, format, progress_reporter(globals, "pgd pose"));
  outputs.commit();
  if (o.json) {
    std::cout << nlohmann::json{{"output", o.output}, {"segments", segments}}.dump() << '\n';
  }
}

void add_pgd_pose_command(CLI::App& pgd, const Globals& globals, Action& run) {
  auto o = std::make_shared<PoseOptions>();
  CLI::App* pose = pgd.add_subcommand(
      "pose",
      "R_n and d_n of Eq. 5 (reference posture -> frame n) of a segment at a frame, or of every frame\n"
      "of the selected segments into a file: .csv (columns frame,time,segment,r11..r33,dx,dy,dz),\n"
      ".npy (numpy's format: np.load gives one field of 12 float64 per segment, docs/poses-npy.md)\n"
      "or .bin (the .npy's numbers alone: frames x segments x 12 little-endian float64).\n"
      "Examples: vakhum pgd pose trial.pgd --segment RTH --frame 174 --json\n"
      "          vakhum pgd pose trial.pgd --segment RTH,LTH -o poses.csv\n"
      "          vakhum pgd pose trial.pgd -o poses.npy");
  pose->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  pose->add_option("-s,--segment", o->segments,
                   "Segment code(s): IPE RTH RSH RFO LTH LSH LFO (default: all with a DOF record)")
      ->delimiter(',');
  pose->add_option("-f,--frame", o->frame, "Frame number, from 1 as in the guide")->check(frame_number);
  pose->add_option("-o,--output", o->output,
                   "Every frame (when --frame is not given) into a .csv, .npy or .bin file");
  pose->add_flag("--json", o->json,
                 R"(With --frame and one --segment: {"segment":...,"frame":...,"rotation":[[..],[..],[..]],)"
                 "\n"
                 R"("translation":[..]}; with several segments or none, an array of such objects;)"
                 "\n"
                 R"(with -o: {"output":...,"segments":[...]}, the segments in the file's order)");
  pose->callback([o, &globals, &run] {
    run = [o, &globals] {
      if (o->frame == 0 && o->output.empty()) {
        throw CLI::ValidationError("give --frame N, or -o OUT.csv (or .npy, .bin) for every frame");
      }
      if (o->frame > 0) {
        print_poses(*o);
      } else {
        write_poses(globals, *o);
      }
    };
  });
}

void add_pgd_simulate_command(CLI::App& pgd, const Globals& globals, Action& run) {
  struct Options {
    std::string file;
    std::string output;
    std::string landmarks = "all";
    std::vector<std::string> assign;
    bool json = false;
    bool allow_missing = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* simulate = pgd.add_subcommand(
      "simulate",
      "Every landmark of every segment at every frame (Eq. 1 then Eq. 4), as a CSV with the columns\n"
      "frame,time,segment,landmark,x,y,z (mm, global frame).\n"
      "Example: vakhum pgd simulate trial.pgd --landmarks subset -o trial_landmarks.csv");
  simulate->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  simulate->add_option("-o,--output", o->output, "Output CSV")->required();
  simulate->add_flag("--json", o->json, "Print a summary as JSON");
  add_landmark_simulation_options(*simulate, o->landmarks, o->allow_missing, o->assign);
  simulate->callback([o, &globals, &run] {
    run = [o, &globals] {
      const LandmarkAssignment overrides = option_value("--assign", [&] { return parse_landmark_assignment(o->assign); });
      check_output(o->output);
      const Trial trial = read_pgd(o->file);
      check_missing_motion(segments_without_motion(trial, overrides), o->file, o->allow_missing, globals,
                           "its landmarks are left out");
      const auto option = o->landmarks == "subset" ? SegmentLandmarks::subset : SegmentLandmarks::all;
      const SimulationSummary summary = write_landmark_trajectories_csv(
          trial, option, overrides, o->output, progress_reporter(globals, "pgd simulate"));
      for (const auto& name : summary.unassigned) {
        note(globals, "note: landmark " + name + " belongs to no known segment (use --assign " + name + "=SEGMENT)");
      }
      if (o->json) {
        std::vector<std::string> left_out;
        for (const MissingMotion& m : summary.without_motion) left_out.push_back(m.segment);
        std::cout << nlohmann::json{{"output", o->output},         {"segments", summary.segments},
                                    {"frames", summary.frames},    {"rows", summary.rows},
                                    {"unmoved", summary.unmoved},  {"unassigned", summary.unassigned},
                                    {"segments_left_out", left_out}}
                         .dump()
                  << '\n';
      } else {
        note(globals, "wrote " + std::to_string(summary.rows) + " rows (" + std::to_string(summary.frames) +
                          " frames, " + std::to_string(summary.segments.size()) + " segments) to " + o->output);
      }
    };
  });
}

void add_pgd_format_command(CLI::App& pgd, Action& run) {
  struct Options {
    std::string file;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* format = pgd.add_subcommand(
      "format", "Reads a PGD file and writes it back in canonical form (every unknown record kept).\n"
                "Example: vakhum pgd format raw.pgd -o clean.pgd");
  format->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  format->add_option("-o,--output", o->output, "Output PGD file")->required();
  format->callback([o, &run] {
    run = [o] {
      check_output(o->output);
      write_pgd(read_pgd(o->file), o->output);
    };
  });
}

}  // namespace

void add_pgd_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* pgd = app.add_subcommand("pgd", "PGD kinematics files (guide chapter VI)");
  pgd->require_subcommand(1);
  pgd->fallthrough();
  add_pgd_info_command(*pgd, run);
  add_pgd_pose_command(*pgd, globals, run);
  add_pgd_simulate_command(*pgd, globals, run);
  add_pgd_format_command(*pgd, run);
  add_pgd_angles_command(*pgd, globals, run);
  add_pgd_export_command(*pgd, globals, run);
}

}  // namespace vakhum::cli
