#pragma once
// The vakhum command line: one file per command group, each a thin layer
// over the library. Exit codes (also in `vakhum --help`):
//   0 success, 1 unexpected failure, 2 bad command line,
//   3 malformed input file, 4 input that parses but cannot be used.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace vakhum::cli {

enum ExitCode : int { exit_ok = 0, exit_failure = 1, exit_usage = 2, exit_bad_file = 3, exit_bad_input = 4 };

/// Options every command shares.
struct Globals {
  bool quiet = false;  ///< no progress or notes on stderr
};

/// Registers a command group; `run` is set to the chosen command's action.
using Action = std::function<void()>;
void add_rotation_command(CLI::App& app, const Globals& globals, Action& run);
void add_pgd_commands(CLI::App& app, const Globals& globals, Action& run);
void add_landmarks_commands(CLI::App& app, const Globals& globals, Action& run);
void add_demo_command(CLI::App& app, const Globals& globals, Action& run);
void add_mesh_commands(CLI::App& app, const Globals& globals, Action& run);
void add_ct_commands(CLI::App& app, const Globals& globals, Action& run);
void add_skeleton_commands(CLI::App& app, const Globals& globals, Action& run);
void add_animate_command(CLI::App& app, const Globals& globals, Action& run);
void add_db_commands(CLI::App& app, const Globals& globals, Action& run);
// The commands of the `mesh` group, each in its own file.
void add_mesh_info_command(CLI::App& mesh, const Globals& globals, Action& run);      // mesh info
void add_mesh_distance_command(CLI::App& mesh, const Globals& globals, Action& run);  // mesh distance
void add_mesh_convert_commands(CLI::App& mesh, const Globals& globals, Action& run);  // mesh convert, decimate

/// Checks of input arguments, which may pass through a zip archive
/// (vakhum/io/input_file.h): DATA/vakhum_stl/x.zip/femur_r.stl.
/// A file, or an archive member:
extern const CLI::Validator existing_input_file;
/// A file, a folder, an archive, or a member or folder inside one:
extern const CLI::Validator existing_input;

/// A note on stderr unless --quiet.
void note(const Globals& globals, const std::string& text);

/// A progress reporter for long work: "label: 42%" on stderr, updated in
/// place; silent with --quiet and for work that ends within a second.
std::function<void(std::size_t, std::size_t)> progress_reporter(const Globals& globals, std::string label);

}  // namespace vakhum::cli
