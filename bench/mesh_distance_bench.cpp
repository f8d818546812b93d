// Google Benchmark kernels of the mesh checks and the surface distance
// (bench/README.md) on the VAKHUM S6 right femur, 168,162 facets: the path
// in the environment variable VAKHUM_BENCH_MESH, or
// ../shared/reference/bones/vakhum_s6/femur_r.stl next to the repository.
// Skipped when absent.
//
//   aabb_tree_build         AabbTree over all facets
//   aabb_closest_point      one closest-point query, at the vertices moved 1 mm out
//   check_mesh_femur        the whole report: edges, components, and the
//                           self-intersection search (tree, candidate pairs, exact tests)
//   surface_distance_femur  femur vs itself moved 0.5 mm, default options (all cores)
//   surface_distance_femur_far/0, /1, /2  femur vs itself moved 1200 mm along x, y or z
//                           (issue 14: within 2x of the overlapping case; the ratio
//                           far/overlap is what to compare, docs/threads.md)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/stl.h"

namespace {

using namespace vakhum;

const TriMesh* femur() {
  static const TriMesh mesh = [] {
    const char* env = std::getenv("VAKHUM_BENCH_MESH");
    const std::filesystem::path path =
        env ? std::filesystem::path(env)
            : std::filesystem::path(__FILE__).parent_path() / "../../shared/reference/bones/vakhum_s6/femur_r.stl";
    return std::filesystem::exists(path) ? read_stl(path) : TriMesh{};
  }();
  return mesh.triangles.empty() ? nullptr : &mesh;
}

void aabb_tree_build(benchmark::State& state) {
  const TriMesh* mesh = femur();
  if (!mesh) return state.SkipWithError("no femur STL");
  for (auto _ : state) benchmark::DoNotOptimize(AabbTree(mesh->vertices, mesh->triangles));
  state.counters["facets"] = static_cast<double>(mesh->triangles.size());
}
BENCHMARK(aabb_tree_build)->Unit(benchmark::kMillisecond);

void aabb_closest_point(benchmark::State& state) {
  const TriMesh* mesh = femur();
  if (!mesh) return state.SkipWithError("no femur STL");
  const AabbTree tree(mesh->vertices, mesh->triangles);
  const Eigen::Vector3d centre = tree.bounds().center();
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& v = mesh->vertices[i++ % mesh->vertices.size()];
    benchmark::DoNotOptimize(tree.closest_point(v + (v - centre).normalized()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(aabb_closest_point);

void check_mesh_femur(benchmark::State& state) {
  const TriMesh* mesh = femur();
  if (!mesh) return state.SkipWithError("no femur STL");
  for (auto _ : state) benchmark::DoNotOptimize(check_mesh(*mesh).self_intersection_count);
}
BENCHMARK(check_mesh_femur)->Unit(benchmark::kMillisecond);

void surface_distance_femur(benchmark::State& state) {
  const TriMesh* mesh = femur();
  if (!mesh) return state.SkipWithError("no femur STL");
  TriMesh moved = *mesh;
  for (auto& v : moved.vertices) v.x() += 0.5;
  std::size_t samples = 0;
  for (auto _ : state) {
    const SurfaceDistance d = surface_distance(*mesh, moved);
    samples = d.a_to_b.sample_count + d.b_to_a.sample_count;
    benchmark::DoNotOptimize(d.hausdorff);
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(surface_distance_femur)->Unit(benchmark::kMillisecond)->UseRealTime();

void surface_distance_femur_far(benchmark::State& state) {
  const TriMesh* mesh = femur();
  if (!mesh) return state.SkipWithError("no femur STL");
  TriMesh moved = *mesh;
  for (auto& v : moved.vertices) v[state.range(0)] += 1200.0;
  for (auto _ : state) benchmark::DoNotOptimize(surface_distance(*mesh, moved).hausdorff);
}
BENCHMARK(surface_distance_femur_far)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
