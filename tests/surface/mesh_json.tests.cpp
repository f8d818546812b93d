#include "vakhum/surface/mesh_json.h"

#include <gtest/gtest.h>

#include "test_meshes.h"

namespace vakhum {
namespace {

TEST(MeshReportJson, a_box_of_2_by_3_by_4_mm_has_its_analytic_measures) {
  const TriMesh box = test::box({0, 0, 0}, {2, 3, 4});
  const nlohmann::json j = mesh_report_json(check_mesh(box), MeshCheckOptions{});
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["facets"], 12);
  EXPECT_DOUBLE_EQ(j["area_mm2"].get<double>(), 2 * (6 + 8 + 12));
  EXPECT_DOUBLE_EQ(j["volume_mm3"].get<double>(), 24.0);
  EXPECT_DOUBLE_EQ(j["signed_volume_mm3"].get<double>(), 24.0);
  EXPECT_EQ(j["normals"], "outward");
  EXPECT_EQ(j["bounding_box"]["max"], nlohmann::json({2.0, 3.0, 4.0}));
  EXPECT_EQ(j["watertight"], true);
  EXPECT_EQ(j["degenerate_ratio"], 1e-6);
  EXPECT_EQ(j.size(), 22u);  // the CLI adds "file"
}

TEST(MeshReportJson, an_open_box_has_undefined_normals_and_an_empty_mesh_no_box) {
  const nlohmann::json open = mesh_report_json(check_mesh(test::open_box()), MeshCheckOptions{});
  EXPECT_EQ(open["normals"], "undefined");
  EXPECT_EQ(open["boundary_edges"], 4);
  EXPECT_EQ(open["closed"], false);
  EXPECT_TRUE(mesh_report_json(check_mesh(TriMesh{}), MeshCheckOptions{})["bounding_box"].is_null());
}

TEST(SurfaceDistanceJson, names_both_directions_and_the_symmetric_figures) {
  SurfaceDistance d;
  d.a_to_b.max = 1.5;
  d.a_to_b.max_at = {1, 2, 3};
  d.b_to_a.sample_count = 7;
  d.hausdorff = 1.5;
  d.rms = 0.25;
  const nlohmann::json j = surface_distance_json(d);
  EXPECT_EQ(j["a_to_b"]["max_mm"], 1.5);
  EXPECT_EQ(j["a_to_b"]["max_at"], nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_EQ(j["b_to_a"]["samples"], 7);
  EXPECT_EQ(j["hausdorff_mm"], 1.5);
  EXPECT_EQ(j["rms_mm"], 0.25);
  EXPECT_EQ(j.size(), 5u);
}

}  // namespace
}  // namespace vakhum
