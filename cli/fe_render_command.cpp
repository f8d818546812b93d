// vakhum fe render | register: the guide's "image of each mesh" (chapter IV),
// and the lower meshes registered to the upper ones with C_low->up.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/database/name_facts.h"
#include "vakhum/fe/align_fe_mesh.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/fe_render.h"
#include "vakhum/imaging/png_writer.h"
#include "vakhum/imaging/tiff_writer.h"

namespace vakhum::cli {
namespace {

struct RenderOptions {
  std::string input, output, view = "front", colour = "material", title;
  std::size_t width = 1200, height = 1000;
};

// "femur_r_level4.neu (FE level 4)": the file, and the level its name gives.
std::string picture_title(const std::string& input) {
  std::string title = std::filesystem::path(input).filename().string();
  if (const std::optional<int> level = name_facts(input, "fe").level) {
    title += " (FE level " + std::to_string(*level) + ")";
  }
  return title;
}

void render(const RenderOptions& o) {
  const FeView view = option_value("--view", [&] {
    if (const auto v = fe_view_from_name(o.view)) return *v;
    throw InputError("'" + o.view + "': expected front, back, right, side, left, top, bottom or iso");
  });
  const FeColouring colouring = option_value("--colour", [&] {
    if (const auto c = fe_colouring_from_name(o.colour)) return *c;
    throw InputError("'" + o.colour + "': expected material, E or quality");
  });
  check_output(o.output, {.extensions = {".tiff", ".tif", ".png"}});
  const FeMesh mesh = read_fe_mesh(o.input);
  FeRenderOptions options;
  options.view = view;
  options.colouring = colouring;
  options.width = o.width;
  options.height = o.height;
  options.title = o.title.empty() ? picture_title(o.input) : o.title;
  RgbImage image;
  try {
    image = render_fe_mesh(mesh, options);
  } catch (const InputError& error) {
    throw InputError(o.input + ": " + error.what());
  }
  const std::string extension = std::filesystem::path(o.output).extension().string();
  if (extension == ".png" || extension == ".PNG") {
    write_png_rgb8(o.output, image.width, image.height, image.pixels);
  } else {
    write_tiff_rgb8(o.output, image, options.title);
  }
}

struct RegisterOptions {
  std::string input, alignment, output, format;
  bool allow_nonrigid = false;
};

void register_mesh(const RegisterOptions& o, const Globals& globals) {
  const std::optional<FeFormat> format =
      o.format.empty() ? std::nullopt : std::optional(option_value("--format", [&] {
        if (const auto f = fe_format_from_name(o.format)) return *f;
        throw InputError("'" + o.format + "': expected patran, nastran, ansys-apdl, ansys-cdb, abaqus or vtu");
      }));
  check_output(o.output, format ? OutputRules{} : OutputRules{.extensions = fe_extensions});
  const Eigen::Matrix4d c = checked_alignment(o.alignment, o.allow_nonrigid, globals);
  const FeMesh mesh = read_fe_mesh(o.input);
  write_fe_mesh(align_fe_mesh(mesh, c, o.alignment), o.output, format);
}

}  // namespace

void add_fe_render_command(CLI::App& fe, Action& run) {
  auto render_options = std::make_shared<RenderOptions>();
  CLI::App* render_command = fe.add_subcommand(
      "render",
      "A picture of a mesh (the guide's TIFF image of each mesh): outer faces flat-shaded with element edges,\n"
      "coloured by material, E or element quality, with a colour key and a title (docs/fe-pictures.md).\n"
      "Example: vakhum fe render femur_r_level4.neu --view front --colour E -o femur_r_level4.tiff");
  render_command->add_option("mesh", render_options->input, "FE mesh, any format vakhum reads (docs/fe-formats.md)")
      ->required()
      ->check(existing_input_file);
  render_command->add_option("-o,--output", render_options->output, "picture: .tiff, .tif or .png")->required();
  render_command->add_option("--view", render_options->view, "front, back, right (= side), left, top, bottom or iso")
      ->capture_default_str();
  render_command->add_option("--colour,--color", render_options->colour, "material, E or quality")
      ->capture_default_str();
  render_command->add_option("--width", render_options->width, "px")->capture_default_str()->check(CLI::Range(200, 8000));
  render_command->add_option("--height", render_options->height, "px")->capture_default_str()->check(CLI::Range(200, 8000));
  render_command->add_option("--title", render_options->title, "first line of the title (default: the file and its FE level)");
  render_command->callback([render_options, &run] { run = [render_options] { render(*render_options); }; });
}

void add_fe_register_command(CLI::App& fe, const Globals& globals, Action& run) {
  auto register_options = std::make_shared<RegisterOptions>();
  CLI::App* register_command = fe.add_subcommand(
      "register",
      "A mesh of the lower CT dataset moved into the upper one by C_low->up (guide chapters IV and V),\n"
      "elements, ids and materials unchanged; the output format from its extension or --format.\n"
      "Example: vakhum fe register tibia_r_level4.neu --alignment C_low_up.txt -o tibia_r_level4_up.neu");
  register_command->add_option("mesh", register_options->input, "FE mesh in the lower CT frame")
      ->required()
      ->check(existing_input_file);
  register_command->add_option("--alignment", register_options->alignment,
                               "C_low->up: 3 or 4 rows of 4 numbers, mm (docs/alignment-format.md)")
      ->required()
      ->check(existing_input_file);
  register_command->add_option("-o,--output", register_options->output, "FE mesh in the upper CT frame")->required();
  register_command->add_option("--format", register_options->format,
                               "patran, nastran, ansys-apdl, ansys-cdb, abaqus or vtu (default: from the extension)");
  register_command->add_flag("--allow-nonrigid", register_options->allow_nonrigid,
                             "apply a C that is not a rotation and a translation, with a note");
  register_command->callback(
      [register_options, &globals, &run] { run = [register_options, &globals] { register_mesh(*register_options, globals); }; });
}

}  // namespace vakhum::cli
