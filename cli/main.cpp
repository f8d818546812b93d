// vakhum: the command line of the VAKHUM toolkit.
#include <algorithm>
#include <iostream>
#include <unistd.h>

#include "commands.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/progress_text.h"
#include "vakhum/io/zip_archive.h"
#include "vakhum/skeleton/alignment.h"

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

// CLI11's range checks print their limits (1.79769e+308 in full): these
// say what is expected instead.
const CLI::Validator positive_number(
    [](std::string& text) {
      double value = 0;
      return CLI::detail::lexical_cast(text, value) && value > 0 ? std::string()
                                                                 : "'" + text + "': expected a number above 0";
    },
    "POSITIVE");

const CLI::Validator non_negative_number(
    [](std::string& text) {
      double value = 0;
      return CLI::detail::lexical_cast(text, value) && value >= 0 ? std::string()
                                                                  : "'" + text + "': expected a number, 0 or above";
    },
    "NONNEGATIVE");

const CLI::Validator frame_number(
    [](std::string& text) {
      std::size_t value = 0;
      return text.find_first_not_of("0123456789") == std::string::npos && CLI::detail::lexical_cast(text, value) &&
                     value >= 1
                 ? std::string()
                 : "'" + text + "': expected a frame number, from 1 as in the guide";
    },
    "FRAME");

Eigen::Matrix4d checked_alignment(const std::string& file, bool allow_nonrigid, const Globals& globals) {
  const Alignment alignment = read_alignment(file);
  const Rigidity r = rigidity(alignment.matrix);
  if (is_rigid(r)) return alignment.matrix;
  if (!allow_nonrigid) rigid_alignment(alignment.matrix, file);  // throws with the numbers
  note(globals, "note: " + file + ": non-rigid alignment applied as given (||R^T R - I|| = " +
                    std::to_string(r.orthogonality_error) + ", det = " + std::to_string(r.determinant) + ")");
  return alignment.matrix;
}

namespace {

// The command the user was running: the deepest subcommand chosen so far.
const CLI::App& chosen_command(const CLI::App& top) {
  const CLI::App* app = &top;
  for (;;) {
    const auto chosen = app->get_subcommands();
    if (chosen.empty()) return *app;
    app = chosen.front();
  }
}

std::string command_name(const CLI::App& app) {
  std::string name = app.get_name();
  for (const CLI::App* parent = app.get_parent(); parent != nullptr; parent = parent->get_parent()) {
    name = parent->get_name() + " " + name;
  }
  return name;
}

std::string subcommand_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

}  // namespace

std::string usage_error_text(const CLI::App& top, const std::exception& error) {
  const CLI::App& command = chosen_command(top);
  std::string message = error.what();
  const auto* cli_error = dynamic_cast<const CLI::Error*>(&error);
  if (cli_error != nullptr && cli_error->get_name() == "RequiredError" &&
      message.find("subcommand") != std::string::npos) {
    // "A subcommand is required": a word that is no command, or none at all.
    std::vector<std::string> left = command.remaining();  // with fallthrough, a stray word may sit in a parent
    for (const CLI::App* parent = command.get_parent(); parent != nullptr; parent = parent->get_parent()) {
      const std::vector<std::string> more = parent->remaining();
      left.insert(left.end(), more.begin(), more.end());
    }
    const auto word = std::find_if(left.begin(), left.end(), [](const std::string& a) { return !a.starts_with('-'); });
    message = word != left.end() ? "unknown command '" + *word + "'" : "a command is required";
    message += "; the commands of '" + command_name(command) + "' are: " + subcommand_names(command);
  }
  if (cli_error != nullptr && cli_error->get_name() == "ConversionError" && message.starts_with("Could not convert: ")) {
    // "Could not convert: --at = abc": every converted option here is a number.
    const std::string rest = message.substr(19);
    const std::size_t equals = rest.find(" = ");
    if (equals != std::string::npos) {
      message = rest.substr(0, equals) + ": '" + rest.substr(equals + 3) + "' is not a number";
    }
  }
  if (!message.empty() && message.back() == '\n') message.pop_back();
  return "vakhum: error: " + message + "\nRun '" + command_name(command) + " --help' for its options and examples.\n";
}

namespace {

template <typename Check>
auto with_mkdir_hint(bool has_mkdir, Check check) {
  try {
    return check();
  } catch (const OutputPathError& error) {
    const std::string message = error.what();
    if (!has_mkdir || message.find("no such folder") == std::string::npos) throw;
    throw OutputPathError(message + "; --mkdir creates it");
  }
}

}  // namespace

std::filesystem::path add_output(OutputSet& outputs, const std::filesystem::path& destination,
                                 const OutputRules& rules, bool has_mkdir) {
  return with_mkdir_hint(has_mkdir, [&] { return outputs.add(destination, rules); });
}

void check_output(const std::filesystem::path& destination, const OutputRules& rules, bool has_mkdir) {
  with_mkdir_hint(has_mkdir, [&] { check_output_path(destination, rules); });
}

void check_output_dir(const std::filesystem::path& folder, bool mkdir) {
  with_mkdir_hint(true, [&] { check_output_folder(folder, mkdir); });
}

void note(const Globals& globals, const std::string& text) {
  if (!globals.quiet) std::cerr << text << '\n';
}

std::function<void(std::size_t, std::size_t)> progress_reporter(const Globals& globals, std::string label) {
  if (globals.quiet) return {};
  // A bar redrawn in place on a terminal only; a log gets a line every 10 % at most.
  static const bool terminal = ::isatty(STDERR_FILENO) == 1;
  return progress_text(std::cerr, std::move(label), {.terminal = terminal});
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
  app.add_option("--threads", globals.threads,
                 "Threads for the parallel work of every command (default 0: $VAKHUM_THREADS, else one per core)");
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
  add_serve_command(app, globals, run);
  add_fe_commands(app, globals, run);

  // Every command-line error, CLI11's or ours, reads "vakhum: error: ..."
  // with a hint, and exits 2.
  app.failure_message([](const CLI::App* top, const CLI::Error& error) { return usage_error_text(*top, error); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? exit_ok : exit_usage;
  }
  vakhum::set_default_thread_count(globals.threads);  // io/parallel.h: the library default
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
    std::cerr << usage_error_text(app, error);
    return exit_usage;
  } catch (const vakhum::OutputPathError& error) {
    std::cerr << usage_error_text(app, error);
    return exit_usage;
  } catch (const std::exception& error) {
    std::cerr << "vakhum: error: " << error.what() << '\n';
    return exit_failure;
  }
}
