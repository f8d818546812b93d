// decimate on the real bone models of ../shared/reference (SOURCES.md
// there), to the medium and small facet counts of Table 2 (typed into
// tests/data/table2.tsv): each result has the Table 2 count, is closed,
// manifold and consistently oriented, keeps its components and its Euler
// characteristic, and stays within a bound of the full model fixed by the
// element size (symmetric Hausdorff distance, printed and recorded as test
// properties). Skipped when ../shared/reference is absent (a failure with
// CI=true).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../test_support/guide_data.h"
#include "../test_support/skip.h"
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
  const char* bone;  // the Table 2 row, as the guide prints it
  ModelResolution resolution;
};

const Case cases[] = {
    {"bones/vakhum_s6/femur_r.stl", "Femur", ModelResolution::medium},
    {"bones/vakhum_s6/femur_r.stl", "Femur", ModelResolution::small},
    {"bones/vakhum_s6/tibia_r.stl", "Tibia", ModelResolution::medium},
    {"bones/vakhum_s6/tibia_r.stl", "Tibia", ModelResolution::small},
    {"bones/vakhum_s6/patella_r.stl", "Patella", ModelResolution::medium},
    {"bones/vakhum_s6/patella_r.stl", "Patella", ModelResolution::small},
    {"bones/vakhum_s6/talus_r.stl", "Talus", ModelResolution::medium},
    {"bones/vakhum_s6/talus_r.stl", "Talus", ModelResolution::small},
    {"bones/tlem2/femur_r.stl", "Femur", ModelResolution::medium},  // 75486 facets, below 85000: copied
    {"bones/tlem2/femur_r.stl", "Femur", ModelResolution::small},
};

/// Table 2's facet count of `bone` at `resolution` (tests/data/table2.tsv).
std::size_t table2_facets(const char* bone, ModelResolution resolution) {
  const test::Table2Row row = test::table2_row(bone);
  return resolution == ModelResolution::medium ? row.medium : row.small;
}

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return area;
}

// The distance bound, from the element size alone (never from a measured
// distance). With N facets on the full model's area A, a facet is on average
// the equilateral triangle of side h = sqrt(4 A / (sqrt(3) N)). A surface of
// curvature radius rho approximated by elements of size h deviates from them
// by the sagitta of a chord h, rho - sqrt(rho^2 - h^2 / 4) ~ h^2 / (8 rho).
// These models were reconstructed from CT slices 1 mm apart at the joints
// (guide Table 1), so no feature they hold is sharper than rho = 1 mm; and a
// feature smaller than the elements is cut off, not pushed further out, so
// the deviation is at most h / 2 (the sagitta of a half circle of diameter
// h). Bound: min(h / 2, h^2 / (8 rho)), rho = 1 mm. For the S6 femur, medium
// (85000 facets, h = 1.24 mm) gives 0.19 mm, small (3000, h = 6.6 mm)
// 3.3 mm. A result that has the full model's facets is the model itself: 0.
double hausdorff_bound_mm(const TriMesh& full, std::size_t facets) {
  if (facets >= full.triangles.size()) return 1e-9;
  constexpr double rho = 1.0;  // mm
  const double h = std::sqrt(4.0 * surface_area(full) / (std::sqrt(3.0) * static_cast<double>(facets)));
  return std::min(h / 2.0, h * h / (8.0 * rho));
}

long euler_characteristic(const TriMesh& mesh) {
  return static_cast<long>(mesh.vertices.size()) - static_cast<long>(mesh_edges(mesh).edges.size()) +
         static_cast<long>(mesh.triangles.size());
}

class BoneDecimation : public testing::TestWithParam<Case> {};

TEST_P(BoneDecimation, a_bone_at_a_table_2_resolution_stays_closed_manifold_and_near_the_full_model) {
  const Case& c = GetParam();
  const std::filesystem::path path = reference_dir / c.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh full = read_stl(path);
  const std::size_t target = table2_facets(c.bone, c.resolution);
  ASSERT_GT(target, 0u) << c.bone << ": Table 2 gives no " << to_string(c.resolution) << " model";
  const std::string stem = std::filesystem::path(c.path).stem().string();  // "femur_r"
  EXPECT_EQ(model_resolution_facets(stem, c.resolution), target) << "the library's Table 2 row for " << stem;
  DecimateOptions options;
  options.target_facets = target;
  const DecimateResult result = decimate(full, options);
  const TriMesh& mesh = result.mesh;

  EXPECT_TRUE(result.target_reached);
  const std::size_t expected = std::min(target, full.triangles.size());
  EXPECT_LE(mesh.triangles.size(), expected);
  EXPECT_GE(mesh.triangles.size(), expected - expected / 100);  // within 1 % ("slight differences", Table 2)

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
  const double bound = hausdorff_bound_mm(full, expected);
  RecordProperty("facets", std::to_string(mesh.triangles.size()));
  RecordProperty("hausdorff_bound_mm", std::to_string(bound));
  RecordProperty("hausdorff_mm", std::to_string(d.hausdorff));
  RecordProperty("rms_mm", std::to_string(d.rms));
  RecordProperty("self_intersections", std::to_string(after.self_intersection_count));
  std::printf("  %s %s: %zu -> %zu facets, Hausdorff %.4f mm (bound %.4f), RMS %.4f mm, %zu self-intersecting pairs\n",
              c.path, std::string(to_string(c.resolution)).c_str(), full.triangles.size(), mesh.triangles.size(),
              d.hausdorff, bound, d.rms, after.self_intersection_count);
  EXPECT_LE(d.hausdorff, bound);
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
