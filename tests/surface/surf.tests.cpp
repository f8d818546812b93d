#include "vakhum/surface/surf.h"

#include <gtest/gtest.h>

#include <bit>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

TriMesh two_patch_mesh() {
  TriMesh mesh;
  mesh.vertices = {{1.0 / 3.0, -2e-7, 123456.789012345}, {0.1, 0.2, 0.30000000000000004},
                   {-5.5, 1e-300, 7.0}, {2.0, 2.0, 2.0}, {-0.0, 3.25, 1e22}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}};
  mesh.triangle_patch = {0, 0, 1};
  mesh.patches = {MeshPatch{"", "Femur", "Exterior", 0}, MeshPatch{"", "Cartilage", "Femur", 3}};
  mesh.amira_parameters =
      "\n    Materials {\n        Femur {\n            Id 1,\n            Color 0.9 0.8 0.7\n        }\n"
      "    }\n    Filename \"C:\\\\bones\\\\{odd}.surf\"\n";
  return mesh;
}

void expect_same_labels(const TriMesh& a, const TriMesh& b) {
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_patch, b.triangle_patch);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    EXPECT_EQ(a.patches[p].inner_region, b.patches[p].inner_region);
    EXPECT_EQ(a.patches[p].outer_region, b.patches[p].outer_region);
    EXPECT_EQ(a.patches[p].boundary_id, b.patches[p].boundary_id);
  }
  EXPECT_EQ(a.amira_parameters, b.amira_parameters);
}

TEST(Surf, ascii_round_trip_gives_back_every_double_patches_and_parameters) {
  const ScratchDirectory dir;
  const TriMesh mesh = two_patch_mesh();
  write_surf(mesh, dir / "two.surf", SurfEncoding::ascii);
  const TriMesh back = read_surf(dir / "two.surf");
  EXPECT_EQ(back.vertices, mesh.vertices);
  expect_same_labels(back, mesh);
}

TEST(Surf, binary_round_trip_is_bit_identical_for_float_coordinates) {
  const ScratchDirectory dir;
  TriMesh mesh = two_patch_mesh();
  for (Eigen::Vector3d& p : mesh.vertices) p = p.cast<float>().cast<double>();
  write_surf(mesh, dir / "a.surf", SurfEncoding::binary);
  const TriMesh back = read_surf(dir / "a.surf");
  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(back.vertices[i][k]), std::bit_cast<std::uint64_t>(mesh.vertices[i][k]));
    }
  }
  expect_same_labels(back, mesh);
  write_surf(back, dir / "b.surf", SurfEncoding::binary);
  EXPECT_EQ(read_file(dir / "b.surf"), read_file(dir / "a.surf"));
}

TEST(Surf, binary_values_are_big_endian_and_indices_one_based) {
  const ScratchDirectory dir;
  TriMesh mesh;
  mesh.vertices = {{1.0, -2.0, 0.5}, {0, 0, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}};
  write_surf(mesh, dir / "be.surf", SurfEncoding::binary);
  const std::string bytes = read_file(dir / "be.surf");
  const std::size_t data = bytes.find("Vertices 3\n") + 11;
  EXPECT_EQ(bytes.substr(data, 12), std::string("\x3f\x80\x00\x00\xc0\x00\x00\x00\x3f\x00\x00\x00", 12));
  const std::size_t triangles = bytes.find("Triangles 1\n") + 12;
  EXPECT_EQ(bytes.substr(triangles, 12), std::string("\0\0\0\1\0\0\0\2\0\0\0\3", 12));
}

TEST(Surf, unlabelled_mesh_is_written_as_one_inside_exterior_patch_with_its_materials) {
  const ScratchDirectory dir;
  TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  write_surf(mesh, dir / "plain.surf", SurfEncoding::ascii);
  const TriMesh back = read_surf(dir / "plain.surf");
  ASSERT_EQ(back.patches.size(), 1u);
  EXPECT_EQ(back.patches[0].inner_region, "Inside");
  EXPECT_EQ(back.patches[0].outer_region, "Exterior");
  EXPECT_EQ(back.triangle_patch, (std::vector<std::uint32_t>{0}));
  EXPECT_NE(back.amira_parameters.find("Materials"), std::string::npos);
  EXPECT_NE(back.amira_parameters.find("Inside"), std::string::npos);
}

TEST(Surf, reads_patches_in_any_layout_and_skips_curves_surfaces_and_comments) {
  const ScratchDirectory dir;
  const auto path = dir.write("layout.surf",
                              "# HyperSurface 0.1 ASCII\r\n"
                              "# a comment\r\n"
                              "Vertices 4\r\n 0 0 0\r\n 1 0 0 0 1 0\r\n 0 0 1.5e0\r\n"
                              "NBranchingPoints 2\nNVerticesOnCurves 2\n"
                              "BoundaryCurves 1\n{\n Vertices 2\n 1 2\n}\n"
                              "Patches 2\n{  InnerRegion A\t \nOuterRegion B\nBoundaryCurves 2\n 1 -2\n"
                              "Triangles 1\n 1 2 3\n} { InnerRegion B OuterRegion C BoundaryID 7 Triangles 2 1 3 4 2 3 4 }\n"
                              "Surfaces 1\n{\n Region A\n Patches 1\n 1\n}\n");
  const TriMesh mesh = read_surf(path);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(0, 0, 1.5));
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}, {1, 2, 3}}));
  EXPECT_EQ(mesh.triangle_patch, (std::vector<std::uint32_t>{0, 1, 1}));
  ASSERT_EQ(mesh.patches.size(), 2u);
  EXPECT_EQ(mesh.patches[1].inner_region, "B");
  EXPECT_EQ(mesh.patches[1].outer_region, "C");
  EXPECT_EQ(mesh.patches[1].boundary_id, 7);
  EXPECT_TRUE(mesh.amira_parameters.empty());
}

