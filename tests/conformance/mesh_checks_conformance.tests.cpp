// check_mesh on the real bone models of ../shared/reference (SOURCES.md
// there): every one is closed, manifold and consistently oriented, with the
// component count and the signed volume SOURCES.md gives (computed there
// from the source arrays). Skipped when ../shared/reference is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

using test::reference_dir;

struct Bone {
  const char* path;  // under reference_dir
  std::size_t triangles;
  std::size_t components;
  double signed_volume;  // mm^3, SOURCES.md (6 significant digits)
  std::size_t duplicates;  // facets repeating another's three vertices
};

const Bone reference_bones[] = {
    {"bones/vakhum_s6/femur_r.stl", 168162, 1, 428665, 0}, {"bones/vakhum_s6/tibia_r.stl", 152152, 2, 314439, 0},
    {"bones/vakhum_s6/talus_r.stl", 24216, 1, 33237.5, 0}, {"bones/vakhum_s6/patella_r.stl", 12748, 1, 15147.6, 0},
    {"bones/tlem2/femur_r.stl", 75486, 1, 456032, 0},
    // Two of the pelvis's six components are a pair of facets on the same
    // three vertices, back to back (facets 0-1 and 3482-3483): closed,
    // manifold, and of no volume.
    {"bones/tlem2/pelvis.stl", 6946, 6, 525349, 2},
    {"bones/tlem2/talus_r.stl", 558, 1, 32424.9, 0},
};

class BoneChecks : public testing::TestWithParam<Bone> {};

TEST_P(BoneChecks, a_bone_is_closed_manifold_oriented_with_the_components_and_volume_of_sources_md) {
  const Bone& bone = GetParam();
  const std::filesystem::path path = reference_dir / bone.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const MeshReport report = check_mesh(read_stl(path));
  EXPECT_EQ(report.triangle_count, bone.triangles);
  EXPECT_EQ(report.boundary_edge_count, 0u);
  EXPECT_TRUE(report.closed());
  EXPECT_TRUE(report.manifold());
  EXPECT_TRUE(report.consistently_oriented());
  EXPECT_EQ(report.degenerate_triangle_count, 0u);
  EXPECT_EQ(report.duplicate_triangle_count, bone.duplicates);
  EXPECT_EQ(report.component_count, bone.components);
  EXPECT_NEAR(report.signed_volume, bone.signed_volume, 1e-3 * bone.signed_volume);  // 0.1 %
}

INSTANTIATE_TEST_SUITE_P(ReferenceBones, BoneChecks, testing::ValuesIn(reference_bones), [](const auto& test) {
  std::string name = test.param.path;
  name = name.substr(name.find('/') + 1);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

TEST(BoneDistance, the_vakhum_femur_is_at_distance_zero_from_itself_and_a_translation_away_from_a_moved_copy) {
  const std::filesystem::path path = reference_dir / "bones/vakhum_s6/femur_r.stl";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh femur = read_stl(path);
  DistanceOptions options;
  options.samples = 200000;
  EXPECT_LT(surface_distance(femur, femur, options).hausdorff, 1e-9);
  TriMesh moved = femur;
  for (auto& v : moved.vertices) v.z() += 0.25;
  // Each point p of one has p + t on the other: no distance exceeds |t|,
  // and the ends of the bone, which face along z, are that far.
  const SurfaceDistance d = surface_distance(femur, moved, options);
  EXPECT_LE(d.hausdorff, 0.25 + 1e-9);
  EXPECT_GT(d.hausdorff, 0.24);
}

}  // namespace
}  // namespace vakhum
