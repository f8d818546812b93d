// Conformance of the STL reader on the third-party files of
// ../shared/reference (SOURCES.md there): facet counts, welded vertex counts,
// signed volumes from SOURCES.md, and counts, bounding box and triangle
// order from python3-meshio run on the same file. meshio welds like we do
// (exact positions, first occurrence first), so its triangles must equal
// ours index for index. Skipped when ../shared/reference is absent; the
// meshio part is skipped when meshio cannot be imported.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

using test::reference_dir;

struct Expected {
  const char* path;  // under reference_dir
  std::size_t vertices;
  std::size_t triangles;
  double signed_volume;  // SOURCES.md, 0 where it gives none
  bool meshio_reads_it;  // meshio misreads the HalfDonut files (SOURCES.md)
};

const Expected expected_files[] = {
    {"stl/binary_Cube.stl", 8, 12, 8, true},
    {"stl/binary_CubeInvalidUnicode.stl", 8, 12, 8, true},
    {"stl/binary_HalfDonut.stl", 144, 288, 2.343, false},
    {"stl/binary_rear_case.stl", 9404, 18808, 38229.9, true},
    {"stl/binary_StarWithEmptyHeader.stl", 36, 68, 1.417, true},
    {"stl/ascii_Cube.stl", 8, 12, 0, true},
    {"stl/ascii_HalfDonut.stl", 144, 288, 0, false},
    {"stl/ascii_Moon_Chinese.stl", 60, 116, 0, true},
    {"stl/ascii_Star.stl", 36, 68, 0, true},
    {"bones/tlem2/femur_r.stl", 37745, 75486, 456032, true},
    {"bones/tlem2/pelvis.stl", 3465, 6946, 525349, true},
    {"bones/tlem2/talus_r.stl", 281, 558, 32424.9, true},
    {"bones/vakhum_s6/femur_r.stl", 84083, 168162, 428665, true},
    {"bones/vakhum_s6/tibia_r.stl", 76080, 152152, 314439, true},
    {"bones/vakhum_s6/talus_r.stl", 12110, 24216, 33237.5, true},
    {"bones/vakhum_s6/patella_r.stl", 6376, 12748, 15147.6, true},
};

double signed_volume(const TriMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6.0;
}

// A checksum of the triangle list that depends on order and corner indices.
long long triangle_checksum(const TriMesh& mesh) {
  long long sum = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    sum += static_cast<long long>(i % 1000 + 1) * (3LL * t[0] + 5LL * t[1] + 7LL * t[2]);
  }
  return sum;
}

struct MeshioResult {
  std::size_t points = 0, triangles = 0;
  double box[6] = {};
  long long checksum = 0;
};

// meshio's reading of `path`: "points triangles xmin ymin zmin xmax ymax zmax checksum";
// nothing when meshio cannot be imported or cannot read the file.
std::optional<MeshioResult> run_meshio(const std::filesystem::path& path) {
  const std::string command = R"(/usr/bin/python3 -c "
import sys
try:
    import meshio, numpy as np
    m = meshio.read(sys.argv[1], file_format='stl')
except Exception:
    sys.exit(3)
t = np.concatenate([c.data for c in m.cells if c.type == 'triangle']).astype(np.int64)
w = (np.arange(len(t)) % 1000 + 1)
s = int((w * (3 * t[:, 0] + 5 * t[:, 1] + 7 * t[:, 2])).sum())
p = m.points.astype(np.float64)
print(len(p), len(t), *['%.17g' % v for v in (*p.min(0), *p.max(0))], s)
" ')" + path.string() + "' 2>/dev/null";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  pclose(pipe);
  std::istringstream fields(output);
  MeshioResult r;
  if (!(fields >> r.points >> r.triangles >> r.box[0] >> r.box[1] >> r.box[2] >> r.box[3] >> r.box[4] >> r.box[5] >>
        r.checksum)) {
    return std::nullopt;
  }
  return r;
}

class StlConformance : public ::testing::TestWithParam<Expected> {};

TEST_P(StlConformance, reads_the_counts_volume_and_box_other_readers_find) {
  const Expected& e = GetParam();
  const auto path = reference_dir / e.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh mesh = read_stl(path);
  EXPECT_EQ(mesh.triangles.size(), e.triangles);
  EXPECT_EQ(mesh.vertices.size(), e.vertices);
  if (e.signed_volume != 0) {
    EXPECT_NEAR(signed_volume(mesh), e.signed_volume, 5e-4 * e.signed_volume);  // SOURCES.md rounds to 4-6 digits
  }

  if (!e.meshio_reads_it) return;
  const std::optional<MeshioResult> meshio = run_meshio(path);
  if (!meshio) VAKHUM_SKIP_OR_FAIL("python3-meshio is not importable or could not read " << path);
  const MeshioResult& r = *meshio;
  EXPECT_EQ(mesh.vertices.size(), r.points);
  EXPECT_EQ(mesh.triangles.size(), r.triangles);
  EXPECT_EQ(triangle_checksum(mesh), r.checksum);  // same welding, same order
  Eigen::Vector3d low = mesh.vertices.front(), high = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  for (int k = 0; k < 3; ++k) {
    // meshio holds ASCII values as float32 (binary ones are float32 anyway).
    EXPECT_NEAR(low[k], r.box[k], 1e-6 * (1 + std::abs(low[k])));
    EXPECT_NEAR(high[k], r.box[3 + k], 1e-6 * (1 + std::abs(high[k])));
  }
}

INSTANTIATE_TEST_SUITE_P(Reference, StlConformance, ::testing::ValuesIn(expected_files), [](const auto& test) {
  std::string name = test.param.path;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

}  // namespace
}  // namespace vakhum
