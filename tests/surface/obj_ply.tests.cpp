#include <gtest/gtest.h>

#include <cstring>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/input_file.h"
#include "vakhum/surface/obj.h"
#include "vakhum/surface/ply.h"

namespace vakhum {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

TriMesh double_mesh() {
  TriMesh mesh;
  mesh.vertices = {{1.0 / 3.0, -2e-7, 123456.789012345}, {0.1, 0.2, 0.30000000000000004},
                   {-5.5, 1e-300, 7.0}, {2.0, double(0.1f), 2.0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 1}};
  return mesh;
}

TEST(Obj, reads_corner_forms_negative_indices_fans_and_groups) {
  const ScratchDirectory dir;
  const auto path = dir.write("a.obj",
                              "# comment\r\n"
                              "mtllib x.mtl\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0\n"
                              "vt 0 0\nvn 0 0 1\n"
                              "f 1 2 3\n"
                              "g left side\n"
                              "usemtl bone\ns off\n"
                              "f 1/1 2/1/1 3//1 4\n"
                              "o right\n"
                              "f -4 -2 -1\n"
                              "g left side\n"
                              "f\t2 3 4\n");
  const TriMesh mesh = read_obj(path);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(mesh.triangles, (Triangles{{0, 1, 2}, {0, 1, 2}, {0, 2, 3}, {0, 2, 3}, {1, 2, 3}}));
  ASSERT_EQ(mesh.patches.size(), 3u);
  EXPECT_EQ(mesh.patches[0].name, "");  // faces before the first group
  EXPECT_EQ(mesh.patches[1].name, "left side");
  EXPECT_EQ(mesh.patches[2].name, "right");
  EXPECT_EQ(mesh.triangle_patch, (std::vector<std::uint32_t>{0, 1, 1, 2, 1}));
}

TEST(Obj, round_trip_gives_back_every_double_and_the_groups) {
  const ScratchDirectory dir;
  TriMesh mesh = double_mesh();
  mesh.patches = {MeshPatch{"femur", "", "", 0}, MeshPatch{"", "", "", 0}};
  mesh.triangle_patch = {1, 0, 1};
  write_obj(mesh, dir / "m.obj");
  const TriMesh back = read_obj(dir / "m.obj");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  ASSERT_EQ(back.patches.size(), 2u);
  EXPECT_EQ(back.patches[0].name, "");
  EXPECT_EQ(back.patches[1].name, "femur");
  EXPECT_EQ(back.triangle_patch, (std::vector<std::uint32_t>{0, 1, 0}));
  // Without patches, no g line and no patches on reading.
  write_obj(double_mesh(), dir / "n.obj");
  EXPECT_TRUE(read_obj(dir / "n.obj").patches.empty());
}

TEST(Ply, binary_and_ascii_round_trips_give_back_every_value) {
  const ScratchDirectory dir;
  for (const auto encoding : {PlyEncoding::binary_little_endian, PlyEncoding::ascii}) {
    const TriMesh doubles = double_mesh();
    write_ply(doubles, dir / "d.ply", encoding);
    EXPECT_NE(read_file(dir / "d.ply").find("property double x"), std::string::npos);
    const TriMesh back = read_ply(dir / "d.ply");
    EXPECT_EQ(back.vertices, doubles.vertices);
    EXPECT_EQ(back.triangles, doubles.triangles);

    TriMesh floats = double_mesh();
    floats.vertices = {{1.0f / 3.0f, -2e-7f, 123456.789f}, {0.1f, 0.2f, 0.3f}, {-5.5f, 1e-38f, 7.0f}, {2.0f, 0.1f, 2.0f}};
    write_ply(floats, dir / "f.ply", encoding);
    EXPECT_NE(read_file(dir / "f.ply").find("property float x"), std::string::npos);
    EXPECT_EQ(read_ply(dir / "f.ply").vertices, floats.vertices);
  }
}

TEST(Ply, skips_other_properties_and_elements_by_type_in_ascii) {
  const ScratchDirectory dir;
  const auto path = dir.write("a.ply",
                              "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info x\r\n"
                              "element vertex 4\r\nproperty double nx\r\nproperty float x\r\nproperty float y\r\n"
                              "property uchar red\r\nproperty float z\r\nproperty list uchar int extra\r\n"
                              "element face 2\r\nproperty uchar flags\r\nproperty list uchar uint vertex_index\r\n"
                              "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
                              "end_header\r\n"
                              "9 0 0 255 0 0\r\n9 1 0 255 0 2 7 7\r\n9 1 1 255 0.1 0\r\n9 0 1 255 0 1 3\r\n"
                              "1 4 0 1 2 3\r\n\r\n0 3 3 2 1\r\n0 1\r\n");
  const TriMesh mesh = read_ply(path);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(1, 1, double(0.1f)));  // a float property is a float32
  EXPECT_EQ(mesh.triangles, (Triangles{{0, 1, 2}, {0, 2, 3}, {3, 2, 1}}));
}

