// hex_mesh on the S6 right femur of ../shared/reference (SOURCES.md there;
// its enclosed volume, 428,665 mm^3, is the one mesh_checks_conformance
// asserts) at level 4, against issue 10 §1's goals: volume within 1 %,
// Hausdorff distance from the mesh boundary to the surface at most half an
// element, smallest scaled Jacobian at least 0.2, no inverted element. And
// the S6 tibia, whose staircase of cubes has saddle vertices at levels 2-4
// (elements that once started flat there and stayed inverted): every
// element valid, none below the quality floor.
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/fe/hex_mesh.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

using test::reference_dir;

TEST(FeMeshConformance, the_s6_femur_at_level_4_meets_the_volume_distance_and_shape_goals) {
  const std::filesystem::path path = reference_dir / "bones/vakhum_s6/femur_r.stl";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh femur = read_stl(path);
  HexMeshOptions options;
  options.level = 4;
  const FeMesh mesh = hex_mesh(femur, options);
  const FeQuality q = fe_quality(mesh, &femur);
  const double h = hex_mesh_element_size(428665.0, 4);
  ASSERT_TRUE(q.surface.has_value());
  EXPECT_NEAR(q.surface->surface_volume, 428665.0, 1.0);
  EXPECT_EQ(q.inverted_elements, 0u);
  EXPECT_NEAR(q.volume / 428665.0, 1.0, 0.01);
  EXPECT_LE(q.surface->hausdorff, 0.5 * h);
  EXPECT_GE(q.scaled_jacobian_min, 0.2);
  // Level 4 is about 1000 * 2.83^3 = 22,600 cubes of the solid, plus the layer.
  EXPECT_GT(mesh.elements.size(), 20000u);
  EXPECT_LT(mesh.elements.size(), 60000u);
}

TEST(FeMeshConformance, the_s6_tibia_at_levels_2_to_4_has_no_inverted_or_flat_element) {
  const std::filesystem::path path = reference_dir / "bones/vakhum_s6/tibia_r.stl";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh tibia = read_stl(path);
  for (int level = 2; level <= 4; ++level) {
    HexMeshOptions options;
    options.level = level;
    const FeQuality q = fe_quality(hex_mesh(tibia, options), &tibia);
    EXPECT_EQ(q.inverted_elements, 0u) << "level " << level;
    EXPECT_GE(q.scaled_jacobian_min, 0.2) << "level " << level;
    ASSERT_TRUE(q.surface.has_value());
    EXPECT_NEAR(q.volume / q.surface->surface_volume, 1.0, 0.01) << "level " << level;
  }
}

}  // namespace
}  // namespace vakhum