TEST(Surf, parameters_whose_braces_balance_too_early_are_kept_whole_and_written_back) {
  const ScratchDirectory dir;
  // "DL1" lost its '{' (as in natverse's malformed_labels.surf).
  const std::string parameters =
      "\n    Materials {\n        D {\n            Id 1\n        }\n        DL1\n            Id 2\n        }\n"
      "    DL5 {\n        Id 3\n    }\n";
  const auto path = dir.write("labels.surf", "# HyperSurface 0.1 ASCII\nParameters {" + parameters +
                                                 "}\nVertices 3\n0 0 0\n1 0 0\n0 1 0\nPatches 1\n{\nTriangles 1\n1 2 3\n}\n");
  const TriMesh mesh = read_surf(path);
  EXPECT_EQ(mesh.amira_parameters, parameters);
  EXPECT_EQ(mesh.triangles.size(), 1u);
  write_surf(mesh, dir / "again.surf", SurfEncoding::ascii);
  EXPECT_EQ(read_surf(dir / "again.surf").amira_parameters, parameters);
}

TEST(Surf, a_failed_write_leaves_no_file) {
  const ScratchDirectory dir;
  TriMesh mesh = two_patch_mesh();
  mesh.triangles[1][2] = 99;
  EXPECT_THROW(write_surf(mesh, dir / "bad.surf", SurfEncoding::ascii), InputError);
  mesh = two_patch_mesh();  // 1e300 is beyond float32
  mesh.vertices[2].y() = 1e300;
  EXPECT_THROW(write_surf(mesh, dir / "big.surf", SurfEncoding::binary), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir / ""));
}

struct BadSurf {
  const char* name;
  std::string text;
  std::size_t line;  // 0: a byte offset is expected in the message instead
  const char* message_part;
};

class MalformedSurf : public ::testing::TestWithParam<BadSurf> {};

TEST_P(MalformedSurf, gets_an_error_with_file_place_and_expectation) {
  const BadSurf& m = GetParam();
  const ScratchDirectory dir;
  const auto path = dir.write("bad.surf", m.text);
  test::expect_parse_error([&] { read_surf(path); }, path.string(), m.line, m.message_part);
}

const std::string ascii_head = "# HyperSurface 0.1 ASCII\nVertices 3\n0 0 0\n1 0 0\n0 1 0\nPatches 1\n{\n";
const std::string binary_head =
    "# HyperSurface 0.1 BINARY\nVertices 1\n" + std::string("\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00", 12) +
    "\nPatches 1\n{\nTriangles 1\n";  // the triangle data starts at byte 74

INSTANTIATE_TEST_SUITE_P(
    Surf, MalformedSurf,
    ::testing::Values(
        BadSurf{"no_header", "Vertices 3\n", 1, "expected the header '# HyperSurface 0.1 ASCII'"},
        BadSurf{"index_out_of_range", ascii_head + "Triangles 1\n1 2\n4\n}\n", 10, "'4': expected a vertex index from 1 to 3"},
        BadSurf{"index_zero", ascii_head + "Triangles 1\n0 1 2\n}\n", 9, "'0': expected a vertex index from 1 to 3"},
        BadSurf{"huge_triangle_count", ascii_head + "Triangles 1000000\n}\n", 8, "Triangles 1000000 declared"},
        BadSurf{"huge_vertex_count", "# HyperSurface 0.1 ASCII\nVertices 99999999999\n", 2, "Vertices 99999999999 declared"},
        BadSurf{"no_triangles", ascii_head + "InnerRegion Inside\n}\n", 7, "patch 1 has no Triangles section"},
        BadSurf{"unclosed_patch", ascii_head + "Triangles 1\n1 2 3\n", 7, "patch 1 opened here is never closed"},
        BadSurf{"unclosed_parameters", "# HyperSurface 0.1 ASCII\nParameters {\n Materials {\n", 2, "never closed"},
        BadSurf{"bad_coordinate", "# HyperSurface 0.1 ASCII\nVertices 2\n0 0 0\n1 x 0\n", 4, "found 'x'"},
        BadSurf{"patches_first", "# HyperSurface 0.1 ASCII\nPatches 1\n{\n}\n", 2, "Patches before Vertices"},
        BadSurf{"unknown_patch_key", ascii_head + "Colour red\n}\n", 8, "unknown key 'Colour'"},
        BadSurf{"no_patches", "# HyperSurface 0.1 ASCII\nVertices 0\n", 0, "no 'Patches N' section"},
        BadSurf{"truncated_binary_vertices", "# HyperSurface 0.1 BINARY\nVertices 2\n" + std::string(13, '\0'), 0,
                  "byte 37: Vertices 2 declared, but the 13 bytes left"},
        BadSurf{"binary_index_out_of_range", binary_head + std::string("\0\0\0\1\0\0\0\1\0\0\0\2", 12) + "\n}\n", 0,
                  "byte 82: triangle corner 2: expected a vertex index from 1 to 1"},
        BadSurf{"binary_negative_index", binary_head + std::string("\xff\xff\xff\xff\0\0\0\1\0\0\0\1", 12) + "\n}\n", 0,
                  "byte 74: triangle corner -1"},
        BadSurf{"truncated_binary_triangles", binary_head + std::string("\0\0\0\1", 4), 0,
                  "byte 74: Triangles 1 declared, but the 4 bytes left"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace vakhum
