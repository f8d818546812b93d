// Google Benchmark kernels of the PGD kinematics (bench/README.md).
//
// The trial is the text of a synthetic PGD file: the path in the
// environment variable VAKHUM_BENCH_PGD (bench/make_synthetic_pgd.py writes
// one), or, if it is not set, a 100,000-frame trial generated here.
//
//   parse_pgd            (a) parse_pgd on the in-memory text, bytes/s
//   from_chars_baseline  (b) the same text's numbers, tokenised and converted
//                            with std::from_chars in the simplest tight loop
//   segment_motions      (c) Eq. 5 for every frame of one segment
//   segment_motions_all7     the same for the 7 segments
//   rotation_matrix_from_vector (d) Eq. 2 on a ring of 4096 vectors
//   write_pose_table_csv / write_landmark_trajectories_csv: the CSV stages of
//   `vakhum pgd pose -o` and `vakhum pgd simulate` on a parsed trial (no parse).
//   write_pose_table_npy: the same poses into a .npy (pgd pose -o poses.npy).
//   append_fixed/6, /9   the CSV number formatter alone (6 and 9 decimals)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/pose_table.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"

namespace {

// Fallback when VAKHUM_BENCH_PGD is not set: same layout as
// make_synthetic_pgd.py (CAL records of the §6.1 landmarks, URP and DOF of
// the 7 segments), simpler motion.
std::string generate_trial(std::size_t frames) {
  std::string text;
  text.reserve(frames * 7 * 64 + 16384);
  char line[256];
  int k = 0;
  for (const auto segment : vakhum::segment_codes) {
    for (const auto& name : vakhum::guide_landmarks(segment, vakhum::SegmentLandmarks::all)) {
      ++k;
      std::snprintf(line, sizeof line, "!CAL%s -3 -2\n%.6f %.6f %.6f\n", name.c_str(), 10.0 * std::sin(k),
                    -200.0 + 7.0 * k, 30.0 * std::cos(k));
      text += line;
    }
  }
  int s = 0;
  for (const auto segment : vakhum::segment_codes) {
    ++s;
    const std::string code(segment);
    std::snprintf(line, sizeof line, "!URP%s -3 -2\n%.6f %.6f %.6f %.6f %.6f %.6f\n", code.c_str(), 1.0 * s,
                  -2.0 * s, 0.5 * s, 10.0 * s, 900.0 - 120.0 * s, 80.0 - 20.0 * s);
    text += line;
  }
  s = 0;
  for (const auto segment : vakhum::segment_codes) {
    ++s;
    const std::string code(segment);
    std::snprintf(line, sizeof line, "!DOF%s -3 -2;%zu; 0.010; 3.020\n", code.c_str(), frames);
    text += line;
    for (std::size_t n = 0; n < frames; ++n) {
      const double t = 0.01 * static_cast<double>(n);
      const double w = 2.0 * vakhum::pi * t / 1.1 + s;
      std::snprintf(line, sizeof line, " %.6f %.6f %.6f %.6f %.6f %.6f\n", 5.0 * std::sin(w), 3.0 * std::cos(w),
                    25.0 * std::sin(w + 0.3), 1500.0 * std::sin(2.0 * vakhum::pi * t / 20.0) + 30.0 * std::sin(w),
                    900.0 - 120.0 * s + 20.0 * std::cos(2.0 * w), 80.0 - 20.0 * s + 10.0 * std::sin(w));
      text += line;
    }
  }
  return text;
}

const std::string& trial_text() {
  static const std::string text = [] {
    if (const char* path = std::getenv("VAKHUM_BENCH_PGD"); path != nullptr && *path != '\0') {
      return vakhum::read_file(path);
    }
    return generate_trial(100000);
  }();
  return text;
}

const vakhum::Trial& trial() {
  static const vakhum::Trial parsed = vakhum::parse_pgd(trial_text(), "bench.pgd");
  return parsed;
}

std::filesystem::path scratch_dir() {
  const char* dir = std::getenv("VAKHUM_BENCH_TMP");
  return dir != nullptr && *dir != '\0' ? std::filesystem::path(dir) : std::filesystem::temp_directory_path();
}

// (a)
void parse_pgd(benchmark::State& state) {
  const std::string& text = trial_text();
  for (auto _ : state) {
    vakhum::Trial parsed = vakhum::parse_pgd(text, "bench.pgd");
    benchmark::DoNotOptimize(parsed.records.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(parse_pgd)->Unit(benchmark::kMillisecond);

// (b) The floor for (a): every numeric field of the data lines (header lines,
// a handful, are skipped) through std::from_chars, summed. Same bytes.
void from_chars_baseline(benchmark::State& state) {
  const std::string& text = trial_text();
  std::size_t numbers = 0;
  for (auto _ : state) {
    const char* p = text.data();
    const char* const end = p + text.size();
    double sum = 0.0;
    numbers = 0;
    while (p < end) {
      if (*p == '!') {  // record header: skip the line
        while (p < end && *p != '\n') ++p;
        continue;
      }
      if (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r') {
        ++p;
        continue;
      }
      double value;
      const auto [next, error] = std::from_chars(p, end, value);
      if (error != std::errc()) throw std::runtime_error("from_chars_baseline: not a number");
      sum += value;
      ++numbers;
      p = next;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
  state.counters["numbers"] = static_cast<double>(numbers);
}
BENCHMARK(from_chars_baseline)->Unit(benchmark::kMillisecond);

// (c)
void segment_motions(benchmark::State& state) {
  const vakhum::Trial& t = trial();
  const std::size_t frames = vakhum::find_dof(t, "RTH")->frame_count();
  for (auto _ : state) {
    auto motions = vakhum::segment_motions(t, "RTH");
    benchmark::DoNotOptimize(motions.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(frames));
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(segment_motions)->Unit(benchmark::kMillisecond);

void segment_motions_all7(benchmark::State& state) {
  const vakhum::Trial& t = trial();
  std::size_t frames = 0;
  for (const auto segment : vakhum::segment_codes) frames += vakhum::find_dof(t, segment)->frame_count();
  for (auto _ : state) {
    for (const auto segment : vakhum::segment_codes) {
      auto motions = vakhum::segment_motions(t, segment);
      benchmark::DoNotOptimize(motions.data());
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(frames));
}
BENCHMARK(segment_motions_all7)->Unit(benchmark::kMillisecond);

// (d)
void rotation_matrix_from_vector(benchmark::State& state) {
  std::vector<Eigen::Vector3d> vectors(4096);
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    const double x = static_cast<double>(i);
    vectors[i] = Eigen::Vector3d(0.3 * std::sin(0.1 * x), 0.2 * std::cos(0.07 * x), 0.5 * std::sin(0.03 * x + 1.0));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Matrix3d r = vakhum::rotation_matrix_from_vector(vectors[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(rotation_matrix_from_vector);

void write_pose_table_csv(benchmark::State& state) {
  const vakhum::Trial& t = trial();
  const std::vector<std::string> segments(vakhum::segment_codes.begin(), vakhum::segment_codes.end());
  const auto path = scratch_dir() / "vakhum_bench_pose.csv";
  for (auto _ : state) vakhum::write_pose_table_csv(t, segments, path);
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes));
}
BENCHMARK(write_pose_table_csv)->Unit(benchmark::kMillisecond);

void write_pose_table_npy(benchmark::State& state) {
  const vakhum::Trial& t = trial();
  const std::vector<std::string> segments(vakhum::segment_codes.begin(), vakhum::segment_codes.end());
  const auto path = scratch_dir() / "vakhum_bench_pose.npy";
  for (auto _ : state) vakhum::write_pose_table(t, segments, path, vakhum::PoseTableFormat::npy);
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes));
}
BENCHMARK(write_pose_table_npy)->Unit(benchmark::kMillisecond);

void write_landmark_trajectories_csv(benchmark::State& state) {
  const vakhum::Trial& t = trial();
  const auto path = scratch_dir() / "vakhum_bench_landmarks.csv";
  for (auto _ : state) {
    vakhum::write_landmark_trajectories_csv(t, vakhum::SegmentLandmarks::all, {}, path);
  }
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes));
}
BENCHMARK(write_landmark_trajectories_csv)->Unit(benchmark::kMillisecond);


std::array<double, 1024> format_values() {
  std::array<double, 1024> values{};
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1500.0 * std::sin(0.37 * static_cast<double>(i));
  return values;
}

void append_fixed(benchmark::State& state) {
  const auto values = format_values();
  const int decimals = static_cast<int>(state.range(0));
  std::string out;
  out.reserve(64 * 1024);
  for (auto _ : state) {
    out.clear();
    for (const double v : values) {
      vakhum::append_fixed(out, v, decimals);
      out += ',';
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(values.size()));
}
BENCHMARK(append_fixed)->Arg(6)->Arg(9);



}  // namespace

BENCHMARK_MAIN();
