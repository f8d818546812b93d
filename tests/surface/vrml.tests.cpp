#include "vakhum/surface/vrml.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <Eigen/Geometry>
#include <cmath>

#include "../../src/surface/vrml_lexer.h"  // load_vrml_text's size limit
#include "../test_support/scratch.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Nested Transforms, DEF/USE of a Shape and of a Coordinate, comments
// (one holding braces and a quote), nodes and declarations that draw
// nothing, a Switch.
const std::string scene =
    "#VRML V2.0 utf8\n"
    "# a comment with { and \" in it\n"
    "WorldInfo { info [ \"a \\\"quoted\\\" } [ string\" ] title \"t\" }\n"
    "PROTO Pin [ field SFVec3f where 0 0 0 ] { Transform { translation IS where } }\n"
    "Background { skyColor [ 0 0 1, 1 1 1 ] skyAngle [ 1.2 ] }\n"
    "DEF Outer Transform {\n"
    "  translation 10 0 0\n"
    "  rotation 0 0 1 1.5707963267948966  # 90 degrees about z\n"
    "  children [\n"
    "    Transform {\n"
    "      scale 2 2 2\n"
    "      children DEF Tri Shape {\n"
    "        appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
    "        geometry IndexedFaceSet {\n"
    "          coord DEF Pts Coordinate { point [ 1 0 0, 0 1 0, 0 0 1 ] }\n"
    "          coordIndex [ 0, 1, 2, -1 ]\n"
    "        }\n"
    "      }\n"
    "    }\n"
    "  ]\n"
    "}\n"
    "Transform { translation 0 0 5 children [ USE Tri ] }\n"
    "Script { url \"javascript: function f() { return ']'; }\" field SFNode n NULL eventIn SFBool go }\n"
    "ROUTE Outer.translation_changed TO Outer.set_translation\n"
    "Switch { whichChoice 1 choice [\n"
    "  Shape { geometry IndexedFaceSet { coord USE Pts coordIndex [ 2 1 0 ] } }\n"
    "  DEF Picked Shape { geometry IndexedFaceSet { coord USE Pts coordIndex [ 0 2 1 ] } }\n"
    "] }\n";

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-12) << actual.transpose() << " vs " << expected.transpose();
}

