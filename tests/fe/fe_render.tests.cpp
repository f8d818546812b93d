#include "vakhum/fe/fe_render.h"

#include <gtest/gtest.h>

#include "fe_test_meshes.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::add_box;

// Two materials: E 1000 (first swatch, Tableau blue) and E 5000 (second, orange).
FeMesh two_materials() {
  FeMesh mesh;
  mesh.materials = {{1, 5000, 0.3, {}, ""}, {2, 1000, 0.3, {}, ""}};
  return mesh;
}

constexpr Rgb blue = {31, 119, 180}, orange = {255, 127, 14};

// The colour at a fraction (fx, fy) of the picture's drawing area (the
// picture without the title band and the key), for front views where
// every face is lit fully.
Rgb at(const RgbImage& image, double fx, double fy) {
  const double left = 24, top = 70 + 24, right = static_cast<double>(image.width) - 190 - 24,
               bottom = static_cast<double>(image.height) - 24;
  return image.at(static_cast<std::size_t>(left + fx * (right - left)),
                  static_cast<std::size_t>(top + fy * (bottom - top)));
}

TEST(FeRender, the_front_view_has_cranial_up_and_the_patients_left_on_the_right) {
  FeMesh mesh = two_materials();
  add_box(mesh, 1, {0, 0, 0}, {10, 10, 10}, 2);    // low, E 1000: blue
  add_box(mesh, 2, {10, 0, 10}, {20, 10, 20}, 1);  // high and to the left (+x), E 5000: orange
  const RgbImage image = render_fe_mesh(mesh, {});
  // The 20 x 20 mm extent fills the drawing area's height, centred: each box
  // a quadrant, the orange one top right.
  EXPECT_EQ(at(image, 0.65, 0.3), orange);
  EXPECT_EQ(at(image, 0.35, 0.7), blue);
  EXPECT_EQ(at(image, 0.35, 0.3), (Rgb{255, 255, 255}));  // empty top left
  EXPECT_EQ(at(image, 0.65, 0.7), (Rgb{255, 255, 255}));  // empty bottom right
}

TEST(FeRender, a_face_behind_another_is_hidden) {
  FeMesh mesh = two_materials();
  add_box(mesh, 1, {0, 0, 0}, {10, 10, 10}, 1);     // in front (anterior, smaller y): orange
  add_box(mesh, 2, {2, 20, 2}, {8, 30, 8}, 2);      // behind it, smaller: blue must not show
  const RgbImage image = render_fe_mesh(mesh, {});
  std::size_t blue_pixels = 0, orange_pixels = 0;
  for (std::size_t y = 0; y < image.height; ++y) {
    for (std::size_t x = 0; x < image.width - 190; ++x) {
      blue_pixels += image.at(x, y) == blue;
      orange_pixels += image.at(x, y) == orange;
    }
  }
  EXPECT_EQ(blue_pixels, 0u);
  EXPECT_GT(orange_pixels, 10000u);
  // Seen from the back, the small blue box is in front.
  FeRenderOptions back;
  back.view = FeView::back;
  const RgbImage from_back = render_fe_mesh(mesh, back);
  EXPECT_EQ(at(from_back, 0.5, 0.5), blue);
}

TEST(FeRender, element_edges_are_drawn_darker_than_their_faces) {
  FeMesh mesh = two_materials();
  add_box(mesh, 1, {0, 0, 0}, {10, 10, 10}, 1);
  add_box(mesh, 2, {0, 0, 10}, {10, 10, 20}, 1);  // the shared face's edge crosses the middle
  const RgbImage image = render_fe_mesh(mesh, {});
  // Down the middle column: orange above and below, a dark line between.
  const std::size_t x = (24 + image.width - 190 - 24) / 2;
  const std::size_t middle = (70 + 24 + image.height - 24) / 2;
  EXPECT_EQ(image.at(x, middle - 40), orange);
  EXPECT_EQ(image.at(x, middle + 40), orange);
  int darkest = 255 * 3;
  for (std::size_t y = middle - 3; y <= middle + 3; ++y) {
    const Rgb c = image.at(x, y);
    darkest = std::min(darkest, c[0] + c[1] + c[2]);
  }
  EXPECT_LT(darkest, (255 + 127 + 14) / 2);
}

TEST(FeRender, colouring_by_e_needs_materials_and_a_mesh_needs_solids) {
  FeMesh bare;
  add_box(bare, 1, {0, 0, 0}, {1, 1, 1}, 0);
  FeRenderOptions by_e;
  by_e.colouring = FeColouring::modulus;
  EXPECT_THROW(render_fe_mesh(bare, by_e), InputError);
  EXPECT_NO_THROW(render_fe_mesh(bare, {}));  // one bone colour
  FeMesh no_solid;
  no_solid.node_ids = {1, 2, 3};
  no_solid.nodes = {Eigen::Vector3d(0, 0, 0), {1, 0, 0}, {0, 1, 0}};
  no_solid.elements.push_back({1, ElementType::tri3, {0, 1, 2}, 0, 0});
  EXPECT_THROW(render_fe_mesh(no_solid, {}), InputError);
}

TEST(FeRender, names_of_views_and_colourings) {
  EXPECT_EQ(fe_view_from_name("side"), FeView::right);
  EXPECT_EQ(fe_view_from_name("iso"), FeView::iso);
  EXPECT_FALSE(fe_view_from_name("sideways"));
  EXPECT_EQ(fe_colouring_from_name("E"), FeColouring::modulus);
  EXPECT_FALSE(fe_colouring_from_name("e"));
}

}  // namespace
}  // namespace vakhum
