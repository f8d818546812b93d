// vakhum fe mesh | info: a hexahedral mesh of a closed bone surface, as
// HEXAR made the VAKHUM meshes (guide chapter IV, hex_mesh), and the
// measures of any FE mesh (fe_quality).
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "vakhum/fe/fe_info_json.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/hex_mesh.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum::cli {
namespace {

void print_quality(const FeQuality& q) {
  std::printf("  scaled Jacobian  min %.3f, 1st percentile %.3f, mean %.3f (Verdict, over %zu hexa8; 1 is a cuboid)\n",
              q.scaled_jacobian_min, q.scaled_jacobian_p1, q.scaled_jacobian_mean, q.hexa8_elements);
  std::printf("  inverted         %zu elements with det J <= 0 at a corner\n", q.inverted_elements);
  std::printf("  volume           %.3f mm^3\n", q.volume);
  if (q.surface) {
    std::printf("  surface volume   %.3f mm^3 (mesh / surface %.5f)\n", q.surface->surface_volume,
                q.surface->volume_ratio);
    std::printf("  boundary fit     Hausdorff %.4f mm, RMS %.4f mm, mean %.4f mm (from %zu outer faces to the "
                "surface, %zu samples)\n",
                q.surface->hausdorff, q.surface->rms, q.surface->mean, q.boundary_faces, q.surface->samples);
  }
}

struct MeshOptions {
  std::string surface;
  std::string output;
  int level = 3;
  double size = 0;
  bool json = false;
};

void mesh(const MeshOptions& o, const Globals& globals) {
  check_output(o.output, {.extensions = fe_extensions});
  const TriMesh surface = read_mesh(o.surface);
  HexMeshOptions options;
  options.level = o.level;
  options.element_size = o.size;
  options.name = o.surface;
  options.progress = progress_reporter(globals, "fe mesh");
  const FeMesh hexes = hex_mesh(surface, options);
  write_fe_mesh(hexes, o.output);
  const FeQuality q = fe_quality(hexes, &surface);
  if (o.json) {
    const nlohmann::json out = {{"surface", o.surface},
                                {"output", o.output},
                                {"output_format", fe_format_name(fe_format_from_extension(o.output))},
                                {"title", hexes.title},
                                {"nodes", hexes.nodes.size()},
                                {"elements", hexes.elements.size()},
                                {"volume", q.volume},
                                {"quality", fe_quality_json(q)}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::printf("%s: %s\n  %zu nodes, %zu hexa8 elements, written to %s\n", o.surface.c_str(), hexes.title.c_str(),
              hexes.nodes.size(), hexes.elements.size(), o.output.c_str());
  print_quality(q);
}

struct InfoOptions {
  std::string mesh;
  std::string surface;
  bool json = false;
};

void info(const InfoOptions& o) {
  const FeMesh m = read_fe_mesh(o.mesh);
  std::optional<TriMesh> surface;
  if (!o.surface.empty()) surface = read_mesh(o.surface);
  const FeQuality q = fe_quality(m, surface ? &*surface : nullptr);
  if (o.json) {
    std::cout << fe_info_json(m, q).dump(2) << '\n';
    return;
  }
  std::map<std::string, std::size_t> types;
  for (const FeElement& e : m.elements) ++types[std::string(element_type_name(e.type))];
  Eigen::AlignedBox3d box;
  for (const auto& p : m.nodes) box.extend(p);
  std::string type_list;
  for (const auto& [name, count] : types) type_list += (type_list.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  std::printf("%s\n  %zu nodes, %zu elements (%s), %zu materials\n", o.mesh.c_str(), m.nodes.size(),
              m.elements.size(), type_list.empty() ? "none" : type_list.c_str(), m.materials.size());
  if (!box.isEmpty()) {
    std::printf("  bounding box     x %.3f .. %.3f, y %.3f .. %.3f, z %.3f .. %.3f mm\n", box.min().x(),
                box.max().x(), box.min().y(), box.max().y(), box.min().z(), box.max().z());
  }
  print_quality(q);
}

}  // namespace

void add_fe_mesh_command(CLI::App& fe, const Globals& globals, Action& run) {
  auto m = std::make_shared<MeshOptions>();
  CLI::App* mesh_command = fe.add_subcommand(
      "mesh",
      "Meshes the solid a closed bone surface bounds with linear hexahedra (hexa8), grid-based as HEXAR\n"
      "made the VAKHUM meshes: cubes of a Cartesian grid inside the surface, a layer of elements joining\n"
      "them to it, nodes moved onto the surface while every element keeps a scaled Jacobian of 0.3 or\n"
      "more. --level 1 (coarsest) to 6 sets the element size from the solid's volume V:\n"
      "h = V^(1/3) / 10 / 2^((level - 1) / 2), about 1000 elements at level 1, 2.8 times more each level\n"
      "(the S6 femur: 7.5, 5.3, 3.8, 2.7, 1.9, 1.3 mm); --size gives h in mm instead. The output format\n"
      "follows the extension (.neu .bdf .ans .cdb .inp .vtu). See docs/fe-meshing.md.\n"
      "A surface that is not closed and consistently oriented is refused (exit 4).\n"
      "Examples: vakhum fe mesh data/example/vakhum_example-sphere.stl --level 2 -o sphere.vtu   (in the source tree)\n"
      "          vakhum fe mesh femur_r.stl --level 4 -o femur_r_4.neu --json");
  mesh_command->add_option("surface", m->surface, "Closed bone surface: STL, SURF, VRML, OBJ or PLY")
      ->required()
      ->check(existing_input_file);
  mesh_command->add_option("--level", m->level, "Refinement level, 1 (coarsest) to 6 (default 3)")
      ->check(CLI::Range(1, 6));
  mesh_command->add_option("--size", m->size, "Element size in mm, instead of --level")->check(positive_number);
  mesh_command->add_option("-o,--output", m->output, "FE model to write (written whole or not at all)")->required();
  mesh_command->add_flag("--json", m->json,
                         "Machine-readable summary (keys: surface, output, output_format, title, nodes, elements, "
                         "volume, quality)");
  mesh_command->callback([m, &globals, &run] { run = [m, &globals] { mesh(*m, globals); }; });
}

void add_fe_info_command(CLI::App& fe, Action& run) {
  auto i = std::make_shared<InfoOptions>();
  CLI::App* info_command = fe.add_subcommand(
      "info",
      "Measures an FE model: node, element and material counts, bounding box, volume (exact for hexa8\n"
      "and tetra4), Verdict's scaled Jacobian of the hexahedra (min, 1st percentile, mean; 1 is a cuboid)\n"
      "and the elements inverted at a corner. With --surface, also the surface's volume and the distance\n"
      "from the mesh's outer faces to it (Hausdorff, RMS, mean; 4 x 4 area samples a face).\n"
      "Examples: vakhum fe info data/example/vakhum_example-hexa.bdf   (in the source tree)\n"
      "          vakhum fe info femur_r_4.neu --surface femur_r.stl --json");
  info_command->add_option("mesh", i->mesh, "FE model: Patran, NASTRAN, ANSYS APDL or CDB, Abaqus, VTU")
      ->required()
      ->check(existing_input_file);
  info_command->add_option("--surface", i->surface, "Bone surface to measure the mesh against")
      ->check(existing_input_file);
  info_command->add_flag("--json", i->json,
                         "Machine-readable summary (keys: nodes, elements, element_types, materials, "
                         "bounding_box, volume, quality)");
  info_command->callback([i, &run] { run = [i] { info(*i); }; });
}

}  // namespace vakhum::cli
