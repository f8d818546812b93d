// The FE preview .glb: the boundary of separate hexahedra (6 quads each, 12
// triangles), each vertex in its element's colour: by E, the ends of the
// colour bar at the smallest and the largest E are matplotlib's viridis ends
// (#440154 and #fde725, from matplotlib's _cm_listed table), decoded from
// sRGB to linear as glTF's COLOR_0 is (IEC 61966-2-1); the legend's range is
// the E range of the mesh computed here.
#include "vakhum/fe/fe_preview.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_support/glb_reader.h"
#include "fe_test_meshes.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// The sRGB decoding of IEC 61966-2-1, for the expected colours.
double linear(double srgb_byte) {
  const double c = srgb_byte / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Five unit-free boxes 10 mm wide along x, 5 mm apart, materials 11..15 with E in no order.
FeMesh five_boxes() {
  FeMesh mesh;
  const double e[5] = {3200, 850.5, 17000, 9100, 12000};
  for (int b = 0; b < 5; ++b) {
    mesh.materials.push_back({11 + b, e[b], 0.3, {}, ""});
    test::add_box(mesh, 100 + b, {15.0 * b, 0, 0}, {15.0 * b + 10, 10, 20}, 11 + b);
  }
  return mesh;
}

// The box (0-4) a vertex in metres lies on.
int box_of(float x_metres) { return static_cast<int>(std::lround(x_metres * 1000.0 / 15.0 - 0.33)); }

TEST(FePreview, colours_by_e_run_from_the_maps_low_end_to_its_high_end_and_the_legend_is_the_e_range) {
  const FeMesh mesh = five_boxes();
  const test::Glb glb(fe_preview_glb(mesh));
  test::expect_valid_structure(glb);
  const nlohmann::json& attributes = glb.json["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<float> positions = glb.floats(attributes["POSITION"]);
  const std::vector<float> colours = glb.floats(attributes["COLOR_0"]);
  EXPECT_EQ(positions.size(), 3u * 8 * 5);  // each box's 8 nodes, one colour each
  EXPECT_EQ(glb.json["accessors"][glb.json["meshes"][0]["primitives"][0]["indices"].get<std::size_t>()]["count"],
            3 * 12 * 5);

  double low = 1e300, high = -1e300;
  std::size_t lowest = 0, highest = 0;
  for (std::size_t m = 0; m < mesh.materials.size(); ++m) {
    if (mesh.materials[m].youngs_modulus < low) low = mesh.materials[m].youngs_modulus, lowest = m;
    if (mesh.materials[m].youngs_modulus > high) high = mesh.materials[m].youngs_modulus, highest = m;
  }
  const double viridis_low[3] = {68, 1, 84}, viridis_high[3] = {253, 231, 37};
  std::size_t at_low = 0, at_high = 0;
  for (std::size_t i = 0; i < positions.size(); i += 3) {
    const auto box = static_cast<std::size_t>(box_of(positions[i]));
    const double* expected = box == lowest ? viridis_low : box == highest ? viridis_high : nullptr;
    if (expected == nullptr) continue;
    (box == lowest ? at_low : at_high) += 1;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(colours[i + k], linear(expected[k]), 1e-6) << "vertex " << i / 3;
  }
  EXPECT_EQ(at_low, 8u);
  EXPECT_EQ(at_high, 8u);

  const nlohmann::json& legend = glb.json["scenes"][0]["extras"]["vakhum_legend"];
  EXPECT_EQ(legend["quantity"], "E");
  EXPECT_EQ(legend["unit"], "MPa");
  EXPECT_EQ(legend["min"].get<double>(), low);
  EXPECT_EQ(legend["max"].get<double>(), high);
  EXPECT_EQ(legend["colormap"], "viridis");
  EXPECT_EQ(legend["stops"].front(), "#440154");
  EXPECT_EQ(legend["stops"].back(), "#fde725");
  EXPECT_EQ(glb.json["scenes"][0]["extras"]["vakhum_fe"]["boundary_faces"], 30);
}

TEST(FePreview, colours_by_material_are_one_swatch_per_material_ranked_by_e) {
  const FeMesh mesh = five_boxes();
  FePreviewOptions options;
  options.colouring = FeColouring::material;
  const test::Glb glb(fe_preview_glb(mesh, options));
  const nlohmann::json& legend = glb.json["scenes"][0]["extras"]["vakhum_legend"];
  EXPECT_EQ(legend["quantity"], "material");
  EXPECT_EQ(legend["colormap"], "tableau10");
  ASSERT_EQ(legend["materials"].size(), 5u);
  // By increasing E: 850.5 (material 12), 3200 (11), 9100 (14), 12000 (15), 17000 (13).
  const std::int64_t ranked[5] = {12, 11, 14, 15, 13};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(legend["materials"][i]["id"], ranked[i]);
  EXPECT_EQ(legend["materials"][0]["colour"], "#1f77b4");  // Tableau 10's first, blue
  const nlohmann::json& attributes = glb.json["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<float> positions = glb.floats(attributes["POSITION"]);
  const std::vector<float> colours = glb.floats(attributes["COLOR_0"]);
  for (std::size_t i = 0; i < positions.size(); i += 3) {
    if (box_of(positions[i]) != 1) continue;  // material 12, the softest
    EXPECT_NEAR(colours[i], linear(0x1f), 1e-6);
    EXPECT_NEAR(colours[i + 1], linear(0x77), 1e-6);
    EXPECT_NEAR(colours[i + 2], linear(0xb4), 1e-6);
  }
}

TEST(FePreview, e_without_materials_and_a_mesh_without_solids_are_refused) {
  FeMesh bare;
  test::add_box(bare, 1, {0, 0, 0}, {1, 1, 1}, 0);
  EXPECT_THROW(fe_preview_glb(bare), InputError);
  FePreviewOptions material;
  material.colouring = FeColouring::material;
  const test::Glb glb(fe_preview_glb(bare, material));  // one bone colour, no legend
  EXPECT_FALSE(glb.json["scenes"][0]["extras"].contains("vakhum_legend"));
  EXPECT_THROW(fe_preview_glb(test::surface_test_mesh(), material), InputError);
}

}  // namespace
}  // namespace vakhum
