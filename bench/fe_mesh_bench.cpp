// The hexahedral meshing table of bench/README.md: each surface given on
// the command line (default: the S6 femur, tibia, talus and patella of
// ../shared/reference, from the repository root) meshed at levels 1 to 6 (or those after --levels),
// one line per level: element size, elements, seconds, scaled Jacobian
// min / 1st percentile / mean, volume error against the surface, and the
// Hausdorff and RMS distances from the mesh boundary to the surface.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/fe/hex_mesh.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/surface/mesh_io.h"

int main(int argc, char** argv) {
  using namespace vakhum;
  std::vector<std::filesystem::path> paths;
  int first_level = 1, last_level = 6;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--levels" && a + 2 < argc) {
      first_level = std::atoi(argv[++a]);
      last_level = std::atoi(argv[++a]);
    } else {
      paths.emplace_back(arg);
    }
  }
  if (paths.empty()) {
    const std::filesystem::path s6 = "../shared/reference/bones/vakhum_s6";  // run from the repository root
    for (const char* bone : {"femur_r.stl", "tibia_r.stl", "talus_r.stl", "patella_r.stl"}) paths.push_back(s6 / bone);
  }
  std::printf("| bone | level | size mm | elements | s | SJ min | SJ p1 | SJ mean | inverted | volume error %% | Hausdorff/size | RMS mm |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& path : paths) {
    const TriMesh surface = read_mesh(path);
    for (int level = first_level; level <= last_level; ++level) {
      HexMeshOptions options;
      options.level = level;
      options.name = path.string();
      const auto start = std::chrono::steady_clock::now();
      const FeMesh mesh = hex_mesh(surface, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const FeQuality q = fe_quality(mesh, &surface);
      const double size = hex_mesh_element_size(q.surface->surface_volume, level);
      std::printf("| %s | %d | %.2f | %zu | %.2f | %.3f | %.3f | %.3f | %zu | %+.2f | %.2f | %.3f |\n",
                  path.stem().string().c_str(), level, size, mesh.elements.size(), seconds, q.scaled_jacobian_min,
                  q.scaled_jacobian_p1, q.scaled_jacobian_mean, q.inverted_elements, 100.0 * (q.surface->volume_ratio - 1.0),
                  q.surface->hausdorff / size, q.surface->rms);
      std::fflush(stdout);
    }
  }
  return 0;
}
