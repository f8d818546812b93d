// The meshoptimizer peer of bench/decimate_bench.py: meshopt_simplify
// (meshoptimizer 0.18, Debian libmeshoptimizer-dev; its own quadric edge
// collapse) on an STL, as a user of that library would call it: weld the
// vertices (meshopt_generateVertexRemap), simplify to a target index count
// with a generous error bound, compact the vertices, write STL.
//
//   meshopt_decimate IN.stl OUT.stl FACETS [TARGET_ERROR]
// prints one JSON line: {"facets": ..., "seconds": ..., "result_error": ...}
// where seconds times the weld and the simplification, not the file I/O.
#include <meshoptimizer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "vakhum/surface/stl.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: meshopt_decimate IN.stl OUT.stl FACETS [TARGET_ERROR]\n");
    return 2;
  }
  try {
    const vakhum::TriMesh input = vakhum::read_stl(argv[1]);
    const std::size_t target_facets = std::stoul(argv[3]);
    const float target_error = argc > 4 ? std::stof(argv[4]) : 1.0f;  // relative to the extent: no limit

    // The triangle soup an STL holds, as float positions.
    std::vector<float> soup;
    soup.reserve(9 * input.triangles.size());
    for (const auto& t : input.triangles) {
      for (const std::uint32_t v : t) {
        for (int k = 0; k < 3; ++k) soup.push_back(static_cast<float>(input.vertices[v][k]));
      }
    }
    const std::size_t corners = 3 * input.triangles.size();

    const auto start = std::chrono::steady_clock::now();
    std::vector<unsigned int> remap(corners);
    const std::size_t vertex_count =
        meshopt_generateVertexRemap(remap.data(), nullptr, corners, soup.data(), corners, 3 * sizeof(float));
    std::vector<float> positions(3 * vertex_count);
    meshopt_remapVertexBuffer(positions.data(), soup.data(), corners, 3 * sizeof(float), remap.data());
    std::vector<unsigned int> indices(corners);
    meshopt_remapIndexBuffer(indices.data(), nullptr, corners, remap.data());
    std::vector<unsigned int> simplified(corners);
    float result_error = 0;
    const std::size_t index_count =
        meshopt_simplify(simplified.data(), indices.data(), corners, positions.data(), vertex_count, 3 * sizeof(float),
                         3 * target_facets, target_error, 0, &result_error);
    simplified.resize(index_count);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    vakhum::TriMesh output;
    std::vector<unsigned int> fetch(vertex_count);
    const std::size_t used = meshopt_optimizeVertexFetchRemap(fetch.data(), simplified.data(), index_count, vertex_count);
    output.vertices.resize(used);
    for (std::size_t v = 0; v < vertex_count; ++v) {
      if (fetch[v] == ~0u) continue;
      output.vertices[fetch[v]] = Eigen::Vector3d(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    }
    for (std::size_t i = 0; i < index_count; i += 3)
      output.triangles.push_back({fetch[simplified[i]], fetch[simplified[i + 1]], fetch[simplified[i + 2]]});
    vakhum::write_stl(output, argv[2]);
    std::printf("{\"facets\": %zu, \"seconds\": %.6f, \"result_error\": %.6g}\n", output.triangles.size(), seconds,
                static_cast<double>(result_error));
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "meshopt_decimate: %s\n", error.what());
    return 1;
  }
}
