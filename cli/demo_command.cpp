// vakhum demo: every chapter of the guide on the synthetic subject (issue 9).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/demo_tour.h"
#include "vakhum/synthetic/subject_folder.h"

namespace vakhum::cli {
namespace {

namespace fs = std::filesystem;

struct DemoOptions {
  std::string output = "vakhum_demo";
  std::string subject_dir;
  bool subject_only = false;
  bool full_size = false;
  double noise = 0.5;
  std::uint64_t seed = 2002;
  std::vector<int> fe_levels = synthetic::SubjectOptions{}.fe_levels;
  std::vector<std::string> fe_bones = synthetic::SubjectOptions{}.fe_bones;
  bool mkdir = false;
  bool json = false;
};

synthetic::SubjectOptions subject_options(const DemoOptions& o, const Globals& globals) {
  synthetic::SubjectOptions options;
  options.ct.full_size = o.full_size;
  options.marker_noise_mm = o.noise;
  options.seed = o.seed;
  options.fe_levels = o.fe_levels;
  options.fe_bones = o.fe_bones;
  // One progress line per stage.
  if (globals.quiet) return options;
  auto reporters = std::make_shared<std::map<std::string, std::function<void(std::size_t, std::size_t)>>>();
  options.progress = [reporters, &globals](std::string_view stage, std::size_t done, std::size_t total) {
    auto& reporter = (*reporters)[std::string(stage)];
    if (!reporter) reporter = progress_reporter(globals, "demo: " + std::string(stage));
    if (reporter) reporter(done, total);
  };
  return options;
}

/// The note for a subject just written.
void note_subject(const Globals& globals, const fs::path& folder, const synthetic::SubjectSummary& summary) {
  note(globals, "wrote the synthetic " + std::string(synthetic::subject_name) + " into " + folder.string() + ": " +
                    std::to_string(summary.files.size()) + " files in " + std::to_string(summary.archives) +
                    " archives (" + std::to_string(summary.ct_slices) + " CT slices, " +
                    std::to_string(summary.bone_surfaces) + " bone models, " + std::to_string(summary.trial_frames) +
                    " walking frames)");
}

/// The subject of these options in `folder` (empty: its cache folder),
/// written there first if missing (synthetic/subject_folder.h).
fs::path subject_folder(const fs::path& folder, const DemoOptions& o, const Globals& globals) {
  return synthetic::synthetic_subject_folder(folder, subject_options(o, globals),
                                             [&](const fs::path& root, const synthetic::SubjectSummary& summary) {
                                               note_subject(globals, root, summary);
                                             });
}

void demo(const DemoOptions& o, const Globals& globals) {
  check_output_dir(o.output, o.mkdir);
  if (o.subject_only) {
    note_subject(globals, o.output, synthetic::write_subject_folder(o.output, subject_options(o, globals), o.mkdir));
    return;
  }
  const fs::path subject = subject_folder(o.subject_dir, o, globals);
  OutputSet outputs;
  const fs::path staged = add_output(outputs, o.output,
                                     {.create_parents = o.mkdir,
                                      .folder = true,
                                      .folder_marker = std::string(synthetic::subject_name) + "_frontal.png"},
                                     true);
  fs::create_directories(staged);
  const auto reporter = progress_reporter(globals, "demo: the chapters");
  const synthetic::DemoTour tour = synthetic::run_demo_tour(
      subject, staged, [&](std::string_view, std::size_t done, std::size_t total) {
        if (reporter) reporter(done, total);
      });
  outputs.commit();
  if (o.json) {
    nlohmann::ordered_json chapters = nlohmann::ordered_json::array();
    for (const auto& c : tour.chapters) {
      chapters.push_back({{"chapter", c.chapter}, {"text", c.text}, {"within_goal", c.within_goal}});
    }
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const fs::path& f : tour.files) files.push_back((fs::path(o.output) / f.lexically_relative(staged)).string());
    std::cout << nlohmann::ordered_json{{"subject", subject.string()}, {"chapters", chapters}, {"files", files}}.dump(2)
              << '\n';
    return;
  }
  for (const auto& c : tour.chapters) {
    std::printf("chapter %s: %s%s\n", c.chapter.c_str(), c.text.c_str(), c.within_goal ? "" : "  [MISSED]");
  }
  std::printf("wrote %zu files into %s (the subject: %s)\n", tour.files.size(), o.output.c_str(), subject.c_str());
}

}  // namespace

fs::path default_synthetic_subject(const Globals& globals) { return subject_folder({}, DemoOptions{}, globals); }

void add_demo_command(CLI::App& app, const Globals& globals, Action& run) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo_app = app.add_subcommand(
      "demo",
      "Every chapter of the guide on the synthetic subject (docs/synthetic-subject.md): writes the\n"
      "subject as the guide's repository (DOC/ and DATA/ of .zip archives, DOC/truth.json) into a cache\n"
      "folder, then catalogues it (I), reads the CT and draws the frontal slice with the femur contour\n"
      "(II), checks the bone models (III) and the FE meshes (IV), aligns the datasets by their fiducials\n"
      "and writes the skeleton (V), computes poses, joint angles and the bones in motion (VI) and the\n"
      "anatomical frames (VII), each line with its error against the truth.\n"
      "--subject writes the database only, into -o DIR.\n"
      "Examples: vakhum demo -o /tmp/demo\n"
      "          vakhum demo --subject -o /tmp/subject901\n"
      "          vakhum demo --subject --fe-bones all --fe-levels 1,2,3,4,5,6 -o /tmp/subject901_fe\n"
      "          (the guide's chapter IV in full: every bone at six levels, some minutes)");
  demo_app->add_option("-o,--output", o->output, "Output folder (replaced if an earlier demo made it)")
      ->capture_default_str();
  demo_app->add_flag("--subject", o->subject_only, "Write the synthetic subject's database into -o and stop");
  demo_app->add_option("--subject-dir", o->subject_dir,
                       "Where the subject is (written there if missing); default: a cache folder");
  demo_app->add_flag("--full-size", o->full_size, "CT of 512 x 512 pixels of 0.8 mm (default 256 x 256 of 1.6 mm)");
  demo_app->add_option("--noise", o->noise, "Skin-marker noise of the trials, mm (0: the exact trial)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));
  demo_app->add_option("--seed", o->seed, "Seed of the marker noise")->capture_default_str();
  demo_app->add_option("--fe-levels", o->fe_levels, "FE refinement levels of the --fe-bones, 1-6, comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(1, 6))
      ->capture_default_str();
  demo_app->add_option("--fe-bones", o->fe_bones,
                       "Bones to mesh for chapter IV, comma-separated (femur_r, tibia_l, ...), or all: every bone")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](const std::string& name) {
            if (name == "all" || synthetic::bone_model_of(name)) return std::string();
            return "'" + name + "': expected femur_r, tibia_l, ... or all";
          },
          "BONE"))
      ->capture_default_str();
  demo_app->add_flag("--mkdir", o->mkdir, "Create the missing folders above the output folder");
  demo_app->add_flag("--json", o->json, "Print the chapters and files as JSON");
  demo_app->callback([o, &globals, &run] { run = [o, &globals] { demo(*o, globals); }; });
}

}  // namespace vakhum::cli