TEST(Vrml, nested_transforms_and_def_use_place_every_shape) {
  const ScratchDirectory dir;
  const TriMesh mesh = read_vrml(dir.write("scene.wrl", scene));
  // Tri under Outer: scale 2, then 90 degrees about z, then +10 in x.
  // Again under translation (0, 0, 5). Picked: the Coordinate's points as
  // they are, its corners in another order.
  ASSERT_EQ(mesh.vertices.size(), 9u);
  expect_near(mesh.vertices[0], {10, 2, 0});
  expect_near(mesh.vertices[1], {8, 0, 0});
  expect_near(mesh.vertices[2], {10, 0, 2});
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(1, 0, 5));
  EXPECT_EQ(mesh.vertices[5], Eigen::Vector3d(0, 0, 6));
  EXPECT_EQ(mesh.vertices[6], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {3, 4, 5}, {6, 8, 7}}));
  ASSERT_EQ(mesh.patches.size(), 3u);
  EXPECT_EQ(mesh.patches[0].name, "Tri");
  EXPECT_EQ(mesh.patches[1].name, "Tri");
  EXPECT_EQ(mesh.patches[2].name, "Picked");
  EXPECT_EQ(mesh.triangle_patch, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(Vrml, transform_applies_center_and_scale_orientation_in_the_vrml97_order) {
  const ScratchDirectory dir;
  // P' = T C R SR S -SR -C P with C = (1 0 0), R = 90 degrees about z,
  // S = (2 1 1) along axes turned 90 degrees about z (so it stretches y).
  const TriMesh mesh = read_vrml(dir.write(
      "center.wrl",
      "#VRML V2.0 utf8\n"
      "Transform { center 1 0 0 rotation 0 0 1 1.5707963267948966 scale 2 1 1\n"
      "  scaleOrientation 0 0 2 1.5707963267948966 translation 0 0 3\n"
      "  children Shape { geometry IndexedFaceSet { coord Coordinate { point [ 1 0 0, 1 1 0, 2 0 0 ] }\n"
      "    coordIndex [ 0 1 2 ] } } }\n"));
  ASSERT_EQ(mesh.vertices.size(), 3u);
  expect_near(mesh.vertices[0], {1, 0, 3});   // the center stays
  expect_near(mesh.vertices[1], {-1, 0, 3});  // y stretched to 2, turned to -x
  expect_near(mesh.vertices[2], {1, 1, 3});   // x kept, turned to +y
}

double area(const TriMesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles) {
    sum += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return sum;
}

Eigen::Vector3d normal(const TriMesh& mesh, std::size_t i) {
  const auto& t = mesh.triangles[i];
  return (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
}

TEST(Vrml, quads_and_non_convex_polygons_are_triangulated_keeping_area_and_winding) {
  const ScratchDirectory dir;
  // A 2 x 2 square in z = 0, and a pentagon with a notch at (2, 1) in
  // z = 1 of area 10 (a fan from the first corner would fold over).
  const TriMesh mesh = read_vrml(dir.write(
      "polygons.wrl",
      "#VRML V2.0 utf8\n"
      "Shape { geometry IndexedFaceSet { coord Coordinate { point [\n"
      "  0 0 0, 2 0 0, 2 2 0, 0 2 0,  0 0 1, 4 0 1, 4 4 1, 2 1 1, 0 4 1 ] }\n"
      "  coordIndex [ 0 1 2 3 -1 4 5 6 7 8 -1 ] } }\n"));
  ASSERT_EQ(mesh.triangles.size(), 2u + 3u);
  EXPECT_DOUBLE_EQ(area(mesh), 4.0 + 10.0);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) EXPECT_GT(normal(mesh, i).z(), 0.0) << "triangle " << i;
  EXPECT_TRUE(mesh.patches.empty());  // one unnamed Shape: an unlabelled mesh
}

TEST(Vrml, ccw_false_and_mirroring_transforms_flip_the_winding) {
  const ScratchDirectory dir;
  const std::string triangle = "geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 ] ";
  const TriMesh mesh = read_vrml(dir.write("flip.wrl", "#VRML V2.0 utf8\n"
                                                       "Shape { " + triangle + "ccw FALSE } }\n"
                                                       "Transform { scale -1 1 1 children Shape { " + triangle + "} } }\n"
                                                       "Transform { scale -1 1 1 children Shape { " + triangle + "ccw FALSE } } }\n"));
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_LT(normal(mesh, 0).z(), 0.0);  // ccw FALSE: seen from +z the corners turn clockwise
  EXPECT_GT(normal(mesh, 1).z(), 0.0);  // the mirror turns the corners clockwise; the reader turns them back
  EXPECT_LT(normal(mesh, 2).z(), 0.0);
}

TEST(Vrml, primitives_are_tessellated_with_exact_bounds_and_outward_normals) {
  const ScratchDirectory dir;
  const TriMesh mesh = read_vrml(dir.write("primitives.wrl", "#VRML V2.0 utf8\n"
                                                             "Shape { geometry Box { size 2 4 6 } }\n"
                                                             "Shape { geometry Cone { } }\n"
                                                             "Shape { geometry Cylinder { radius 3 } }\n"
                                                             "Shape { geometry Sphere { radius 0.5 } }\n"));
  ASSERT_EQ(mesh.patches.size(), 4u);
  for (std::uint32_t p = 0; p < 4; ++p) {
    Eigen::AlignedBox3d box;
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (mesh.triangle_patch[t] != p) continue;
      const auto& c = mesh.triangles[t];
      for (const auto v : c) box.extend(mesh.vertices[v]);
      volume += mesh.vertices[c[0]].dot(mesh.vertices[c[1]].cross(mesh.vertices[c[2]])) / 6.0;
    }
    EXPECT_GT(volume, 0.0) << "patch " << p;
    const Eigen::Vector3d expected[4] = {{1, 2, 3}, {1, 1, 1}, {3, 1, 3}, {0.5, 0.5, 0.5}};
    EXPECT_EQ(box.max(), expected[p]) << "patch " << p;
    EXPECT_EQ(box.min(), -expected[p]) << "patch " << p;
  }
}

