#pragma once
// The vakhum command line: one file per command group, each a thin layer
// over the library. Exit codes (also in `vakhum --help`):
//   0 success, 1 unexpected failure, 2 bad command line,
//   3 malformed input file, 4 input that parses but cannot be used.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/imaging/volume.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/missing_motion.h"

namespace vakhum::cli {

enum ExitCode : int { exit_ok = 0, exit_failure = 1, exit_usage = 2, exit_bad_file = 3, exit_bad_input = 4 };

/// Options every command shares.
struct Globals {
  bool quiet = false;  ///< no progress or notes on stderr
  /// --threads: the library's default thread count (io/parallel.h,
  /// set_default_thread_count); 0: VAKHUM_THREADS, else one per core.
  std::size_t threads = 0;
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
void add_fe_commands(CLI::App& app, const Globals& globals, Action& run);
void add_serve_command(CLI::App& app, const Globals& globals, Action& run);

/// The synthetic subject of `vakhum demo`'s defaults, the tree of a command
/// given none: its cache folder, where it is written first if missing
/// (synthetic/subject_folder.h), with progress and a note (cli/demo_command.cpp).
std::filesystem::path default_synthetic_subject(const Globals& globals);
// The commands of the `mesh` group, each in its own file.
void add_mesh_info_command(CLI::App& mesh, const Globals& globals, Action& run);      // mesh info
void add_mesh_distance_command(CLI::App& mesh, const Globals& globals, Action& run);  // mesh distance
void add_mesh_convert_command(CLI::App& mesh, const Globals& globals, Action& run);   // mesh convert
void add_mesh_decimate_command(CLI::App& mesh, const Globals& globals, Action& run);  // mesh decimate
// The commands of the `pgd` group in their own files.
void add_pgd_angles_command(CLI::App& pgd, const Globals& globals, Action& run);  // pgd angles
void add_pgd_export_command(CLI::App& pgd, const Globals& globals, Action& run);  // pgd export
// Commands of the `ct` and `skeleton` groups in their own files.
void add_ct_fiducials_command(CLI::App& ct, const Globals& globals, Action& run);         // ct fiducials
void add_skeleton_align_command(CLI::App& skeleton, const Globals& globals, Action& run);  // skeleton align
// The commands of the `fe` group, each in its own file.
void add_fe_convert_command(CLI::App& fe, const Globals& globals, Action& run);  // fe convert
void add_fe_mesh_command(CLI::App& fe, const Globals& globals, Action& run);      // fe mesh
void add_fe_info_command(CLI::App& fe, Action& run);                              // fe info (fe_mesh_command.cpp)
void add_fe_render_command(CLI::App& fe, Action& run);                            // fe render
void add_fe_register_command(CLI::App& fe, const Globals& globals, Action& run);  // fe register (fe_render_command.cpp)
void add_fe_map_command(CLI::App& fe, const Globals& globals, Action& run);      // fe map
// The commands of the `ct` group in files of their own.
void add_ct_surface_command(CLI::App& ct, const Globals& globals, Action& run);  // ct surface

/// The input options of a `ct` command: the DICOM folder (or one NRRD or
/// NIfTI file), --dataset (unless `dataset` is null) (cli/ct_command.cpp).
/// Threads: the global --threads.
void add_ct_input_options(CLI::App& command, std::string& folder, std::size_t* dataset);

/// Scans `folder` for DICOM and loads dataset `choice` (from 1, as `vakhum ct
/// info` lists them) stacked in the CT frame, with progress and notes on
/// stderr, or reads a NRRD or NIfTI file as the one dataset
/// (imaging/volume_file.h; cli/ct_command.cpp): the CT of `ct` and `fe map`.
Volume load_ct_dataset(const Globals& globals, const std::string& folder, std::size_t choice);

/// Checks of input arguments, which may pass through a zip archive
/// (vakhum/io/input_file.h): DATA/vakhum_stl/x.zip/femur_r.stl.
/// A file, or an archive member:
extern const CLI::Validator existing_input_file;
/// A file, a folder, an archive, or a member or folder inside one:
extern const CLI::Validator existing_input;

/// Numbers of options, with messages that say what is expected (CLI11's
/// PositiveNumber prints its limit, 1.79769e+308, in full):
extern const CLI::Validator positive_number;      ///< > 0
extern const CLI::Validator non_negative_number;  ///< >= 0
extern const CLI::Validator frame_number;         ///< an integer from 1

/// The one format of every command-line error: "vakhum: error: WHAT" and a
/// line "Run 'vakhum COMMAND --help' ..." naming the command being run.
std::string usage_error_text(const CLI::App& top, const std::exception& error);

/// The value of an option parsed by the library (a window, an --assign
/// list): its InputError is a command-line mistake, exit 2. `option` is
/// put before the message, unless empty (a message that names it already).
template <typename Parse>
auto option_value(const std::string& option, Parse parse) {
  try {
    return parse();
  } catch (const InputError& error) {
    if (option.empty()) throw CLI::ValidationError(error.what());
    throw CLI::ValidationError(option, error.what());
  }
}

/// outputs.add(destination, rules) (vakhum/io/atomic_output.h: checked now,
/// written under a staging name, committed together). For a command with
/// --mkdir, the message for a missing folder says so.
std::filesystem::path add_output(OutputSet& outputs, const std::filesystem::path& destination,
                                 const OutputRules& rules = {}, bool has_mkdir = false);

/// check_output_path for a command's single output, before any input is read.
void check_output(const std::filesystem::path& destination, const OutputRules& rules = {}, bool has_mkdir = false);

/// check_output_folder for the output folder of a command with --mkdir: the
/// folder may be made, the folders above it only with --mkdir.
void check_output_dir(const std::filesystem::path& folder, bool mkdir);

/// The alignment file's C_low->up (skeleton/alignment.h), refused (exit 4)
/// when it is not a rotation and a translation, unless `allow_nonrigid`:
/// then applied as given, with a note of how far from rigid it is.
Eigen::Matrix4d checked_alignment(const std::string& file, bool allow_nonrigid, const Globals& globals);

/// A note on stderr unless --quiet.
void note(const Globals& globals, const std::string& text);

/// Segments of the trial `file` that cannot move (kinematics/missing_motion.h):
/// InputError (exit 4) naming each once, with the --allow-missing hint, unless
/// `allow`; then one note per segment: "note: <file>: <what is missing>: <consequence>".
void check_missing_motion(const std::vector<MissingMotion>& missing, const std::string& file, bool allow,
                          const Globals& globals, const std::string& consequence);

/// --assign LANDMARK=SEGMENT,... (comma-separated, or given again): the
/// overrides of the landmark-to-segment rule (parse_landmark_assignment).
void add_landmark_assign_option(CLI::App& command, std::vector<std::string>& assign);

/// The options that choose which landmarks a trial's simulation moves (`pgd
/// simulate`, `pgd export`; cli/pgd_command.cpp): --landmarks all|subset,
/// --allow-missing, --assign.
void add_landmark_simulation_options(CLI::App& command, std::string& landmarks, bool& allow_missing,
                                     std::vector<std::string>& assign);

/// A progress reporter for long work on stderr (io/progress_text.h): a bar
/// updated in place when stderr is a terminal, else a line "label: 42%" every
/// 10 % at most; silent with --quiet and for work that ends within a second.
std::function<void(std::size_t, std::size_t)> progress_reporter(const Globals& globals, std::string label);

}  // namespace vakhum::cli
