#include "vakhum/surface/mesh_io.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "vakhum/surface/obj.h"
#include "vakhum/surface/ply.h"
#include "vakhum/surface/stl.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// A closed octahedron with float32-exact, awkward corners, its vertices
// numbered in the order the facets first use them (as STL reading numbers them).
TriMesh awkward_octahedron() {
  TriMesh mesh;
  const double a = double(0.1f), b = double(1.0f / 3.0f), c = double(123.456f);
  mesh.vertices = {{a, 0, 0}, {0, c, 0}, {0, 0, double(1e-7f)}, {-b, 0, 0}, {0, -c, 0}, {0, 0, double(-1e7f)}};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}, {3, 4, 2}, {4, 0, 2}, {1, 0, 5}, {3, 1, 5}, {4, 3, 5}, {0, 4, 5}};
  return mesh;
}

TEST(MeshIo, stl_obj_ply_round_trips_keep_float_geometry_bit_for_bit_and_the_topology) {
  const ScratchDirectory dir;
  const TriMesh mesh = awkward_octahedron();
  const char* chain[] = {"a.stl", "b.obj", "c.ply", "d.stl", "e.ply", "f.obj", "g.stl"};
  TriMesh current = mesh;
  for (std::size_t i = 0; i < std::size(chain); ++i) {
    const bool ascii = i % 2 == 1;  // d.stl ASCII, e.ply binary, ...
    write_mesh(current, dir / chain[i], MeshWriteOptions{ascii});
    current = read_mesh(dir / chain[i]);
    SCOPED_TRACE(chain[i]);
    EXPECT_EQ(current.vertices, mesh.vertices);
    EXPECT_EQ(current.triangles, mesh.triangles);
  }
  write_mesh(mesh, dir / "h.stl", MeshWriteOptions{true});
  EXPECT_EQ(read_mesh(dir / "h.stl").vertices, mesh.vertices);
}

TEST(MeshIo, content_decides_where_the_extension_lies) {
  const ScratchDirectory dir;
  const TriMesh mesh = awkward_octahedron();
  write_stl(mesh, dir / "binary.stl");
  write_stl(mesh, dir / "ascii.stl", StlEncoding::ascii);
  write_ply(mesh, dir / "mesh.ply");
  write_obj(mesh, dir / "mesh.obj");
  std::filesystem::copy_file(dir / "binary.stl", dir / "binary.obj");
  std::filesystem::copy_file(dir / "ascii.stl", dir / "ascii.ply");
  std::filesystem::copy_file(dir / "mesh.ply", dir / "ply.stl");
  std::filesystem::copy_file(dir / "mesh.obj", dir / "obj.surf.obj");
  EXPECT_EQ(detect_mesh_format(dir / "binary.obj"), MeshFormat::stl);
  EXPECT_EQ(detect_mesh_format(dir / "ascii.ply"), MeshFormat::stl);
  EXPECT_EQ(detect_mesh_format(dir / "ply.stl"), MeshFormat::ply);
  EXPECT_EQ(detect_mesh_format(dir / "obj.surf.obj"), MeshFormat::obj);
  for (const char* name : {"binary.obj", "ascii.ply", "ply.stl", "obj.surf.obj"}) {
    EXPECT_EQ(read_mesh(dir / name).triangles, mesh.triangles) << name;
  }
  EXPECT_EQ(detect_mesh_format(dir.write("x.stl", "#VRML V2.0 utf8\n")), MeshFormat::vrml);
  EXPECT_EQ(detect_mesh_format(dir.write("y.stl", "\x1f\x8b\x08")), MeshFormat::vrml);
  EXPECT_EQ(detect_mesh_format(dir.write("z.stl", "# HyperSurface 0.1 ASCII\n")), MeshFormat::surf);
}

TEST(MeshIo, output_format_comes_from_the_extension) {
  EXPECT_EQ(mesh_format_from_extension("a/b.STL"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_from_extension("b.surf"), MeshFormat::surf);
  EXPECT_EQ(mesh_format_from_extension("b.wrl"), MeshFormat::vrml);
  EXPECT_EQ(mesh_format_from_extension("b.wrl.gz"), MeshFormat::vrml);
  EXPECT_EQ(mesh_format_from_extension("b.Obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_extension("b.ply"), MeshFormat::ply);
  EXPECT_THROW(mesh_format_from_extension("b.gz"), InputError);
  EXPECT_THROW(mesh_format_from_extension("b"), InputError);
  const ScratchDirectory dir;
  EXPECT_THROW(write_mesh(awkward_octahedron(), dir / "mesh.vtk"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "mesh.vtk"));
}

}  // namespace
}  // namespace vakhum