TriMesh labelled_mesh() {
  TriMesh mesh;
  mesh.vertices = {{1.0 / 3.0, -2e-7, 123456.789012345}, {0.1, 0.2, 0.30000000000000004}, {-5.5, 1e-300, 7.0},
                   {2, 2, 2}, {2.2250738585072014e-308, 1e22, -0.5}, {9, 9, 9}};  // the last one unused
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}};
  mesh.triangle_patch = {0, 0, 1};
  mesh.patches = {MeshPatch{"femur_r", "", "", 0}, MeshPatch{"tibia r", "", "", 0}};
  return mesh;
}

TEST(Vrml, round_trip_gives_back_every_double_vertex_order_and_patch_names) {
  const ScratchDirectory dir;
  const TriMesh mesh = labelled_mesh();
  write_vrml(mesh, dir / "out.wrl");
  const std::string text = read_file(dir / "out.wrl");
  EXPECT_EQ(text.rfind("#VRML V2.0 utf8\n", 0), 0u);
  EXPECT_NE(text.find("solid TRUE"), std::string::npos);
  EXPECT_NE(text.find("ccw TRUE"), std::string::npos);
  const TriMesh back = read_vrml(dir / "out.wrl");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_EQ(back.triangle_patch, mesh.triangle_patch);
  ASSERT_EQ(back.patches.size(), 2u);
  EXPECT_EQ(back.patches[0].name, "femur_r");
  EXPECT_EQ(back.patches[1].name, "tibia_r");  // a space is not allowed in a VRML name
}

TEST(Vrml, unlabelled_mesh_round_trips_as_one_unnamed_shape) {
  const ScratchDirectory dir;
  TriMesh mesh = labelled_mesh();
  mesh.triangle_patch.clear();
  mesh.patches.clear();
  write_vrml(mesh, dir / "plain.wrl");
  const TriMesh back = read_vrml(dir / "plain.wrl");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_TRUE(back.patches.empty());
  EXPECT_TRUE(back.triangle_patch.empty());
}

void write_gzip(const std::filesystem::path& path, const std::string& text) {
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(file), Z_OK);
}

TEST(Vrml, gzip_content_is_read_like_plain_text_whatever_the_extension) {
  const ScratchDirectory dir;
  const TriMesh plain = read_vrml(dir.write("scene.wrl", scene));
  write_gzip(dir / "scene.wrl.gz", scene);
  write_gzip(dir / "disguised.wrl", scene);
  for (const char* name : {"scene.wrl.gz", "disguised.wrl"}) {
    const TriMesh zipped = read_vrml(dir / name);
    EXPECT_EQ(zipped.vertices, plain.vertices) << name;
    EXPECT_EQ(zipped.triangles, plain.triangles) << name;
  }
}

TEST(Vrml, gzip_beyond_the_size_limit_or_truncated_is_refused) {
  const ScratchDirectory dir;
  write_gzip(dir / "big.wrl.gz", scene + std::string(3u << 20, ' '));
  EXPECT_EQ(load_vrml_text(dir / "big.wrl.gz").size(), scene.size() + (3u << 20));
  try {
    load_vrml_text(dir / "big.wrl.gz", 2u << 20);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_NE(std::string(error.what()).find("decompression bomb"), std::string::npos) << error.what();
  }
  const std::string whole = read_file(dir / "big.wrl.gz");
  const auto cut = dir.write("cut.wrl.gz", whole.substr(0, whole.size() / 2));
  try {
    read_vrml(cut);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.file(), cut.string());
    EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
  }
}

TEST(Vrml, inline_urls_are_resolved_relative_to_the_including_file) {
  const ScratchDirectory dir;
  std::filesystem::create_directories(dir / "parts");
  dir.write("parts/bone.wrl",
            "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
            "coordIndex [ 0 1 2 ] } }\n");
  dir.write("parts/leg.wrl", "#VRML V2.0 utf8\nTransform { translation 0 0 1 children Inline { url \"bone.wrl\" } }\n");
  const TriMesh mesh = read_vrml(dir.write(
      "skeleton.wrl", "#VRML V2.0 utf8\nTransform { translation 5 0 0 children [\n"
                      "  Inline { url [ \"http://example.org/none.wrl\", \"parts/missing.wrl\", \"parts/leg.wrl\" ] } ] }\n"));
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[1], Eigen::Vector3d(6, 0, 1));
}

