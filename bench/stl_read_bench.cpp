// Times one STL read or write in-process, for bench/stl_bench.py:
//
//   stl_read_bench read FILE             -> {"seconds":..,"peak_rss_bytes":..,"mesh_bytes":..,...}
//   stl_read_bench read_mesh FILE        -> the same through read_mesh (mesh_io.h: format detection,
//                                           archive members), the call vakhum.read_mesh makes
//                                           (bench/python_mesh_bench.py)
//   stl_read_bench write IN OUT [ascii]  -> reads IN, times writing OUT
//
// mesh_bytes is the in-memory size of the mesh's payload: 24 bytes a vertex
// (3 doubles) and 12 a triangle (3 uint32), the yardstick of the peak-memory
// goal (peak RSS <= 2.5 mesh_bytes).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/stl.h"

// Peak resident memory of this process (VmHWM). Not getrusage's ru_maxrss:
// that one inherits the parent's peak across fork, which is the Python
// script's.
long peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kb = 0;
  while (status >> key) {
    if (key == "VmHWM:" && status >> kb) return kb * 1024;
  }
  return -1;
}

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[1], "write") == 0 && argc < 4)) {
    std::fprintf(stderr, "usage: %s read FILE | read_mesh FILE | write IN OUT [ascii]\n", argv[0]);
    return 2;
  }
  try {
    const bool write = std::strcmp(argv[1], "write") == 0;
    const auto start = std::chrono::steady_clock::now();
    const vakhum::TriMesh mesh =
        std::strcmp(argv[1], "read_mesh") == 0 ? vakhum::read_mesh(argv[2]) : vakhum::read_stl(argv[2]);
    auto stop = std::chrono::steady_clock::now();
    const long read_peak = peak_rss_bytes();
    double seconds = std::chrono::duration<double>(stop - start).count();
    if (write) {
      const bool ascii = argc > 4 && std::strcmp(argv[4], "ascii") == 0;
      const auto begin = std::chrono::steady_clock::now();
      vakhum::write_stl(mesh, argv[3], ascii ? vakhum::StlEncoding::ascii : vakhum::StlEncoding::binary);
      stop = std::chrono::steady_clock::now();
      seconds = std::chrono::duration<double>(stop - begin).count();
    }
    std::printf("{\"seconds\": %.6f, \"peak_rss_bytes\": %ld, \"mesh_bytes\": %zu, \"vertices\": %zu, \"triangles\": %zu}\n",
                seconds, read_peak, mesh.vertices.size() * 24 + mesh.triangles.size() * 12,
                mesh.vertices.size(), mesh.triangles.size());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
