// Google Benchmark kernels of the CT datasets (guide chapter II), run by
// bench/ct_bench.py on the series it generates. The series folder is the
// environment variable VAKHUM_CT_BENCH_DIR; without it the kernels skip.
//
//   ct_load/THREADS     folder -> Volume: scan the headers, group, sort, stack,
//                       decode (scan_dicom + group_ct_datasets + load_volume)
//   ct_frontal_reslice  one frontal slice through the middle at the in-plane
//                       pixel size, trilinear (the volume loaded once)
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/volume_stacking.h"

namespace {

const char* bench_dir() { return std::getenv("VAKHUM_CT_BENCH_DIR"); }

vakhum::Volume load(std::size_t threads) {
  auto datasets = vakhum::group_ct_datasets(vakhum::scan_dicom(bench_dir(), threads).slices);
  std::vector<std::string> problems;
  return vakhum::load_volume(datasets.at(0), problems, threads);
}

void ct_load(benchmark::State& state) {
  if (bench_dir() == nullptr) {
    state.SkipWithError("VAKHUM_CT_BENCH_DIR is not set (bench/ct_bench.py sets it)");
    return;
  }
  const auto threads = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    const vakhum::Volume volume = load(threads);
    benchmark::DoNotOptimize(volume.voxels.data());
  }
}
BENCHMARK(ct_load)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void ct_frontal_reslice(benchmark::State& state) {
  if (bench_dir() == nullptr) {
    state.SkipWithError("VAKHUM_CT_BENCH_DIR is not set (bench/ct_bench.py sets it)");
    return;
  }
  const vakhum::Volume volume = load(0);
  const auto plane = vakhum::standard_plane(volume, vakhum::PlaneKind::frontal,
                                            vakhum::centre_coordinate(volume, vakhum::PlaneKind::frontal));
  for (auto _ : state) {
    const vakhum::SliceImage image = vakhum::reslice(volume, plane, {volume.column_spacing});
    benchmark::DoNotOptimize(image.hu.data());
    state.counters["width"] = static_cast<double>(image.width);
    state.counters["height"] = static_cast<double>(image.height);
  }
}
BENCHMARK(ct_frontal_reslice)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
