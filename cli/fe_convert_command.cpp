// vakhum fe convert: an FE model from one format into another (guide
// chapter IV: NEUTRAL (Patran 2.5), NASTRAN, ANSYS; also Abaqus and VTU).
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "vakhum/fe/fe_mesh_io.h"

namespace vakhum::cli {
namespace {

struct FeConvertOptions {
  std::string input;
  std::string output;
  std::string format;  // empty: from the output's extension
  bool json = false;
};

void convert_fe_mesh(const FeConvertOptions& o, const Globals& globals) {
  const std::optional<FeFormat> format = o.format.empty() ? std::nullopt : fe_format_from_name(o.format);
  // A format and a folder, before reading: with --format any name will do.
  check_output(o.output, {.extensions = format ? std::vector<std::string>{} : fe_extensions});
  const FeMesh mesh = read_fe_mesh(o.input);
  const FeFormat input_format = detect_fe_format(o.input);
  write_fe_mesh(mesh, o.output, format);
  const FeFormat output_format = format ? *format : fe_format_from_extension(o.output);
  std::size_t dropped = 0;  // kept cards are written back only into their own format
  for (const FeExtra& extra : mesh.extras) dropped += extra.format != fe_format_name(output_format) ? 1 : 0;
  if (dropped > 0) {
    note(globals, "note: " + o.input + ": " + std::to_string(dropped) + " card(s) that the " +
                      std::string(fe_format_name(input_format)) + " reader kept uninterpreted are not written to the " +
                      std::string(fe_format_name(output_format)) + " output");
  }

  std::map<std::string, std::size_t> types;
  for (const FeElement& e : mesh.elements) ++types[std::string(element_type_name(e.type))];
  if (o.json) {
    nlohmann::json out = {{"input", o.input},
                          {"input_format", fe_format_name(input_format)},
                          {"output", o.output},
                          {"output_format", fe_format_name(output_format)},
                          {"nodes", mesh.nodes.size()},
                          {"elements", mesh.elements.size()},
                          {"element_types", types},
                          {"materials", mesh.materials.size()},
                          {"kept_cards", mesh.extras.size()}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::string type_list;
  for (const auto& [name, count] : types) type_list += (type_list.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  std::printf("%s (%s): %zu nodes, %zu elements%s%s%s, %zu materials\n  written to %s (%s)\n", o.input.c_str(),
              std::string(fe_format_name(input_format)).c_str(), mesh.nodes.size(), mesh.elements.size(),
              type_list.empty() ? "" : " (", type_list.c_str(), type_list.empty() ? "" : ")", mesh.materials.size(),
              o.output.c_str(), std::string(fe_format_name(output_format)).c_str());
}

}  // namespace

void add_fe_convert_command(CLI::App& fe, const Globals& globals, Action& run) {
  auto o = std::make_shared<FeConvertOptions>();
  CLI::App* command = fe.add_subcommand(
      "convert",
      "Converts an FE model between Patran 2.5 neutral (.neu), NASTRAN bulk data (.bdf .nas .dat),\n"
      "ANSYS APDL input (.ans .mac), ANSYS CDB (.cdb), Abaqus input (.inp) and VTU (.vtu). The input\n"
      "format is found from its content (a HyperMesh ANSYS deck named .inp is read as ANSYS), the output\n"
      "format from its extension or --format. Node and element ids, element types and materials are\n"
      "kept; cards the reader does not interpret are kept when the output has the input's format.\n"
      "See docs/fe-formats.md for what each format holds.\n"
      "Examples: vakhum fe convert data/example/vakhum_example-hexa.bdf hexa.vtu   (in the source tree)\n"
      "          vakhum fe convert femur.neu femur.inp\n"
      "          vakhum fe convert mesh.cdb mesh.vtu --json\n"
      "          vakhum fe convert mesh.bdf mesh.txt --format ansys-apdl");
  command->add_option("input", o->input, "FE model to read: Patran, NASTRAN, ANSYS APDL or CDB, Abaqus, VTU")
      ->required()
      ->check(existing_input_file);
  command->add_option("output", o->output, "File to write (written whole or not at all)")->required();
  command->add_option("--format", o->format, "Output format instead of the one of the extension")
      ->check(CLI::IsMember({"patran", "nastran", "ansys-apdl", "ansys-cdb", "abaqus", "vtu"}));
  command->add_flag("--json", o->json,
                    "Machine-readable summary (keys: input, input_format, output, output_format, nodes, elements, "
                    "element_types, materials, kept_cards)");
  command->callback([o, &globals, &run] { run = [o, &globals] { convert_fe_mesh(*o, globals); }; });
}

}  // namespace vakhum::cli
