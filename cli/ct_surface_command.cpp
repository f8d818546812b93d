// vakhum ct surface: a bone surface model from a CT dataset (guide chapter
// III: "the bone surfaces were extracted from the CT datasets"), in the CT
// frame so that it overlays the images (§3.2): isosurface, then the chosen
// components, then Taubin smoothing.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/imaging/isosurface.h"
#include "vakhum/io/number_format.h"
#include "vakhum/surface/component_selection.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/mesh_topology.h"
#include "vakhum/surface/taubin_smoothing.h"

namespace vakhum::cli {
namespace {

struct SurfaceOptions {
  std::string folder, output;
  double threshold = 0;
  std::vector<double> seed;
  std::size_t largest = 0, smooth = 0, dataset = 1;
  double lambda = TaubinOptions{}.lambda, mu = TaubinOptions{}.mu;
  bool json = false, ascii = false;
};

void run_surface(const Globals& globals, const SurfaceOptions& o) {
  check_output(o.output, {.extensions = surface_extensions});  // a format and a folder, before reading
  const Volume volume = load_ct_dataset(globals, o.folder, o.dataset);
  const auto start = std::chrono::steady_clock::now();
  TriMesh mesh = option_value("--threshold", [&] {
    return isosurface(volume, o.threshold, {.progress = progress_reporter(globals, "isosurface")});
  });
  const double extract_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t found = connected_components(mesh).count;
  if (mesh.triangles.empty()) {
    throw InputError(o.folder + ": no voxel reaches " + std::to_string(o.threshold) + " HU: the surface is empty");
  }
  std::size_t kept = found;
  if (!o.seed.empty() || o.largest > 0) {
    ComponentSelection selection = o.seed.empty() ? largest_components(mesh, o.largest)
                                                  : seeded_component(mesh, {o.seed[0], o.seed[1], o.seed[2]});
    kept = selection.kept.size();
    mesh = std::move(selection.mesh);
  }
  if (o.smooth > 0) {
    mesh = option_value("", [&] {
      return taubin_smoothing(mesh, {.iterations = o.smooth, .lambda = o.lambda, .mu = o.mu});
    });
  }
  write_mesh(mesh, o.output, MeshWriteOptions{o.ascii});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const MeshReport r = check_mesh(mesh, {.max_self_intersections = 1});
  if (o.json) {
    const nlohmann::json out = {{"folder", o.folder},
                                {"output", o.output},
                                {"threshold_hu", o.threshold},
                                {"volume_size", {volume.columns, volume.rows, volume.slices}},
                                {"vertices", r.vertex_count},
                                {"facets", r.triangle_count},
                                {"components_found", found},
                                {"components_kept", kept},
                                {"area_mm2", r.area},
                                {"volume_mm3", r.signed_volume},
                                {"closed", r.closed()},
                                {"manifold", r.manifold()},
                                {"consistently_oriented", r.consistently_oriented()},
                                {"smoothing_iterations", o.smooth},
                                {"extract_seconds", extract_seconds},
                                {"seconds", seconds}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::printf("%s: %zu vertices, %zu facets, %zu of %zu component(s), area %.1f mm^2, volume %.1f mm^3, %s, %s\n",
              o.output.c_str(), r.vertex_count, r.triangle_count, kept, found, r.area, r.signed_volume,
              r.closed() ? "closed" : "open", r.manifold() ? "manifold" : "not manifold");
}

}  // namespace

void add_ct_surface_command(CLI::App& ct, const Globals& globals, Action& run) {
  auto o = std::make_shared<SurfaceOptions>();
  CLI::App* surface = ct.add_subcommand(
      "surface",
      "The surface where the CT crosses a threshold (marching cubes with a consistent case table, the\n"
      "volume padded with air: closed and manifold), in the CT frame so that it overlays the images\n"
      "(guide §3.2), normals towards the lower HU. Optionally only the component around a seed point or\n"
      "the largest ones by enclosed volume (cavities, such as marrow below the threshold, are then\n"
      "dropped), and Taubin smoothing, which keeps the volume. See docs/ct-surface.md.\n"
      "Example: vakhum ct surface dicom/ --threshold 200 --largest 1 --smooth 10 -o femur_r.stl");
  add_ct_input_options(*surface, o->folder, &o->dataset);
  surface->add_option("--threshold", o->threshold, "HU: voxels at or above it are inside (bone: 150 to 400)")
      ->required();
  CLI::Option* seed = surface->add_option("--seed", o->seed,
                                          "X,Y,Z mm in the CT frame: keep the component around this point (or "
                                          "the nearest)")
                          ->delimiter(',')
                          ->expected(3);
  surface->add_option("--largest", o->largest, "Keep the N components enclosing the largest volumes")
      ->check(positive_number)
      ->excludes(seed);
  surface->add_option("--smooth", o->smooth, "Taubin smoothing iterations (lambda|mu pairs; default 0: none)");
  surface->add_option("--lambda", o->lambda, "Taubin lambda")->capture_default_str();
  surface->add_option("--mu", o->mu, "Taubin mu, below -lambda")->capture_default_str();
  surface->add_option("-o,--output", o->output, "Surface file: .stl .surf .wrl .wrl.gz .obj .ply")->required();
  surface->add_flag("--ascii", o->ascii, "ASCII STL / SURF / PLY instead of binary");
  surface->add_flag("--json", o->json,
                    "Machine-readable summary (keys: vertices, facets, components_found, components_kept, "
                    "area_mm2, volume_mm3, closed, manifold)");
  surface->callback([o, &globals, &run] { run = [o, &globals] { run_surface(globals, *o); }; });
}

}  // namespace vakhum::cli
