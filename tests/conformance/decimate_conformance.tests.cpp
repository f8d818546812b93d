// decimate on the real bone models of ../shared/reference (SOURCES.md
// there), to the medium and small facet counts of Table 2: each result is
// closed, manifold and consistently oriented, keeps its components and its
// Euler characteristic, and stays within a bound of the full model
// (symmetric Hausdorff distance, printed and recorded as test properties).
// Skipped when ../shared/reference is absent.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>

#include "vakhum/surface/decimate.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/mesh_topology.h"
#include "vakhum/surface/model_resolution.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

const std::filesystem::path reference_dir = VAKHUM_REFERENCE_DIR;

struct Case {
  const char* path;  // under reference_dir
  const char* bone;  // Table 2 name
  ModelResolution resolution;
  double hausdorff_bound;  // mm
};

// Bounds: 2 to 5 times the Hausdorff distance measured (mm, printed by the
// test): femur 0.035 / 1.09, tibia 0.059 / 1.20, patella 0.046 / 0.24,
// talus 0.054 / 0.27, TLEM 2 femur - / 0.56 (medium / small).
const Case cases[] = {
    {"bones/vakhum_s6/femur_r.stl", "femur", ModelResolution::medium, 0.15},
    {"bones/vakhum_s6/femur_r.stl", "femur", ModelResolution::small, 2.5},
    {"bones/vakhum_s6/tibia_r.stl", "tibia", ModelResolution::medium, 0.25},
    {"bones/vakhum_s6/tibia_r.stl", "tibia", ModelResolution::small, 2.5},
    {"bones/vakhum_s6/patella_r.stl", "patella", ModelResolution::medium, 0.15},
    {"bones/vakhum_s6/patella_r.stl", "patella", ModelResolution::small, 0.75},
    {"bones/vakhum_s6/talus_r.stl", "talus", ModelResolution::medium, 0.15},
    {"bones/vakhum_s6/talus_r.stl", "talus", ModelResolution::small, 0.75},
    {"bones/tlem2/femur_r.stl", "femur", ModelResolution::medium, 1e-9},  // 75486 facets, below 85000: copied
    {"bones/tlem2/femur_r.stl", "femur", ModelResolution::small, 1.5},
};

long euler_characteristic(const TriMesh& mesh) {
  return static_cast<long>(mesh.vertices.size()) - static_cast<long>(mesh_edges(mesh).edges.size()) +
         static_cast<long>(mesh.triangles.size());
}

class BoneDecimation : public testing::TestWithParam<Case> {};

TEST_P(BoneDecimation, a_bone_at_a_table_2_resolution_stays_closed_manifold_and_near_the_full_model) {
  const Case& c = GetParam();
  const std::filesystem::path path = reference_dir / c.path;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const TriMesh full = read_stl(path);
  const std::size_t target = model_resolution_facets(c.bone, c.resolution);
  DecimateOptions options;
  options.target_facets = target;
  const DecimateResult result = decimate(full, options);
  const TriMesh& mesh = result.mesh;

  EXPECT_TRUE(result.target_reached);
  const std::size_t expected = std::min(target, full.triangles.size());
  EXPECT_LE(mesh.triangles.size(), expected);
  EXPECT_GE(mesh.triangles.size(), expected - expected / 100);  // within 1 %

  const MeshReport before = check_mesh(full);
  const MeshReport after = check_mesh(mesh);
  EXPECT_TRUE(after.closed()) << after.boundary_edge_count << " boundary edges";
  EXPECT_TRUE(after.manifold());
  EXPECT_TRUE(after.consistently_oriented()) << after.misoriented_edge_count << " misoriented edges";
  EXPECT_EQ(after.degenerate_triangle_count, 0u);
  EXPECT_EQ(after.duplicate_triangle_count, 0u);
  EXPECT_EQ(after.component_count, before.component_count);
  EXPECT_EQ(euler_characteristic(mesh), euler_characteristic(full));
  EXPECT_NEAR(after.signed_volume, before.signed_volume, 0.02 * before.signed_volume);

  DistanceOptions distance_options;
  distance_options.samples = 200000;
  const SurfaceDistance d = surface_distance(full, mesh, distance_options);
  RecordProperty("facets", std::to_string(mesh.triangles.size()));
  RecordProperty("hausdorff_mm", std::to_string(d.hausdorff));
  RecordProperty("rms_mm", std::to_string(d.rms));
  RecordProperty("self_intersections", std::to_string(after.self_intersection_count));
  std::printf("  %s %s: %zu -> %zu facets, Hausdorff %.4f mm, RMS %.4f mm, %zu self-intersecting pairs\n", c.path,
              std::string(to_string(c.resolution)).c_str(), full.triangles.size(), mesh.triangles.size(), d.hausdorff,
              d.rms, after.self_intersection_count);
  EXPECT_LE(d.hausdorff, c.hausdorff_bound);
}

INSTANTIATE_TEST_SUITE_P(ReferenceBones, BoneDecimation, testing::ValuesIn(cases), [](const auto& test) {
  std::string name = std::string(test.param.path) + "_" + std::string(to_string(test.param.resolution));
  name = name.substr(name.find('/') + 1);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

}  // namespace
}  // namespace vakhum
