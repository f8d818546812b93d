// Google Benchmark kernels of the STL reader and writer
// (docs/surface-formats.md; the side-by-side run is bench/stl_bench.py).
//
//   read_binary_stl / read_ascii_stl    read_stl on a closed torus of 200,000
//                                       facets, bytes/s of the file
//   write_binary_stl / write_ascii_stl  write_stl of the same mesh
// The files go to $VAKHUM_BENCH_TMP, or the system's temporary directory.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "vakhum/surface/stl.h"

namespace {

std::filesystem::path scratch(const char* name) {
  const char* dir = std::getenv("VAKHUM_BENCH_TMP");
  return (dir != nullptr ? std::filesystem::path(dir) : std::filesystem::temp_directory_path()) / name;
}

// n x n quads on a torus, two triangles each, float32 corners.
const vakhum::TriMesh& torus() {
  static const vakhum::TriMesh mesh = [] {
    constexpr std::uint32_t n = 316;  // 2 n^2 = 199712 facets
    vakhum::TriMesh m;
    const double pi = std::acos(-1.0);
    for (std::uint32_t i = 0; i < n; ++i) {
      for (std::uint32_t j = 0; j < n; ++j) {
        const double u = 2 * pi * i / n, v = 2 * pi * j / n;
        m.vertices.emplace_back(static_cast<float>((60 + 17 * std::cos(v)) * std::cos(u)),
                                static_cast<float>((60 + 17 * std::cos(v)) * std::sin(u)),
                                static_cast<float>(17 * std::sin(v)));
      }
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::uint32_t a = i * n + j, b = (i + 1) % n * n + j, c = (i + 1) % n * n + (j + 1) % n,
                            d = i * n + (j + 1) % n;
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
    return m;
  }();
  return mesh;
}

void read_stl_kernel(benchmark::State& state, vakhum::StlEncoding encoding, const char* name) {
  const auto path = scratch(name);
  vakhum::write_stl(torus(), path, encoding);
  for (auto _ : state) benchmark::DoNotOptimize(vakhum::read_stl(path));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * std::filesystem::file_size(path)));
  std::filesystem::remove(path);
}

void write_stl_kernel(benchmark::State& state, vakhum::StlEncoding encoding, const char* name) {
  const auto path = scratch(name);
  for (auto _ : state) vakhum::write_stl(torus(), path, encoding);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * std::filesystem::file_size(path)));
  std::filesystem::remove(path);
}

void read_binary_stl(benchmark::State& state) { read_stl_kernel(state, vakhum::StlEncoding::binary, "bench_b.stl"); }
void read_ascii_stl(benchmark::State& state) { read_stl_kernel(state, vakhum::StlEncoding::ascii, "bench_a.stl"); }
void write_binary_stl(benchmark::State& state) { write_stl_kernel(state, vakhum::StlEncoding::binary, "bench_wb.stl"); }
void write_ascii_stl(benchmark::State& state) { write_stl_kernel(state, vakhum::StlEncoding::ascii, "bench_wa.stl"); }

BENCHMARK(read_binary_stl)->Unit(benchmark::kMillisecond);
BENCHMARK(read_ascii_stl)->Unit(benchmark::kMillisecond);
BENCHMARK(write_binary_stl)->Unit(benchmark::kMillisecond);
BENCHMARK(write_ascii_stl)->Unit(benchmark::kMillisecond);

}  // namespace
