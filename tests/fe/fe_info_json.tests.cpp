#include "vakhum/fe/fe_info_json.h"

#include <gtest/gtest.h>

#include "fe_test_meshes.h"

namespace vakhum {
namespace {

TEST(FeInfoJson, two_boxes_give_their_counts_box_and_volume) {
  FeMesh mesh;
  test::add_box(mesh, 1, {0, 0, 0}, {10, 10, 10}, 0);
  test::add_box(mesh, 2, {0, 0, 10}, {10, 10, 30}, 0);
  const nlohmann::json j = fe_info_json(mesh, fe_quality(mesh));
  EXPECT_EQ(j["nodes"], 16);
  EXPECT_EQ(j["elements"], 2);
  EXPECT_EQ(j["element_types"], nlohmann::json({{"hexa8", 2}}));
  EXPECT_EQ(j["materials"], 0);
  EXPECT_DOUBLE_EQ(j["volume"].get<double>(), 1000.0 + 2000.0);
  EXPECT_EQ(j["bounding_box"]["min"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["bounding_box"]["max"], nlohmann::json({10.0, 10.0, 30.0}));
  EXPECT_DOUBLE_EQ(j["quality"]["scaled_jacobian_min"].get<double>(), 1.0);  // cuboids
  EXPECT_EQ(j["quality"]["hexa8_elements"], 2);
  EXPECT_FALSE(j["quality"].contains("hausdorff"));  // no surface given
  EXPECT_TRUE(fe_info_json(FeMesh{}, fe_quality(FeMesh{}))["bounding_box"].is_null());
}

}  // namespace
}  // namespace vakhum
