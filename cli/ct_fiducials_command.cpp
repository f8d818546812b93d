// vakhum ct fiducials: the aluminium balls of a CT dataset (guide chapter
// II, "Important note 2"), for `vakhum skeleton align`.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/imaging/fiducial_table.h"
#include "vakhum/imaging/find_fiducials.h"
#include "vakhum/io/number_format.h"

namespace vakhum::cli {
namespace {

struct FiducialOptions {
  std::string folder, output;
  double min_hu = 2000;
  bool json = false;
  std::size_t dataset = 1;
};

nlohmann::ordered_json point_json(const Eigen::Vector3d& p) {
  return {std::stod(format_rounded(p.x(), 6)), std::stod(format_rounded(p.y(), 6)),
          std::stod(format_rounded(p.z(), 6))};
}

std::string point_text(const Eigen::Vector3d& p) {
  return "(" + format_rounded(p.x(), 2) + ", " + format_rounded(p.y(), 2) + ", " + format_rounded(p.z(), 2) + ") mm";
}

void run_fiducials(const Globals& globals, const FiducialOptions& o) {
  if (!o.output.empty()) check_output(o.output);  // before any input is read
  const Volume volume = load_ct_dataset(globals, o.folder, o.dataset);
  FiducialSearch search;
  search.min_hu = o.min_hu;
  const FiducialScan scan =
      find_fiducials(volume, search, progress_reporter(globals, "fitting the balls of " + o.folder));
  for (const auto& r : scan.rejected) {
    note(globals, "note: " + o.folder + ": not a ball: " + std::to_string(r.voxels) + " voxel(s) at or above " +
                      format_rounded(o.min_hu, 1) + " HU about " + point_text(r.centroid) + ": " + r.reason);
  }
  if (scan.fiducials.empty()) {
    throw InputError(o.folder + ": no fiducial ball found: " +
                     (scan.rejected.empty()
                          ? "no voxel at or above " + format_rounded(o.min_hu, 1) + " HU (--min-hu)"
                          : std::to_string(scan.rejected.size()) + " group(s) of voxels at or above " +
                                format_rounded(o.min_hu, 1) + " HU, none a ball"));
  }
  const std::string comment =
      "fiducial balls of " + o.folder + " (dataset " + std::to_string(o.dataset) +
      (volume.frame_of_reference_uid.empty() ? "" : ", frame " + volume.frame_of_reference_uid) +
      "), CT frame, mm (vakhum docs/fiducials.md)";
  if (!o.output.empty()) {
    write_fiducial_table(scan.fiducials, o.output, comment);
    if (!o.json) note(globals, "wrote " + std::to_string(scan.fiducials.size()) + " ball(s) to " + o.output);
  }
  if (o.json) {
    nlohmann::ordered_json balls = nlohmann::ordered_json::array(), rejected = nlohmann::ordered_json::array();
    for (const Fiducial& f : scan.fiducials) {
      balls.push_back({{"n", f.number},
                       {"centre_mm", point_json(f.centre)},
                       {"radius_mm", std::stod(format_rounded(f.radius, 3))},
                       {"peak_hu", f.peak_hu},
                       {"voxels", f.voxels}});
    }
    for (const auto& r : scan.rejected) {
      rejected.push_back({{"centroid_mm", point_json(r.centroid)}, {"voxels", r.voxels}, {"reason", r.reason}});
    }
    nlohmann::ordered_json out = {
        {"folder", o.folder}, {"dataset", o.dataset}, {"frame_of_reference_uid", volume.frame_of_reference_uid},
        {"min_hu", o.min_hu}, {"fiducials", balls},   {"rejected", rejected}};
    if (!o.output.empty()) out["output"] = o.output;
    std::cout << out.dump(2) << '\n';
  } else if (o.output.empty()) {
    std::cout << format_fiducial_table(scan.fiducials, comment);
  }
}

}  // namespace

void add_ct_fiducials_command(CLI::App& ct, const Globals& globals, Action& run) {
  auto o = std::make_shared<FiducialOptions>();
  CLI::App* command = ct.add_subcommand(
      "fiducials",
      "The aluminium fiducial balls of a dataset (guide chapter II, note 2): the voxels at or above --min-hu,\n"
      "grouped, each group fitted with a ball blurred over its voxels (partial volume), against what lies\n"
      "beside it (bone, pin, muscle). Centres in the CT frame, mm, to a tenth of a millimetre; 1 mm and 3 mm\n"
      "sequences mixed. Groups that are not balls (an implant, one hot voxel) are noted and left out.\n"
      "Without -o or --json, the table is printed (docs/fiducials.md); it is `vakhum skeleton align`'s input.\n"
      "Example: vakhum ct fiducials dicom/dataset1 -o up.tsv && vakhum ct fiducials dicom/dataset2 -o low.tsv");
  command->add_option("folder", o->folder, "Folder searched recursively for DICOM files (or a .zip)")
      ->required()
      ->check(existing_input);
  command->add_option("--dataset", o->dataset, "Which dataset, from 1 as `vakhum ct info` lists them (default 1)")
      ->check(positive_number);
  command->add_option(
      "--min-hu", o->min_hu,
      "Detection threshold, HU (default 2000: above cortical bone, 1200-1900, below aluminium, about 2500)");
  command->add_option("-o,--output", o->output, "Write the table (TSV, docs/fiducials.md)");
  command->add_flag("--json", o->json, "Print the balls, and the groups left out, as JSON");
  command->callback([o, &globals, &run] { run = [o, &globals] { run_fiducials(globals, *o); }; });
}

}  // namespace vakhum::cli
