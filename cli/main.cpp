// vakhum: the command line of the VAKHUM toolkit.
#include <chrono>
#include <iostream>

#include "commands.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum::cli {

// A member of an archive that cannot be opened passes, so that its reader
// reports the damage (exit 3) rather than a missing file (exit 2).
bool in_damaged_archive(const std::string& path) {
  std::optional<ArchiveLocation> location;
  try {
    location = archive_location(path);
  } catch (const ParseError&) {  // "x.zip/../y": a bad argument
    return false;
  }
  if (!location) return false;
  try {
    list_zip_members(location->archive);
    return false;
  } catch (const ParseError&) {
    return true;
  }
}

const CLI::Validator existing_input_file(
    [](std::string& path) {
      return is_input_file(path) || in_damaged_archive(path) ? std::string()
                                                             : "no such file (or archive member): " + path;
    },
    "FILE");

const CLI::Validator existing_input(
    [](std::string& path) {
      return is_input_file(path) || is_input_folder(path) ? std::string() : "no such file or folder: " + path;
    },
    "PATH");

void note(const Globals& globals, const std::string& text) {
  if (!globals.quiet) std::cerr << text << '\n';
}

std::function<void(std::size_t, std::size_t)> progress_reporter(const Globals& globals, std::string label) {
  if (globals.quiet) return {};
  const auto start = std::chrono::steady_clock::now();
  return [label = std::move(label), start, last = -1](std::size_t done, std::size_t total) mutable {
    // Work that ends within a second prints nothing.
    if (last < 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
    const int percent = total == 0 ? 100 : static_cast<int>(100 * done / total);
    if (percent == last) return;
    last = percent;
    std::cerr << '\r' << label << ": " << percent << '%' << (done >= total ? "\n" : "") << std::flush;
  };
}

}  // namespace vakhum::cli

int main(int argc, char** argv) {
  using namespace vakhum::cli;
  CLI::App app{
      "vakhum: the toolkit for the VAKHUM lower-limb database (bones, CT, FE meshes, PGD kinematics,\n"
      "anatomical frames). Lengths are in mm and angles in degrees in every file and option.\n\n"
      "Examples:\n"
      "  vakhum demo                                   simulate the bundled example trial\n"
      "  vakhum rotation 1.057835 -13.833795 2.395315  Eq. 2 for a rotation vector in degrees\n"
      "  vakhum pgd pose trial.pgd --segment RTH --frame 174\n"
      "  vakhum landmarks reframe table6.tsv -o table7.tsv",
      "vakhum"};
  app.footer(
      "Exit codes: 0 success, 1 unexpected failure, 2 bad command line, 3 malformed input file,\n"
      "4 input that parses but cannot be used (missing segment or landmark, degenerate geometry).\n"
      "Run `vakhum COMMAND --help` for each command's options.");
  app.require_subcommand(1);
  app.fallthrough();  // --quiet is accepted after the command too
  Globals globals;
  app.add_flag("-q,--quiet", globals.quiet, "No progress or notes on stderr");
  app.set_version_flag("--version", "vakhum 0.1.0");

  Action run;
  add_demo_command(app, globals, run);
  add_rotation_command(app, globals, run);
  add_pgd_commands(app, globals, run);
  add_mesh_commands(app, globals, run);
  add_ct_commands(app, globals, run);
  add_skeleton_commands(app, globals, run);
  add_animate_command(app, globals, run);
  add_landmarks_commands(app, globals, run);
  add_db_commands(app, globals, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? exit_ok : exit_usage;
  }
  try {
    run();
    return exit_ok;
  } catch (const vakhum::ParseError& error) {
    std::cerr << "vakhum: error: " << error.what() << '\n';
    return exit_bad_file;
  } catch (const vakhum::InputError& error) {
    std::cerr << "vakhum: error: " << error.what() << '\n';
    return exit_bad_input;
  } catch (const CLI::Error& error) {
    std::cerr << "vakhum: error: " << error.what() << '\n';
    return exit_usage;
  } catch (const std::exception& error) {
    std::cerr << "vakhum: error: " << error.what() << '\n';
    return exit_failure;
  }
}
