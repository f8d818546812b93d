// vakhum pgd export: the simulated landmark trajectories of a trial as an
// OpenSim TRC marker file (kinematics/trc.h, docs/opensim.md).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/simulation.h"
#include "vakhum/kinematics/trc.h"

namespace vakhum::cli {
namespace {

struct PgdExportOptions {
  std::string file, output;
  std::vector<std::string> assign;
  std::string landmarks = "all";
  bool json = false;
  bool allow_missing = false;
};

void run_pgd_export(const Globals& globals, const PgdExportOptions& o) {
  const LandmarkAssignment overrides = option_value("--assign", [&] { return parse_landmark_assignment(o.assign); });
  check_output(o.output, {.extensions = {".trc"}});
  const Trial trial = read_pgd(o.file);
  check_missing_motion(segments_without_motion(trial, overrides), o.file, o.allow_missing, globals,
                       "its landmarks are left out");
  const LandmarkSimulation simulation = landmark_simulation(
      trial, o.landmarks == "subset" ? SegmentLandmarks::subset : SegmentLandmarks::all, overrides);
  const MarkerTrajectories markers = landmark_trajectories(simulation);
  write_trc(o.output, markers);
  const SimulationSummary& summary = simulation.summary;
  for (const auto& name : summary.unassigned) {
    note(globals, "note: landmark " + name + " belongs to no known segment (use --assign " + name + "=SEGMENT)");
  }
  if (o.json) {
    std::vector<std::string> left_out;
    for (const MissingMotion& m : summary.without_motion) left_out.push_back(m.segment);
    nlohmann::ordered_json out = {{"file", o.file},          {"output", o.output},
                                  {"frames", markers.frame_count()}, {"rate", markers.rate},
                                  {"units", markers.units},  {"markers", markers.names},
                                  {"segments", summary.segments}, {"unmoved", summary.unmoved},
                                  {"unassigned", summary.unassigned}, {"segments_left_out", left_out}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  note(globals, "wrote " + std::to_string(markers.names.size()) + " markers x " + std::to_string(markers.frame_count()) +
                    " frames (" + std::to_string(summary.segments.size()) + " segments) to " + o.output);
}

}  // namespace

void add_pgd_export_command(CLI::App& pgd, const Globals& globals, Action& run) {
  auto o = std::make_shared<PgdExportOptions>();
  CLI::App* command = pgd.add_subcommand(
      "export",
      "Every landmark of every segment at every frame (Eq. 1 then Eq. 4, the numbers of `pgd simulate`)\n"
      "as an OpenSim marker file (.trc): one marker per landmark, named by its code, X Y Z in mm in the\n"
      "guide's global frame (x forward, y up, z right: OpenSim's axes, so no rotation is needed), frame\n"
      "rate 1 / the DOF sampling interval. See docs/opensim.md.\n"
      "Example: vakhum pgd export vakhum_example-walking.pgd -o walking.trc");
  command->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  command->add_option("-o,--output", o->output, "Output marker file (.trc)")->required();
  command->add_flag("--json", o->json,
                    "Print a summary as JSON: frames, rate, units, markers, segments, and what was left out");
  add_landmark_simulation_options(*command, o->landmarks, o->allow_missing, o->assign);
  command->callback([o, &globals, &run] { run = [o, &globals] { run_pgd_export(globals, *o); }; });
}

}  // namespace vakhum::cli