// A binary PLY by hand with other properties around x y z, in either byte order.
std::string binary_ply(bool big_endian) {
  std::string bytes = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex 3\nproperty short id\nproperty double x\nproperty double y\n"
                      "property double z\nproperty list ushort float junk\nelement face 1\n"
                      "property list uchar int vertex_indices\nproperty uint tag\nend_header\n";
  const auto put = [&](const void* value, std::size_t size) {
    char b[8];
    std::memcpy(b, value, size);
    if (big_endian) std::reverse(b, b + size);
    bytes.append(b, size);
  };
  for (int v = 0; v < 3; ++v) {
    const std::int16_t id = static_cast<std::int16_t>(-v);
    put(&id, 2);
    const double xyz[3] = {v * 0.1, -1.0 / 3.0, 1e10};
    for (const double c : xyz) put(&c, 8);
    const std::uint16_t junk_count = static_cast<std::uint16_t>(v);
    put(&junk_count, 2);
    for (int j = 0; j < v; ++j) {
      const float junk = 1.0f;
      put(&junk, 4);
    }
  }
  bytes += '\3';
  for (const std::int32_t index : {2, 1, 0}) put(&index, 4);
  const std::uint32_t tag = 7;
  put(&tag, 4);
  return bytes;
}

TEST(Ply, reads_binary_little_and_big_endian_alike) {
  const ScratchDirectory dir;
  for (const bool big : {false, true}) {
    const TriMesh mesh = read_ply(dir.write(big ? "be.ply" : "le.ply", binary_ply(big)));
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(0.2, -1.0 / 3.0, 1e10));
    EXPECT_EQ(mesh.triangles, (Triangles{{2, 1, 0}}));
  }
}

struct BadObjPly {
  const char* name;
  const char* file_name;
  std::string bytes;
  std::size_t line;
  const char* message_part;
};

class MalformedObjPly : public ::testing::TestWithParam<BadObjPly> {};

TEST_P(MalformedObjPly, gets_an_error_with_file_place_and_expectation) {
  const BadObjPly& m = GetParam();
  const ScratchDirectory dir;
  const auto path = dir.write(m.file_name, m.bytes);
  const auto read = [&] { path.extension() == ".obj" ? read_obj(path) : read_ply(path); };
  test::expect_parse_error(read, path, m.line, m.message_part);
}

const std::string ply_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
const std::string ply_triangle_data = "0 0 0\n1 0 0\n0 1 0\n";

INSTANTIATE_TEST_SUITE_P(
    ObjPly, MalformedObjPly,
    ::testing::Values(
        BadObjPly{"obj_index_out_of_range", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4,
                  "vertex index 4 is out of range: 3 vertices are defined so far"},
        BadObjPly{"obj_negative_index_out_of_range", "a.obj", "v 0 0 0\nf -1 -2 -1\n", 2, "vertex index -2 is out of range"},
        BadObjPly{"obj_index_zero", "a.obj", "v 0 0 0\nf 0 1 1\n", 2, "corner '0': expected a vertex index"},
        BadObjPly{"obj_two_corners", "a.obj", "v 0 0 0\nf 1 1\n", 2, "expected at least 3 corners, found 2"},
        BadObjPly{"obj_nan", "a.obj", "v 0 nan 0\n", 1, "coordinate 'nan' is not a finite number"},
        BadObjPly{"obj_short_vertex", "a.obj", "\n\nv 0 0\n", 3, "expected 3 coordinates"},
        BadObjPly{"obj_empty", "a.obj", "", 0, "no 'v' or 'f' line"},
        BadObjPly{"ply_empty", "a.ply", "", 0, "empty file"},
        BadObjPly{"ply_bad_magic", "a.ply", "plyx\nformat ascii 1.0\nend_header\n", 1, "expected the magic line 'ply'"},
        BadObjPly{"ply_bad_format", "a.ply", "ply\nformat binary 1.0\nend_header\n", 2, "unknown format 'binary'"},
        BadObjPly{"ply_unknown_type", "a.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n", 4,
                  "unknown property type 'real'"},
        BadObjPly{"ply_no_end_header", "a.ply", ply_head, 6, "no 'end_header' line"},
        BadObjPly{"ply_no_z", "a.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
                  3, "element 'vertex' has no scalar property 'z'"},
        BadObjPly{"ply_index_out_of_range", "a.ply",
                  ply_head + "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + ply_triangle_data + "3 0 1 3\n",
                  13, "face 1: vertex index 3 is out of range: the file has 3 vertices"},
        BadObjPly{"ply_infinite", "a.ply", ply_head + "end_header\n0 0 0\n1 inf 0\n0 1 0\n", 9, "'inf' is not a finite number"},
        BadObjPly{"ply_missing_vertex", "a.ply", ply_head + "end_header\n0 0 0\n1 0 0\n", 10,
                  "expected element 'vertex' 3 of 3, found the end of the file"},
        BadObjPly{"ply_binary_count_too_large", "a.ply",
                  "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                  "property float z\nend_header\n",
                  3, "declares 1000000000 items of at least 12 bytes, but only 0 bytes of data follow"},
        BadObjPly{"ply_binary_truncated_list", "a.ply",
                  "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\3\1\0\0\0",
                  0, "byte 170: expected element 'face' 1 of 1, property 'vertex_indices' list of 3, found the end"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace vakhum
