// vakhum pgd angles: hip, knee and ankle angles of a PGD trial in the JCS
// (kinematics/joint_angles.h, docs/joint-angles.md).
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/kinematics/joint_angle_plot.h"
#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/joint_angles_file.h"
#include "vakhum/kinematics/pgd.h"

namespace vakhum::cli {
namespace {

struct AnglesOptions {
  std::string file, output, plot;
  std::vector<std::string> assign;
  std::string side = "both";
  std::string hip_centre = "fh";
  bool json = false;
  bool knee_flexion_negative = false;
};

// [min, max] of a series, degrees.
nlohmann::json range_json(const std::vector<double>& values) {
  if (values.empty()) return nlohmann::json::array();
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return {*low, *high};
}

void run_angles(const Globals& globals, const AnglesOptions& o) {
  const LandmarkAssignment overrides = option_value("--assign", [&] { return parse_landmark_assignment(o.assign); });
  OutputSet outputs;
  const std::filesystem::path table = add_output(outputs, o.output, {.extensions = joint_angles_extensions});
  if (o.knee_flexion_negative && joint_angles_format(o.output) != JointAnglesFormat::opensim_storage) {
    throw CLI::ValidationError("--knee-flexion-negative", "applies to an OpenSim output (.mot or .sto), not " + o.output);
  }
  const std::filesystem::path plot =
      o.plot.empty() ? std::filesystem::path() : add_output(outputs, o.plot, {.extensions = {".svg", ".png"}});

  std::vector<Side> sides;
  if (o.side != "left") sides.push_back(Side::right);
  if (o.side != "right") sides.push_back(Side::left);
  const Trial trial = read_pgd(o.file);
  const JointAngles angles = joint_angles(trial, sides, overrides,
                                          o.hip_centre == "ac" ? HipCentre::acetabulum : HipCentre::femoral_head);
  write_joint_angles(table, angles,
                     {.knee = o.knee_flexion_negative ? KneeFlexion::negative : KneeFlexion::positive});
  if (!o.plot.empty()) {
    write_joint_angle_plot(plot, angles,
                           "Joint angles (JCS, z-x-y), " + std::filesystem::path(o.file).filename().string());
  }
  outputs.commit();  // the table and the plot, or neither

  // Data rows of the file: one per frame, side and joint in the CSV, one per frame in a .mot / .sto.
  const std::size_t rows = joint_angles_format(o.output) == JointAnglesFormat::csv
                               ? angles.frames * angles.series.size()
                               : angles.frames;
  if (o.json) {
    nlohmann::ordered_json ranges;
    for (const JointAngleSeries& s : angles.series) {
      ranges[std::string(side_name(s.side))][std::string(joint_name(s.joint))] = {
          {"flexion", range_json(s.flexion)}, {"adduction", range_json(s.adduction)}, {"rotation", range_json(s.rotation)}};
    }
    nlohmann::ordered_json out = {{"file", o.file}, {"output", o.output}};
    if (!o.plot.empty()) out["plot"] = o.plot;
    out["frames"] = angles.frames;
    out["interval"] = angles.interval;
    out["rows"] = rows;
    out["ranges"] = ranges;
    std::cout << out.dump(2) << '\n';
    return;
  }
  note(globals, "wrote " + std::to_string(rows) + " rows (" + std::to_string(angles.frames) + " frames, " + o.side +
                    (o.side == "both" ? " sides" : " side") + ") to " + o.output +
                    (o.plot.empty() ? "" : ", plot " + o.plot));
}

}  // namespace

void add_pgd_angles_command(CLI::App& pgd, const Globals& globals, Action& run) {
  auto o = std::make_shared<AnglesOptions>();
  CLI::App* angles = pgd.add_subcommand(
      "angles",
      "Hip, knee and ankle angles at every frame, in the joint coordinate system of Grood & Suntay, order\n"
      "z-x-y (ERRATA, frame annex): each segment's anatomical frame from its CAL landmarks (§7.3 recipes,\n"
      "Table 4 layout; the thigh's hip centre: --hip-centre), carried to each frame by its DOF row;\n"
      "R_proximal^T R_distal = Rz(a) Rx(b) Ry(c) for hip = pelvis->thigh, knee = thigh->shank, ankle =\n"
      "shank->foot. The output by its extension: .csv, columns frame,time,side,joint,flexion,adduction,\n"
      "rotation (degrees); .mot or .sto, an OpenSim storage file (inDegrees=yes), columns time, then for\n"
      "each side s = r, l: hip_flexion_s hip_adduction_s hip_rotation_s knee_angle_s knee_adduction_s\n"
      "knee_rotation_s ankle_angle_s ankle_inversion_s ankle_rotation_s (docs/opensim.md).\n"
      "Signs, on both sides unless said:\n"
      "  flexion    hip  +a: flexion +, extension -\n"
      "             knee -a: flexion +, (hyper)extension -\n"
      "             ankle +a: dorsiflexion +, plantarflexion -\n"
      "  adduction  right +b, left -b: adduction + / abduction - (knee varus +, ankle inversion +)\n"
      "  rotation   right +c, left -c: internal rotation +, external -\n"
      "See docs/joint-angles.md.\n"
      "Example: vakhum pgd angles vakhum_example-walking.pgd --side both -o angles.csv --plot angles.svg\n"
      "Example: vakhum pgd angles vakhum_example-walking.pgd -o angles.mot --knee-flexion-negative");
  angles->add_option("file", o->file, "PGD file")->required()->check(existing_input_file);
  angles->add_option("--side", o->side, "right, left or both (default both)")
      ->check(CLI::IsMember({"right", "left", "both"}));
  angles->add_option("-o,--output", o->output, "Output table: .csv, or .mot / .sto for OpenSim")->required();
  angles->add_flag("--knee-flexion-negative", o->knee_flexion_negative,
                   "In a .mot / .sto, knee_angle with flexion negative, as OpenSim's gait2392, gait2354 and\n"
                   "gait10dof18musc models define it (default: flexion positive, as in the CSV and in\n"
                   "Rajagopal 2016)");
  angles->add_option("--plot", o->plot,
                     "Also draw the angles over time: a 3 x 3 grid (rows hip, knee, ankle; columns flexion,\n"
                     "adduction, rotation; right green, left red), .svg or .png");
  angles->add_option("--hip-centre", o->hip_centre,
                     "The thigh frame's hip centre: fh (default), the thigh's own CAL RFH/LFH; or ac, the\n"
                     "pelvis's CAL RAC/LAC carried into the thigh through the URP records (as §7.3 suggests\n"
                     "for motion analysis data)")
      ->check(CLI::IsMember({"fh", "ac"}));
  add_landmark_assign_option(*angles, o->assign);
  angles->add_flag("--json", o->json,
                   "Print a summary as JSON: frames, rows (data rows of the file), and [min, max] of every angle");
  angles->callback([o, &globals, &run] { run = [o, &globals] { run_angles(globals, *o); }; });
}

}  // namespace vakhum::cli
