// vakhum mesh info | distance: the measures and defects of a bone surface
// model (check_mesh) and the distance between two (surface_distance).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/mesh_json.h"
#include "vakhum/surface/mesh_summary.h"

namespace vakhum::cli {
namespace {

const char* yes_no(bool value) { return value ? "yes" : "no"; }

// The lines of the measures that need no topology; `closed` is unknown (nullopt) with --quick.
void print_measures(const std::string& file, const MeshSummary& s, std::size_t unused_vertices,
                    std::optional<bool> closed) {
  std::printf("%s\n", file.c_str());
  std::printf("  %zu vertices, %zu facets", s.vertex_count, s.triangle_count);
  if (unused_vertices > 0) std::printf(" (%zu vertices used by no facet)", unused_vertices);
  std::printf("\n");
  if (!s.bounding_box.isEmpty()) {
    const Eigen::Vector3d lo = s.bounding_box.min();
    const Eigen::Vector3d hi = s.bounding_box.max();
    const Eigen::Vector3d size = s.bounding_box.sizes();
    std::printf("  bounding box     x %.3f .. %.3f, y %.3f .. %.3f, z %.3f .. %.3f mm\n", lo.x(), hi.x(), lo.y(),
                hi.y(), lo.z(), hi.z());
    std::printf("                   size %.3f x %.3f x %.3f mm\n", size.x(), size.y(), size.z());
  }
  std::printf("  area             %.3f mm^2\n", s.area);
  std::printf("  volume           %.3f mm^3", std::abs(s.signed_volume));
  if (!closed) {
    std::printf(" (signed %.3f; meaningful only if the surface is closed, which --quick does not check)\n",
                s.signed_volume);
  } else if (!*closed) {
    std::printf(" (the surface is not closed: no volume is enclosed, this number is not meaningful)\n");
  } else if (s.signed_volume >= 0.0) {
    std::printf(" (signed volume positive: normals point outward)\n");
  } else {
    std::printf(" (signed volume negative: normals point inward, the facets are wound inside out)\n");
  }
}

void print_quick_info(const std::string& file, bool json) {
  const MeshSummary s = mesh_summary(read_mesh(file));
  if (json) {
    nlohmann::json out = mesh_summary_json(s);
    out["file"] = file;
    std::cout << out.dump(2) << '\n';
    return;
  }
  print_measures(file, s, 0, std::nullopt);
}

void print_info(const std::string& file, const MeshCheckOptions& options, bool json) {
  const MeshReport r = check_mesh(read_mesh(file), options);
  if (json) {
    nlohmann::json out = mesh_report_json(r, options);
    out["file"] = file;
    std::cout << out.dump(2) << '\n';
    return;
  }
  print_measures(file, MeshSummary{r.vertex_count, r.triangle_count, r.bounding_box, r.area, r.signed_volume},
                 r.unused_vertex_count, r.closed());
  std::printf("  components       %zu (connected through shared vertices)\n", r.component_count);
  std::printf("  closed           %s: %zu boundary edges (edges of one facet only)\n", yes_no(r.closed()),
              r.boundary_edge_count);
  std::printf("  manifold         %s: %zu edges shared by more than two facets, %zu vertices where\n"
              "                   separate sheets touch\n",
              yes_no(r.manifold()), r.non_manifold_edge_count, r.non_manifold_vertex_count);
  std::printf("  oriented         %s: %zu edges traversed the same way by both their facets\n",
              yes_no(r.consistently_oriented()), r.misoriented_edge_count);
  std::printf("  degenerate       %zu facets (a repeated corner, or height below %g of the longest edge)\n",
              r.degenerate_triangle_count, options.degenerate_ratio);
  std::printf("  duplicates       %zu facets with the same three corners as another\n", r.duplicate_triangle_count);
  if (r.self_intersections_capped) {
    std::printf("  self-intersect   at least %zu pairs of facets (search stopped there; --max-intersections)\n",
                r.self_intersection_count);
  } else {
    std::printf("  self-intersect   %zu pairs of facets that cross or touch without being neighbours\n",
                r.self_intersection_count);
  }
  std::printf("  verdict          %s\n", r.watertight() ? "a valid closed surface: it bounds a solid"
                                                        : "defects listed above: not a valid solid boundary");
}

std::string sample_word(const OneSidedDistance& d) { return std::to_string(d.sample_count) + " samples"; }

void print_distance(const std::string& file_a, const std::string& file_b, const DistanceOptions& options,
                    bool json) {
  const TriMesh a = read_mesh(file_a);
  const TriMesh b = read_mesh(file_b);
  const SurfaceDistance d = surface_distance(a, b, options);
  if (json) {
    nlohmann::json out = surface_distance_json(d);
    out["a"] = file_a;
    out["b"] = file_b;
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::printf("distance between the surfaces (mm)\n  A %s\n  B %s\n", file_a.c_str(), file_b.c_str());
  std::printf("  %-10s %12s %12s %12s   %s\n", "", "max", "mean", "RMS", "samples");
  std::printf("  %-10s %12.6f %12.6f %12.6f   %s\n", "A to B", d.a_to_b.max, d.a_to_b.mean, d.a_to_b.rms,
              sample_word(d.a_to_b).c_str());
  std::printf("  %-10s %12.6f %12.6f %12.6f   %s\n", "B to A", d.b_to_a.max, d.b_to_a.mean, d.b_to_a.rms,
              sample_word(d.b_to_a).c_str());
  std::printf("  %-10s %12.6f %12.6f %12.6f   (max: Hausdorff distance)\n", "symmetric", d.hausdorff, d.mean,
              d.rms);
  std::printf("  farthest point of A from B: %.3f %.3f %.3f\n", d.a_to_b.max_at.x(), d.a_to_b.max_at.y(),
              d.a_to_b.max_at.z());
  std::printf("  farthest point of B from A: %.3f %.3f %.3f\n", d.b_to_a.max_at.x(), d.b_to_a.max_at.y(),
              d.b_to_a.max_at.z());
  std::printf("  mean and RMS are area-weighted over the samples of each surface; see `vakhum mesh distance --help`\n");
}

}  // namespace

void add_mesh_info_command(CLI::App& mesh, const Globals& globals, Action& run) {
  struct Options {
    std::string file;
    bool json = false;
    bool quick = false;
    MeshCheckOptions check;
  };
  auto o = std::make_shared<Options>();
  CLI::App* info = mesh.add_subcommand(
      "info",
      "Measures and checks a bone surface model: vertex and facet counts, bounding box, area, enclosed\n"
      "volume (divergence theorem; its sign tells whether the normals point outward), connected components,\n"
      "and the defects that stop it from bounding a solid: boundary edges (holes), non-manifold edges and\n"
      "vertices, degenerate and duplicate facets, flipped facets (an edge traversed the same way by both of\n"
      "its facets), and self-intersections (pairs of facets that are not neighbours and meet).\n"
      "With --quick: the counts, bounding box, area and volume only (no topology, no defect search).\n"
      "Examples: vakhum mesh info femur_r.stl --json\n"
      "          vakhum mesh info femur_r.stl --quick");
  info->add_option("file", o->file, "Surface file: STL, SURF, VRML (.wrl, .wrl.gz), OBJ, PLY")
      ->required()
      ->check(existing_input_file);
  info->add_flag("--json", o->json, "Machine-readable output (keys: vertices, facets, volume_mm3, closed, ...)");
  CLI::Option* quick = info->add_flag(
      "--quick", o->quick,
      "Read and weld only: vertex and facet counts, bounding box, area, signed volume (JSON keys: vertices, "
      "facets, bounding_box, area_mm2, volume_mm3, signed_volume_mm3); no topology or self-intersection checks");
  info->add_option("--max-intersections", o->check.max_self_intersections,
                   "Stop the self-intersection search after this many pairs and report \"at least N\"; 0: no limit")
      ->capture_default_str()
      ->excludes(quick);
  info->add_option("--degenerate-ratio", o->check.degenerate_ratio,
                   "A facet whose height is below this fraction of its longest edge is degenerate")
      ->capture_default_str()
      ->check(non_negative_number)
      ->excludes(quick);
  (void)globals;
  info->callback([o, &run] {
    run = [o] { o->quick ? print_quick_info(o->file, o->json) : print_info(o->file, o->check, o->json); };
  });
}

void add_mesh_distance_command(CLI::App& mesh, const Globals& globals, Action& run) {
  struct Options {
    std::string a, b;
    bool json = false;
    DistanceOptions distance;
  };
  auto o = std::make_shared<Options>();
  CLI::App* distance = mesh.add_subcommand(
      "distance",
      "Distance between two surfaces in mm, each way and symmetric, as Metro (Cignoni et al. 1998) measures\n"
      "it: points sampled over each surface in proportion to area (the centroids of a regular subdivision of\n"
      "each facet, at least one per facet, plus the vertices), and the exact distance from each to the\n"
      "closest point of the other surface.\n"
      "  max: the largest distance (one-sided Hausdorff; symmetric: the Hausdorff distance)\n"
      "  mean: sum(w d) / sum(w), w the area each sample stands for (vertices: 0)\n"
      "  RMS: sqrt(sum(w d^2) / sum(w)); symmetric mean and RMS pool both surfaces by area.\n"
      "Example: vakhum mesh distance femur_r.stl femur_r_decimated.stl --json");
  distance->add_option("a", o->a, "First surface file")->required()->check(existing_input_file);
  distance->add_option("b", o->b, "Second surface file")->required()->check(existing_input_file);
  distance->add_flag("--json", o->json, "Machine-readable output (keys: a_to_b, b_to_a, hausdorff_mm, mean_mm, rms_mm)");
  CLI::Option* samples = distance->add_option("--samples", o->distance.samples,
                                              "Area samples per surface, about (each facet gets at least one)")
                             ->capture_default_str()
                             ->check(positive_number);
  distance->add_option("--spacing", o->distance.spacing, "Instead of --samples: one sample per MM^2 of area")
      ->check(positive_number)
      ->excludes(samples);
  distance->callback([o, &globals, &run] {
    run = [o, &globals] {
      DistanceOptions options = o->distance;
      options.progress = progress_reporter(globals, "mesh distance");
      print_distance(o->a, o->b, options, o->json);
    };
  });
}

}  // namespace vakhum::cli
