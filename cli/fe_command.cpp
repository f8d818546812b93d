// vakhum fe ...: finite-element models (guide chapter IV). Each command
// lives in its own file cli/fe_*_command.cpp; this one only makes the group.
#include "commands.h"

namespace vakhum::cli {

void add_fe_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* fe = app.add_subcommand("fe", "Finite-element models (guide chapter IV)");
  fe->require_subcommand(1);
  fe->fallthrough();
  add_fe_convert_command(*fe, globals, run);
  add_fe_mesh_command(*fe, globals, run);
  add_fe_info_command(*fe, run);
  add_fe_render_command(*fe, run);
  add_fe_register_command(*fe, globals, run);
  add_fe_map_command(*fe, globals, run);
}

}  // namespace vakhum::cli
