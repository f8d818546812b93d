// Google Benchmark kernels of the DICOM series and zip writers (issue 9:
// the synthetic subject, two datasets x 3 sequences of 256 x 256 slices,
// is written on 2 cores in well under 10 s with everything else).
//
//   dicom_zip_write/T/L/P  600 slices of 256 x 256 (a CT-like volume: air,
//                          soft tissue, a bone ring, Gaussian noise of 15 HU)
//                          as 6 sequences of 100 slices, each a zip of its
//                          DICOM files built in memory, written to
//                          VAKHUM_BENCH_TMP (default: the system's temporary
//                          folder). T threads; L the deflate level (0: stored);
//                          P 1: the 6 zips in parallel (one thread each),
//                          P 0: one after another, each series' files built on T threads.
//   dicom_series_files/T   the DICOM bytes of the 600 slices alone
//
// CPU times are the whole process's (all threads): on a shared machine they
// say more than the wall times.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "vakhum/imaging/dicom_series_writer.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/zip_writer.h"

namespace {

constexpr std::size_t size = 256, slices = 600, sequences = 6;

const vakhum::Volume& ct_like_volume() {
  static const vakhum::Volume volume = [] {
    vakhum::Volume v;
    v.columns = v.rows = size;
    v.slices = slices;
    v.column_spacing = v.row_spacing = 1.6;
    v.origin = {-204, -204, -900};
    for (std::size_t k = 0; k < slices; ++k) {  // 1 mm, then 3 mm
      v.slice_offsets.push_back(k < 200 ? static_cast<double>(k) : 200.0 + 3.0 * static_cast<double>(k - 200));
    }
    v.voxels.resize(size * size * slices);
    std::mt19937 random(9);
    std::normal_distribution<double> noise(0.0, 15.0);
    for (std::size_t k = 0; k < slices; ++k) {
      for (std::size_t r = 0; r < size; ++r) {
        for (std::size_t c = 0; c < size; ++c) {
          const double x = (static_cast<double>(c) - 128.0) * 1.6, y = (static_cast<double>(r) - 128.0) * 1.6;
          const double rr = std::hypot(x - 40, y), body = std::hypot(x / 1.3, y);
          const double hu = rr < 12 ? 20 : rr < 18 ? 1600 : body < 150 ? 40 : -1000;
          v.voxels[c + size * (r + size * k)] = static_cast<std::int16_t>(std::lround(hu + noise(random)));
        }
      }
    }
    return v;
  }();
  return volume;
}

vakhum::DicomSeriesInfo sequence_info(std::size_t s) {
  vakhum::DicomSeriesInfo info;
  info.patient_name = "VAKHUM^synthetic";
  info.patient_id = "subject900";
  info.study_id = s < 3 ? "dataset1" : "dataset2";
  info.series_number = static_cast<int>(s % 3) + 1;
  info.series_description = "sequence" + std::to_string(s % 3 + 1);
  info.slice_thickness = 1.0;
  return info;
}

std::filesystem::path bench_folder() {
  const char* tmp = std::getenv("VAKHUM_BENCH_TMP");
  return tmp ? std::filesystem::path(tmp) : std::filesystem::temp_directory_path();
}

void write_sequence(std::size_t s, int level, std::size_t threads) {
  const std::size_t per = slices / sequences;
  std::vector<vakhum::ZipOutputMember> members;
  for (auto& [name, bytes] : vakhum::dicom_series_files(ct_like_volume(), sequence_info(s), s * per, per, threads)) {
    members.push_back(
        {std::move(name), std::move(bytes), level == 0 ? vakhum::ZipMethod::store : vakhum::ZipMethod::deflate});
  }
  vakhum::write_zip_archive(bench_folder() / ("vakhum_bench_sequence" + std::to_string(s) + ".zip"), members,
                            {.deflate_level = level == 0 ? 6 : level});
}

void dicom_zip_write(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(0));
  const int level = static_cast<int>(state.range(1));
  const bool parallel_zips = state.range(2) != 0;
  ct_like_volume();
  for (auto _ : state) {
    if (parallel_zips) {
      vakhum::parallel_for(sequences, threads, [&](std::size_t s, std::size_t) { write_sequence(s, level, 1); });
    } else {
      for (std::size_t s = 0; s < sequences; ++s) write_sequence(s, level, threads);
    }
  }
  std::uintmax_t bytes = 0;
  for (std::size_t s = 0; s < sequences; ++s) {
    const auto file = bench_folder() / ("vakhum_bench_sequence" + std::to_string(s) + ".zip");
    bytes += std::filesystem::file_size(file);
    std::filesystem::remove(file);
  }
  state.counters["zip_MiB"] = static_cast<double>(bytes) / (1 << 20);
}
BENCHMARK(dicom_zip_write)
    ->ArgsProduct({{1, 2}, {0, 1, 6}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()  // CPU: every thread's
    ->UseRealTime()
    ->Iterations(1);

void dicom_series_files(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(0));
  ct_like_volume();
  for (auto _ : state) {
    for (std::size_t s = 0; s < sequences; ++s) {
      const auto files = vakhum::dicom_series_files(ct_like_volume(), sequence_info(s), s * 100, 100, threads);
      benchmark::DoNotOptimize(files.data());
    }
  }
}
BENCHMARK(dicom_series_files)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
