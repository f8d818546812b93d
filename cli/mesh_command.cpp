// vakhum mesh ...: bone surface models (guide chapter III). Each command
// lives in its own file; this one only makes the group.
#include "commands.h"

namespace vakhum::cli {

void add_mesh_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* mesh = app.add_subcommand("mesh", "Bone surface models: STL, SURF, VRML, OBJ, PLY (guide chapter III)");
  mesh->require_subcommand(1);
  mesh->fallthrough();
  add_mesh_info_command(*mesh, globals, run);
  add_mesh_distance_command(*mesh, globals, run);
  add_mesh_convert_command(*mesh, globals, run);
  add_mesh_decimate_command(*mesh, globals, run);
}

}  // namespace vakhum::cli
