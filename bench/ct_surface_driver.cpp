// Times isosurface() in-process, for bench/ct_surface_bench.py:
//
//   ct_surface_driver VOLUME.nrrd THRESHOLD [REPEAT [THREADS]]
//     -> {"seconds":..,"all_seconds":[..],"vertices":..,"facets":..,"area_mm2":..,"volume_mm3":..,
//         "closed":..,"manifold":..}
//
// The clock covers isosurface() only (volume in memory -> TriMesh), as the
// script's clock covers vtkFlyingEdges3D::Update() only; the best of REPEAT.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "vakhum/imaging/isosurface.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/surface/mesh_checks.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s VOLUME.nrrd THRESHOLD [REPEAT [THREADS]]\n", argv[0]);
    return 2;
  }
  try {
    const vakhum::Volume volume = vakhum::read_nrrd(argv[1]);
    const double threshold = std::stod(argv[2]);
    const int repeat = std::max(1, argc > 3 ? std::stoi(argv[3]) : 5);
    const std::size_t threads = argc > 4 ? std::stoul(argv[4]) : 0;
    std::vector<double> times;
    vakhum::TriMesh mesh;
    for (int r = 0; r < repeat; ++r) {
      mesh = vakhum::TriMesh();
      const auto start = std::chrono::steady_clock::now();
      mesh = vakhum::isosurface(volume, threshold, {.threads = threads});
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    const vakhum::MeshReport report = vakhum::check_mesh(mesh, {.max_self_intersections = 1});
    std::string all;
    for (double t : times) {
      if (!all.empty()) all += ',';  // (not "," + to_string: g++ 12 warns -Wrestrict on it, wrongly)
      all += std::to_string(t);
    }
    std::printf("{\"seconds\":%.6f,\"all_seconds\":[%s],\"vertices\":%zu,\"facets\":%zu,\"area_mm2\":%.6f,"
                "\"volume_mm3\":%.6f,\"closed\":%s,\"manifold\":%s}\n",
                *std::min_element(times.begin(), times.end()), all.c_str(), report.vertex_count,
                report.triangle_count, report.area, report.signed_volume, report.closed() ? "true" : "false",
                report.manifold() ? "true" : "false");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ct_surface_driver: %s\n", e.what());
    return 1;
  }
  return 0;
}
