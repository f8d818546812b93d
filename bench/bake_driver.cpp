// One timed bake, for bench/bake_bench.py:
//
//   bake_driver TRIAL.pgd OUT FORMAT  MESH SEGMENT tx ty tz dx dy dz  [MESH SEGMENT ...]
//
// Each bone: a mesh file in its CT frame, the PGD segment that moves it, and
// theta_CT (deg) and d_CT (mm) of its Table 3 row; Eq. 9 is applied here
// (R_CT by Eq. 2), then bake_vertices does Eq. 4-5 at every frame. FORMAT:
// float32, float64 or vtk. Prints {"read_seconds":..,"bake_seconds":..,...}.
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/skeleton/bake.h"
#include "vakhum/surface/mesh_io.h"

int main(int argc, char** argv) {
  if (argc < 12 || (argc - 4) % 8 != 0) {
    std::fprintf(stderr, "usage: %s TRIAL OUT FORMAT (MESH SEGMENT tx ty tz dx dy dz)...\n", argv[0]);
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
    const auto read = std::chrono::steady_clock::now();
    const vakhum::BakeSummary summary =
        vakhum::bake_vertices(trial, bones, argv[2], vakhum::parse_bake_format(argv[3]));
    const auto stop = std::chrono::steady_clock::now();
    std::printf(
        "{\"read_seconds\": %.6f, \"bake_seconds\": %.6f, \"frames\": %zu, \"bones\": %zu, \"vertices\": %zu, "
        "\"triangles\": %zu, \"bytes\": %llu, \"mesh_bytes\": %zu}\n",
        std::chrono::duration<double>(read - start).count(), std::chrono::duration<double>(stop - read).count(),
        summary.frames, summary.bones, summary.vertices, summary.triangles,
        static_cast<unsigned long long>(summary.bytes), mesh_bytes);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bake_driver: %s\n", error.what());
    return 1;
  }
}