struct BadVrml {
  const char* name;
  std::string text;
  std::size_t line;
  const char* message_part;
};

class MalformedVrml : public ::testing::TestWithParam<BadVrml> {};

TEST_P(MalformedVrml, gets_an_error_with_file_line_and_expectation) {
  const BadVrml& m = GetParam();
  const ScratchDirectory dir;
  dir.write("self.wrl", "#VRML V2.0 utf8\nGroup { children Inline { url \"other.wrl\" } }\n");
  dir.write("other.wrl", "#VRML V2.0 utf8\nInline { url \"self.wrl\" }\n");
  const auto path = dir.write("bad.wrl", m.text);
  try {
    read_vrml(path);
    FAIL() << m.name << ": expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), m.line) << error.what();
    EXPECT_NE(std::string(error.what()).find(m.message_part), std::string::npos) << error.what();
    if (std::string(m.name) != "inline_recursion") {
      EXPECT_EQ(error.file(), path.string());
    }
  }
}

const std::string vrml_header = "#VRML V2.0 utf8\n";
const std::string face_set = "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n";

INSTANTIATE_TEST_SUITE_P(
    Vrml, MalformedVrml,
    ::testing::Values(
        BadVrml{"no_header", "Shape { }\n", 1, "expected the VRML97 header"},
        BadVrml{"vrml1", "#VRML V1.0 ascii\nSeparator { }\n", 1, "VRML 1.0 is not supported"},
        BadVrml{"unterminated_node", vrml_header + "Group {\n children [\n  Transform {\n   translation 1 2 3\n", 4,
                  "node Transform opened here is never closed"},
        BadVrml{"unterminated_list", vrml_header + "Group { children [\n Shape { }\n", 2, "opened here is never closed (expected ']')"},
        BadVrml{"unterminated_string", vrml_header + "WorldInfo {\n title \"abc\n", 3, "never closed"},
        BadVrml{"undefined_use", vrml_header + "Group { }\nTransform { children [\n USE Femur\n ] }\n", 4,
                  "USE of undefined name 'Femur'"},
        BadVrml{"index_out_of_range", vrml_header + face_set + "coordIndex [ 0 1 2 -1\n 0 1 3 ] } }\n", 4,
                  "coordIndex[6] = 3: expected -1 or an index into the 3 points"},
        BadVrml{"negative_index", vrml_header + face_set + "coordIndex [ 0 -2 1 ] } }\n", 3, "coordIndex[1] = -2"},
        BadVrml{"bad_point_count", vrml_header + "Shape { geometry IndexedFaceSet {\n coord Coordinate { point [ 0 0 ] } coordIndex [ 0 ] } }\n",
                  3, "expected x y z triples, found 2 numbers"},
        BadVrml{"bad_field_value", vrml_header + "Transform {\n translation }\n", 3, "field 'translation': expected a value"},
        BadVrml{"stray_token", vrml_header + "Group { ] }\n", 2, "expected a field name or '}' in Group, found ']'"},
        BadVrml{"wrong_number_count", vrml_header + "Transform {\n rotation 0 1 0 children [ ] }\n", 3,
                  "Transform.rotation: expected 4 numbers, found 3"},
        BadVrml{"missing_inline", vrml_header + "\nInline { url \"nowhere.wrl\" }\n", 3, "none of its url entries"},
        BadVrml{"inline_recursion", vrml_header + "Inline { url \"self.wrl\" }\n", 2, "already being read (recursion)"},
        BadVrml{"too_deep", vrml_header + [] {
                    std::string deep;
                    for (int i = 0; i < 300; ++i) deep += "Group { children [\n";
                    return deep;
                  }(),
                  258, "nested deeper than 256 levels"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace vakhum
