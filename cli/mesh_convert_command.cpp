// vakhum mesh convert | decimate: a bone surface model into another format,
// and down to fewer facets (decimate, Table 2 resolutions of §3.3).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "vakhum/surface/decimate.h"
#include "vakhum/surface/decimate_shells.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/model_resolution.h"

namespace vakhum::cli {
namespace {

struct MeshConvertOptions {
  std::string input;
  std::string output;
  bool ascii = false;
  bool json = false;
  std::optional<std::size_t> facets;
  std::string resolution;
  std::string bone;
};

// The facets asked for: --facets, or Table 2 for --resolution and --bone (the
// bone taken from the input's file name when --bone is not given).
// With --resolution the target is per shell (decimate_shells.h): this is
// the file's own, which the shells whose patches name no bone share.
struct Target {
  std::size_t facets = 0;
  std::string source;  // "--facets" or "Table 2, medium, Femur"
  std::optional<ModelResolution> resolution;  // --resolution: each shell to its own target
  std::string unnamed;  // the file name that names no bone (no --bone): the patches must
};

std::optional<Target> requested_target(const MeshConvertOptions& o) {
  if (o.facets) return Target{*o.facets, "--facets", std::nullopt, ""};
  if (o.resolution.empty()) return std::nullopt;
  try {
    const ModelResolution resolution = parse_model_resolution(o.resolution);
    std::string bone = o.bone;
    if (bone.empty()) {
      bone = std::filesystem::path(o.input).stem().string();
      try {
        find_bone_resolutions(bone);
      } catch (const InputError&) {
        // The patches of a SURF (or STL solids, OBJ groups) may name the bones.
        return Target{0, "Table 2, " + std::string(to_string(resolution)) + ", the bones its patches name",
                      resolution, bone};
      }
    }
    const std::size_t facets = model_resolution_facets(bone, resolution);
    return Target{facets,
                  "Table 2, " + std::string(to_string(resolution)) + ", " + std::string(find_bone_resolutions(bone).bone),
                  resolution, ""};
  } catch (const InputError& error) {
    throw CLI::ValidationError(error.what());
  }
}

// The shells' targets, a command-line error when a shell has no bone.
std::vector<ShellTarget> resolution_shell_targets(const TriMesh& input, const Target& target) {
  try {
    return shell_targets(input, target.unnamed.empty() ? std::optional<std::size_t>(target.facets) : std::nullopt,
                         *target.resolution);
  } catch (const InputError& error) {
    if (target.unnamed.empty()) throw CLI::ValidationError(error.what());
    throw CLI::ValidationError("--resolution needs --bone: the file name \"" + target.unnamed +
                               "\" names no bone of Table 2 (" + error.what() + ")");
  }
}

void convert_mesh(const MeshConvertOptions& o, const Globals& globals) {
  const std::optional<Target> target = requested_target(o);
  check_output(o.output, {.extensions = surface_extensions});  // a format and a folder, before reading
  const TriMesh input = read_mesh(o.input);
  const auto start = std::chrono::steady_clock::now();
  DecimateResult result;
  std::vector<ShellTarget> shells;
  std::vector<std::size_t> shell_facets;
  if (target) {
    DecimateOptions options;
    options.target_facets = target->facets;
    options.progress = progress_reporter(globals, "mesh decimate");
    if (target->resolution) {  // Table 2 counts are per bone: each shell to its own
      shells = resolution_shell_targets(input, *target);
      ShellDecimation decimation = decimate_shells(input, shells, options);
      result = std::move(decimation.result);
      shell_facets = std::move(decimation.shell_facets);
    } else {
      result = decimate(input, options);
    }
  } else {
    result.mesh = input;
    result.input_facets = result.target_facets = input.triangles.size();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_mesh(result.mesh, o.output, MeshWriteOptions{o.ascii});

  const std::size_t facets = result.mesh.triangles.size();
  const std::size_t target_facets = result.target_facets;  // with shells, the sum of theirs
  if (shells.size() > 1) {
    for (std::size_t i = 0; i < shells.size(); ++i) {
      note(globals, o.input + ": shell " + std::to_string(i + 1) + " of " + std::to_string(shells.size()) + ": " +
                        std::to_string(shells[i].facets) + " -> " + std::to_string(shell_facets[i]) + " facets (target " +
                        std::to_string(shells[i].target_facets) +
                        (shells[i].bone.empty() ? ", its share of the file's target by facets"
                                                : ", Table 2 " + std::string(to_string(*target->resolution)) + " " +
                                                      shells[i].bone + ", named by its patch") +
                        ")");
    }
  }
  if (target && target_facets >= result.input_facets) {
    note(globals, o.input + ": " + std::to_string(result.input_facets) + " facets, not more than the target " +
                      std::to_string(target_facets) + ": copied unchanged");
  } else if (target && !result.target_reached) {
    note(globals, o.input + ": stopped at " + std::to_string(facets) + " facets, above the target " +
                      std::to_string(target_facets) +
                      ": the topology (a closed surface keeps at least 4 facets per component, more with handles) "
                      "or the guards against flipped and thin facets allow no further collapse");
  }
  if (o.json) {
    nlohmann::json out = {{"input", o.input},
                          {"output", o.output},
                          {"input_facets", result.input_facets},
                          {"facets", facets},
                          {"vertices", result.mesh.vertices.size()},
                          {"target_facets", nullptr},
                          {"target", nullptr},
                          {"target_reached", result.target_reached},
                          {"seconds", seconds}};
    if (target) {
      out["target_facets"] = target_facets;
      out["target"] = target->source;
    }
    if (!shells.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < shells.size(); ++i) {
        list.push_back({{"input_facets", shells[i].facets},
                        {"target_facets", shells[i].target_facets},
                        {"facets", shell_facets[i]},
                        {"bone", shells[i].bone.empty() ? nlohmann::json(nullptr) : nlohmann::json(shells[i].bone)}});
      }
      out["shells"] = list;
    }
    std::cout << out.dump(2) << '\n';
    return;
  }
  if (target) {
    std::printf("%s: %zu -> %zu facets (target %zu, %s) in %.3f s\n  written to %s\n", o.input.c_str(),
                result.input_facets, facets, target_facets, target->source.c_str(), seconds, o.output.c_str());
  } else {
    std::printf("%s: %zu facets, written to %s\n", o.input.c_str(), facets, o.output.c_str());
  }
}

// A command with the options `convert` and `decimate` share: the input,
// the output (positional or -o), the target and the output format.
CLI::App* add_command(CLI::App& mesh, const std::string& name, const std::string& help,
                      const std::string& output_flag, MeshConvertOptions& o) {
  CLI::App* command = mesh.add_subcommand(name, help);
  command->add_option("input", o.input, "Surface file to read: STL, SURF, VRML, OBJ, PLY")
      ->required()
      ->check(existing_input_file);
  command->add_option(output_flag, o.output,
                      "File to write, the format from its extension (written whole or not at all)")
      ->required();
  CLI::Option* facets = command->add_option("--facets", o.facets, "Decimate to N facets (see `mesh decimate --help`)")
                            ->check(non_negative_number);
  CLI::Option* resolution =
      command->add_option("--resolution", o.resolution, "Decimate to the Table 2 facet count of --bone: medium or small")
          ->check(CLI::IsMember({"medium", "small"}, CLI::ignore_case));
  command
      ->add_option("--bone", o.bone,
                   "Table 2 bone for --resolution, any case: femur, tibia, fibula, patella, talus, calcaneus, "
                   "navicular, cuboid, cuneiform, metatarsal, pelvis (iliac, hip bone), sacrum, coccyx, l4, l5, "
                   "fabella, sesamoid, trigone, foot, hip cup, femoral component, pin, ... "
                   "(default: from the input's file name, femur_r.stl -> Femur; a shell whose patch names a "
                   "bone takes that bone's count)")
      ->needs(resolution);
  facets->excludes(resolution);
  command->add_flag("--ascii", o.ascii, "ASCII output (STL, SURF, PLY) instead of binary");
  command->add_flag("--json", o.json,
                    "Machine-readable summary (keys: input_facets, facets, target_facets, target_reached, seconds)");
  return command;
}

}  // namespace

void add_mesh_convert_command(CLI::App& mesh, const Globals& globals, Action& run) {
  auto o = std::make_shared<MeshConvertOptions>();
  CLI::App* command = add_command(
      mesh, "convert",
      "Converts a surface model between STL, SURF, VRML (.wrl, .wrl.gz), OBJ and PLY, the output format\n"
      "taken from its extension; optionally decimates it on the way (as `mesh decimate`).\n"
      "Examples: vakhum mesh convert femur_r.stl femur_r.wrl\n"
      "          vakhum mesh convert femur_r.stl femur_r_small.surf --resolution small --bone femur",
      "output", *o);
  command->callback([o, &globals, &run] { run = [o, &globals] { convert_mesh(*o, globals); }; });
}

void add_mesh_decimate_command(CLI::App& mesh, const Globals& globals, Action& run) {
  auto o = std::make_shared<MeshConvertOptions>();
  CLI::App* command = add_command(
      mesh, "decimate",
      "Reduces a surface model to fewer facets (guide §3.3: the medium and small resolutions of Table 2)\n"
      "by quadric error metric edge collapse (Garland & Heckbert 1997). A closed manifold stays closed\n"
      "and manifold, with no flipped or degenerate facet and no facet crossing another; a closed mesh ends\n"
      "at the target or one below (each collapse removes two facets). A target at or above the facet count\n"
      "copies the mesh; one the topology cannot reach (below 4 facets for a closed surface) gives the closest\n"
      "possible, with a note.\n"
      "With --resolution, a file of several shells (a tibia and its fibula in one STL) is decimated shell by\n"
      "shell: a shell whose patch names a bone (a SURF patch, an STL solid, an OBJ group: Fibula) gets that\n"
      "bone's Table 2 count, any other shell its share of the file's count by facets; --facets N is the whole\n"
      "file's count. See docs/surface-formats.md, decimation of multi-shell files.\n"
      "Examples: vakhum mesh decimate femur_r.stl -o femur_r_medium.stl --resolution medium\n"
      "          vakhum mesh decimate tibia_r.stl -o tibia_r_20k.stl --facets 20000 --json",
      "-o,--output", *o);
  command->callback([o, &globals, &run] {
    if (!o->facets && o->resolution.empty())
      throw CLI::ValidationError("mesh decimate needs --facets N or --resolution medium|small");
    run = [o, &globals] { convert_mesh(*o, globals); };
  });
}

}  // namespace vakhum::cli
