// vakhum skeleton align: C_low->up (guide chapter V, §5.2) from the
// fiducial balls both CT datasets see (`vakhum ct fiducials`).
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/imaging/fiducial_table.h"
#include "vakhum/io/number_format.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/fiducial_alignment.h"

namespace vakhum::cli {
namespace {

constexpr double degrees = 180.0 / 3.14159265358979323846;

struct AlignOptions {
  std::string up, low, output;
  double tolerance = 1.0;
  bool json = false;
};

void run_align(const Globals& globals, const AlignOptions& o) {
  check_output(o.output);  // before any input is read
  const std::vector<Fiducial> up = read_fiducial_table(o.up), low = read_fiducial_table(o.low);
  FiducialAlignment fit;
  try {
    fit = align_fiducials_low_to_up(low, up, {o.tolerance});
  } catch (const InputError& e) {
    throw InputError("--low " + o.low + ", --up " + o.up + ": " + e.what());
  }
  Alignment alignment;
  alignment.matrix.topLeftCorner<3, 3>() = fit.low_to_up.rotation;
  alignment.matrix.topRightCorner<3, 1>() = fit.low_to_up.translation;
  write_alignment(alignment, o.output);

  const Eigen::AngleAxisd rotation(fit.low_to_up.rotation);
  const Eigen::Vector3d& d = fit.low_to_up.translation;
  if (o.json) {
    nlohmann::ordered_json matrix = nlohmann::ordered_json::array(), pairs = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r) {
      matrix.push_back(
          {alignment.matrix(r, 0), alignment.matrix(r, 1), alignment.matrix(r, 2), alignment.matrix(r, 3)});
    }
    for (const auto& p : fit.pairs) {
      pairs.push_back({{"low", low[p.low].number}, {"up", up[p.up].number}, {"residual_mm", p.residual}});
    }
    nlohmann::ordered_json unmatched_low = nlohmann::ordered_json::array(),
                           unmatched_up = nlohmann::ordered_json::array();
    for (const std::size_t i : fit.unmatched_low) unmatched_low.push_back(low[i].number);
    for (const std::size_t i : fit.unmatched_up) unmatched_up.push_back(up[i].number);
    std::cout << nlohmann::ordered_json{{"output", o.output},
                                        {"low", o.low},
                                        {"up", o.up},
                                        {"tolerance_mm", o.tolerance},
                                        {"matched", fit.pairs.size()},
                                        {"rms_mm", fit.rms},
                                        {"pairs", pairs},
                                        {"unmatched_low", unmatched_low},
                                        {"unmatched_up", unmatched_up},
                                        {"rotation_deg", rotation.angle() * degrees},
                                        {"rotation_axis",
                                         {rotation.axis().x(), rotation.axis().y(), rotation.axis().z()}},
                                        {"translation_mm", {d.x(), d.y(), d.z()}},
                                        {"low_to_up", matrix}}
                     .dump(2)
              << '\n';
    return;
  }
  std::printf("%zu balls matched (distances within %s mm); residual RMS %.4f mm\n", fit.pairs.size(),
              format_rounded(o.tolerance, 6).c_str(), fit.rms);
  for (const auto& p : fit.pairs) {
    std::printf("  low %zu = up %zu: residual %.4f mm\n", low[p.low].number, up[p.up].number, p.residual);
  }
  std::string unmatched;
  for (const std::size_t i : fit.unmatched_low) unmatched += " low " + std::to_string(low[i].number);
  for (const std::size_t i : fit.unmatched_up) unmatched += " up " + std::to_string(up[i].number);
  if (!unmatched.empty()) std::printf("  seen in one dataset only:%s\n", unmatched.c_str());
  std::printf("C_low->up: rotation %.4f deg about (%.4f, %.4f, %.4f), translation (%.3f, %.3f, %.3f) mm\n",
              rotation.angle() * degrees, rotation.axis().x(), rotation.axis().y(), rotation.axis().z(), d.x(), d.y(),
              d.z());
  note(globals, "wrote " + o.output);
}

}  // namespace

void add_skeleton_align_command(CLI::App& skeleton, const Globals& globals, Action& run) {
  auto o = std::make_shared<AlignOptions>();
  CLI::App* command = skeleton.add_subcommand(
      "align",
      "C_low->up (§5.2) from the fiducial balls of the two CT datasets (`vakhum ct fiducials`): the balls are\n"
      "matched by their distances to each other (any order; balls seen by one dataset only are left out),\n"
      "then C is the least-squares rotation and translation (Umeyama) taking the low centres onto the up ones.\n"
      "Prints each ball's residual and their RMS. Refused (exit 4) with fewer than 3 matches, balls on one\n"
      "line, a symmetric layout that matches two ways, or a mirror image. Writes the alignment file\n"
      "(docs/alignment-format.md).\n"
      "Example: vakhum skeleton align --up up.tsv --low low.tsv -o C.txt");
  command->add_option("--up", o->up, "Fiducial table of the upper dataset (docs/fiducials.md)")
      ->required()
      ->check(existing_input_file);
  command->add_option("--low", o->low, "Fiducial table of the lower dataset")->required()->check(existing_input_file);
  command->add_option("-o,--output", o->output, "The alignment file C_low->up (docs/alignment-format.md)")->required();
  command
      ->add_option("--tolerance", o->tolerance,
                   "mm: how far a distance between two balls may differ between the datasets, and a ball from\n"
                   "its match once aligned (default 1)")
      ->check(positive_number);
  command->add_flag("--json", o->json, "Print the matches, residuals and C as JSON");
  command->callback([o, &globals, &run] { run = [o, &globals] { run_align(globals, *o); }; });
}

}  // namespace vakhum::cli
