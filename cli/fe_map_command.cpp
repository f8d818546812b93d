// vakhum fe map: BONEMAT material mapping from the CT the mesh was built on
// (guide chapter IV §2; fe/bonemat.h, docs/fe-bonemat.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "vakhum/fe/bonemat.h"
#include "vakhum/fe/fe_info_json.h"
#include "vakhum/fe/bonemat_parameters.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/material_binning.h"

namespace vakhum::cli {
namespace {

struct MapOptions {
  std::string mesh, ct, output, frequency, params, method, grouping;
  std::optional<double> gap, poisson, min_modulus;
  std::optional<std::size_t> materials, steps;
  std::vector<double> calibration, correction, correction_thresholds, elasticity, elasticity_thresholds;
  std::size_t dataset = 1;
  bool json = false;
};

// An interval set from `values` (per_relation numbers each, 1 or 3 relations)
// and, with three, `thresholds` (two): the command-line form of a relation.
template <typename Relation>
IntervalRelations<Relation> interval_option(const std::vector<double>& values, const std::vector<double>& thresholds,
                                            std::size_t per_relation, const std::string& option,
                                            const std::string& threshold_option) {
  IntervalRelations<Relation> set;
  if (values.size() != per_relation && values.size() != 3 * per_relation) {
    throw CLI::ValidationError(option, "expected " + std::to_string(per_relation) + " or " +
                                           std::to_string(3 * per_relation) + " numbers (1 or 3 intervals), found " +
                                           std::to_string(values.size()));
  }
  set.intervals = values.size() / per_relation;
  for (std::size_t i = 0; i < set.intervals; ++i) {
    const double* v = values.data() + i * per_relation;
    if constexpr (std::is_same_v<Relation, PowerRelation>) {
      set.relations[i] = PowerRelation{v[0], v[1], v[2]};
    } else {
      set.relations[i] = LinearRelation{v[0], v[1]};
    }
  }
  if (set.intervals == 3) {
    if (thresholds.size() != 2 || thresholds[0] > thresholds[1]) {
      throw CLI::ValidationError(threshold_option, "three intervals need two ascending thresholds T1,T2");
    }
    set.threshold1 = thresholds[0];
    set.threshold2 = thresholds[1];
  } else if (!thresholds.empty()) {
    throw CLI::ValidationError(threshold_option, "thresholds are for three intervals");
  }
  return set;
}

// --params first, then each option given on the command line over it.
BonematParameterFile options_of(const MapOptions& o) {
  BonematParameterFile p;
  if (!o.params.empty()) p = read_bonemat_parameters(o.params);
  BonematOptions& b = p.options;
  if (!o.method.empty()) {
    b.method = o.method == "v1"   ? BonematMethod::v1_hu_average
               : o.method == "v2" ? BonematMethod::v2_hu_integration
                                  : BonematMethod::v3_modulus_integration;
  }
  if (!o.grouping.empty()) b.grouping = o.grouping == "max" ? GroupDensity::max : GroupDensity::mean;
  if (o.gap) b.gap = *o.gap;
  if (o.poisson) {
    if (!(*o.poisson > -1 && *o.poisson < 0.5)) throw CLI::ValidationError("--poisson", "expected a value in (-1, 0.5)");
    b.poisson_ratio = *o.poisson;
  }
  if (o.min_modulus) b.min_modulus = *o.min_modulus;
  if (o.materials) b.max_materials = *o.materials;
  if (o.steps) b.steps = *o.steps;
  if (!o.calibration.empty()) {
    if (o.calibration.size() != 2) throw CLI::ValidationError("--calibration", "expected two numbers A,B");
    b.relations.calibration = {o.calibration[0], o.calibration[1]};
  }
  if (!o.correction.empty()) {
    b.relations.ash_correction = true;
    b.relations.correction = interval_option<LinearRelation>(o.correction, o.correction_thresholds, 2,
                                                             "--ash-correction", "--ash-thresholds");
  }
  if (!o.elasticity.empty()) {
    b.relations.elasticity = interval_option<PowerRelation>(o.elasticity, o.elasticity_thresholds, 3,
                                                            "--elasticity", "--elasticity-thresholds");
  }
  return p;
}

void run_map(const Globals& globals, const MapOptions& o) {
  // Refused before anything is read: the parameters, then every output.
  const BonematParameterFile parameters = options_of(o);
  option_value("", [&] {
    check_bone_density_relations(parameters.options.relations, "the density and elasticity relations");
    return true;
  });
  OutputSet outputs;
  const std::filesystem::path mesh_path = add_output(outputs, o.output, {.extensions = fe_extensions});
  const std::filesystem::path frequency_path =
      o.frequency.empty() ? std::filesystem::path() : add_output(outputs, o.frequency);

  const FeMesh mesh = read_fe_mesh(o.mesh);
  const Volume ct = load_ct_dataset(globals, o.ct, o.dataset);
  const auto start = std::chrono::steady_clock::now();
  const BonematResult result = map_materials(mesh, ct, parameters.options, progress_reporter(globals, "fe map"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_fe_mesh(result.mesh, mesh_path);  // the staged path keeps the name: the format of its extension
  if (!o.frequency.empty()) write_material_frequency(result.binning.groups, frequency_path);
  outputs.commit();  // the mesh and the frequency file, or neither

  if (!parameters.ignored_parts.empty()) {
    note(globals, "note: " + o.params + ": ignore = ... names parts; the mesh is mapped whole (FeMesh has no parts)");
  }
  if (result.samples_outside > 0) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "warning: %.2f %% of the samples, in %zu of %zu elements, lie outside the CT %s and read air "
                  "(-1024 HU): is the mesh in the CT frame?",
                  100 * result.outside_fraction(), result.elements_outside, mesh.elements.size(), o.ct.c_str());
    std::cerr << text << '\n';  // a warning, shown even with --quiet
  }
  const BonematOptions& b = parameters.options;
  if (o.json) {
    const nlohmann::json materials = material_groups_json(result.binning.groups);
    std::cout << nlohmann::json{{"mesh", o.mesh},
                                {"ct", o.ct},
                                {"output", o.output},
                                {"method", bonemat_method_name(b.method)},
                                {"steps", b.steps},
                                {"gap", result.binning.gap},
                                {"elements", mesh.elements.size()},
                                {"materials", materials},
                                {"samples", result.samples},
                                {"samples_outside", result.samples_outside},
                                {"elements_outside", result.elements_outside},
                                {"outside_fraction", result.outside_fraction()},
                                {"seconds", seconds}}
                     .dump(2)
              << '\n';
    return;
  }
  std::printf("%s: %zu elements mapped (%s, n = %zu) in %.3f s: %zu materials, gap %g MPa\n  written to %s\n",
              o.mesh.c_str(), mesh.elements.size(), bonemat_method_name(b.method).c_str(), b.steps, seconds,
              result.binning.groups.size(), result.binning.gap, o.output.c_str());
}

}  // namespace

void add_fe_map_command(CLI::App& fe, const Globals& globals, Action& run) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* map = fe.add_subcommand(
      "map",
      "BONEMAT: the material of every element from the CT the mesh was built on (guide chapter IV §2).\n"
      "Each element's HU (v1: mean of the voxels inside; v2: integrated over n^3 sub-cells; v3: E integrated\n"
      "instead) gives rho = a + b HU and E = a + b rho^c (defaults: Pegg & Gill 2016, VAKHUM pelvis); the\n"
      "moduli are grouped into materials (gap, BONEMAT's binning). Samples outside the CT read air, with a\n"
      "warning. Options override --params (py_bonemat_abaqus's parameter file, or .json). See docs/fe-bonemat.md.\n"
      "Examples: vakhum fe map pelvis_r.inp subject006/dicom --method v3 --gap 50 -o pelvis_r_mat.inp \\\n"
      "            --frequency pelvis_r_mat.txt\n"
      "          /usr/bin/python3 bench/fe_map_bench.py --workdir /tmp/fm   (in the source tree: writes a CT and\n"
      "            a mesh, and compares with py_bonemat), then\n"
      "          vakhum fe map /tmp/fm/bone.inp /tmp/fm/ct --params /tmp/fm/params_E.txt -o /tmp/fm/bone_mat.vtu");
  map->add_option("mesh", o->mesh, "FE mesh with hexa8 or tetra4 elements, in the CT frame")
      ->required()
      ->check(existing_input_file);
  map->add_option("ct", o->ct, "Folder of the CT's DICOM files, as `vakhum ct`")->required()->check(existing_input);
  map->add_option("-o,--output", o->output, "Mesh to write with the materials, the format from its extension")
      ->required();
  map->add_option("--frequency", o->frequency, "BONEMAT's frequency file: rho, E and element count per material");
  map->add_option("--params", o->params, "py_bonemat_abaqus parameter file (key = value), or our .json")
      ->check(existing_input_file);
  map->add_option("--method", o->method, "v1, v2 (default) or v3")->check(CLI::IsMember({"v1", "v2", "v3"}));
  map->add_option("--steps", o->steps, "n, sub-cells per parametric axis (default 4)")->check(positive_number);
  map->add_option("--gap", o->gap, "Binning gap, MPa (default 1; 0: a material per distinct E)")
      ->check(non_negative_number);
  map->add_option("--materials", o->materials, "At most N materials: the gap widened to the least that is enough")
      ->check(positive_number);
  map->add_option("--grouping", o->grouping, "A material's density: mean (default) of its elements, or max (its leader's)")
      ->check(CLI::IsMember({"mean", "max"}));
  map->add_option("--poisson", o->poisson, "Poisson's ratio of every material (default 0.3)");
  map->add_option("--min-modulus", o->min_modulus, "The least E of a material, MPa (default 1e-6)")
      ->check(positive_number);
  map->add_option("--calibration", o->calibration, "A,B of rho_QCT = A + B HU (default -0.021075,0.000786)")
      ->delimiter(',');
  map->add_option("--ash-correction", o->correction, "A,B of rho_ash = A + B rho_QCT, or 6 numbers for 3 intervals")
      ->delimiter(',');
  map->add_option("--ash-thresholds", o->correction_thresholds, "T1,T2 of a 3-interval ash correction")
      ->delimiter(',');
  map->add_option("--elasticity", o->elasticity, "A,B,C of E = A + B rho^C (default 0,2017.3,2.46), or 9 numbers")
      ->delimiter(',');
  map->add_option("--elasticity-thresholds", o->elasticity_thresholds, "T1,T2 of a 3-interval elasticity")
      ->delimiter(',');
  map->add_option("--dataset", o->dataset, "Which CT dataset, from 1 as `vakhum ct info` lists them (default 1)")
      ->check(positive_number);
  map->add_flag("--json", o->json, "Machine-readable summary (materials, outside_fraction, seconds)");
  map->callback([o, &globals, &run] { run = [o, &globals] { run_map(globals, *o); }; });
}

}  // namespace vakhum::cli
