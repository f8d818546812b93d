// One timed bake, for bench/bake_bench.py:
//
//   bake_driver [--fdatasync] TRIAL.pgd OUT FORMAT  MESH SEGMENT tx ty tz dx dy dz  [MESH SEGMENT ...]
//
// Each bone: a mesh file in its CT frame, the PGD segment that moves it, and
// theta_CT (deg) and d_CT (mm) of its Table 3 row; Eq. 9 is applied here
// (R_CT by Eq. 2), then bake_vertices does Eq. 4-5 at every frame. FORMAT:
// float32, float64, int16 or vtk. --fdatasync: the file is then fdatasync'ed,
// as `dd conv=fdatasync` does, and the time of that is "sync_seconds" (the
// disk comparison of bench/bake_bench.py). Prints {"read_seconds":..,
// "bake_seconds":..,"sync_seconds":..,...}, with the peak RSS of the reading
// ("read_peak_rss") and of the bake alone ("bake_peak_rss": the high-water
// mark is reset between the two through /proc/self/clear_refs), in bytes.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/skeleton/bake.h"
#include "vakhum/surface/mesh_io.h"

namespace {

// VmHWM of /proc/self/status, bytes (0 if unknown).
std::size_t peak_rss() {
  std::FILE* status = std::fopen("/proc/self/status", "r");
  if (status == nullptr) return 0;
  char line[256];
  std::size_t kb = 0;
  while (std::fgets(line, sizeof line, status) != nullptr) {
    if (std::sscanf(line, "VmHWM: %zu kB", &kb) == 1) break;
  }
  std::fclose(status);
  return kb * 1024;
}

// Resets VmHWM to the current RSS (proc(5), clear_refs "5").
void reset_peak_rss() {
  if (std::FILE* clear = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", clear);
    std::fclose(clear);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool sync = argc > 1 && std::string(argv[1]) == "--fdatasync";
  if (sync) {
    argv[1] = argv[0];
    ++argv;
    --argc;
  }
  if (argc < 12 || (argc - 4) % 8 != 0) {
    std::fprintf(stderr, "usage: %s [--fdatasync] TRIAL OUT FORMAT (MESH SEGMENT tx ty tz dx dy dz)...\n", argv[0]);
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const vakhum::Trial trial = vakhum::read_pgd(argv[1]);
    std::vector<vakhum::PosedBone> bones;
    std::size_t mesh_bytes = 0;
    for (int a = 4; a < argc; a += 8) {
      vakhum::PosedBone bone;
      const std::filesystem::path file = argv[a];
      bone.name = file.stem().string();
      bone.segment = argv[a + 1];
      bone.mesh = vakhum::read_mesh(file);
      const Eigen::Vector3d theta(std::stod(argv[a + 2]), std::stod(argv[a + 3]), std::stod(argv[a + 4]));
      const Eigen::Vector3d d(std::stod(argv[a + 5]), std::stod(argv[a + 6]), std::stod(argv[a + 7]));
      const Eigen::Matrix3d r = vakhum::rotation_matrix_from_vector(theta * (vakhum::pi / 180.0));  // Eq. 2
      for (Eigen::Vector3d& v : bone.mesh.vertices) {  // Eq. 9, left to right like the numpy peer
        const Eigen::Vector3d p = v;
        v = Eigen::Vector3d(r(0, 0) * p.x() + r(0, 1) * p.y() + r(0, 2) * p.z() + d.x(),
                            r(1, 0) * p.x() + r(1, 1) * p.y() + r(1, 2) * p.z() + d.y(),
                            r(2, 0) * p.x() + r(2, 1) * p.y() + r(2, 2) * p.z() + d.z());
      }
      mesh_bytes += 24 * bone.mesh.vertices.size() + 12 * bone.mesh.triangles.size();
      bones.push_back(std::move(bone));
    }
    const std::size_t read_peak = peak_rss();
    reset_peak_rss();
    const auto read = std::chrono::steady_clock::now();
    const vakhum::BakeSummary summary =
        vakhum::bake_vertices(trial, bones, argv[2], vakhum::parse_bake_format(argv[3]));
    const auto stop = std::chrono::steady_clock::now();
    if (sync) {
      const int fd = ::open(argv[2], O_RDONLY);
      if (fd < 0 || ::fdatasync(fd) != 0) throw std::runtime_error(std::string(argv[2]) + ": fdatasync failed");
      ::close(fd);
    }
    const auto synced = std::chrono::steady_clock::now();
    const std::size_t bake_peak = peak_rss();
    std::printf(
        "{\"read_seconds\": %.6f, \"bake_seconds\": %.6f, \"sync_seconds\": %.6f, \"frames\": %zu, \"bones\": %zu, "
        "\"vertices\": %zu, \"triangles\": %zu, \"bytes\": %llu, \"mesh_bytes\": %zu, \"read_peak_rss\": %zu, "
        "\"bake_peak_rss\": %zu}\n",
        std::chrono::duration<double>(read - start).count(), std::chrono::duration<double>(stop - read).count(),
        std::chrono::duration<double>(synced - stop).count(),
        summary.frames, summary.bones, summary.vertices, summary.triangles,
        static_cast<unsigned long long>(summary.bytes), mesh_bytes, read_peak, bake_peak);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bake_driver: %s\n", error.what());
    return 1;
  }
}
