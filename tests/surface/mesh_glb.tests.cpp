// The preview .glb against the glTF 2.0 specification (the container and
// accessors read back as §4.4 and §3.6 lay them out, tests/test_support/
// glb_reader.h), against the mesh it came from (positions in metres,
// normals of a sphere radial), against the sRGB standard's decoding of
// vertex colours, and through an independent reader: VTK's vtkGLTFReader.
#include "vakhum/surface/mesh_glb.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/glb_reader.h"
#include "../test_support/skip.h"
#include "../test_support/scratch.h"
#include "test_meshes.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::box;
using test::Glb;
using test::icosphere;

const nlohmann::json& primitive(const Glb& glb) { return glb.json["meshes"][0]["primitives"][0]; }

std::size_t attribute(const Glb& glb, const char* name) { return primitive(glb)["attributes"][name].get<std::size_t>(); }

TEST(MeshGlb, positions_are_the_vertices_in_metres_with_their_bounds_and_normals_point_outwards) {
  const Eigen::Vector3d centre(120, -35.5, 900);
  const TriMesh sphere = icosphere(2, 40.0, centre);
  const Glb glb(mesh_glb(sphere));
  test::expect_valid_structure(glb);
  const std::vector<float> positions = glb.floats(attribute(glb, "POSITION"));
  const std::vector<float> normals = glb.floats(attribute(glb, "NORMAL"));
  ASSERT_EQ(positions.size(), 3 * sphere.vertices.size());  // no colours: no vertex split
  ASSERT_EQ(normals.size(), positions.size());
  const std::vector<std::uint32_t> indices = glb.indices(primitive(glb)["indices"]);
  ASSERT_EQ(indices.size(), 3 * sphere.triangles.size());
  // Every corner of every triangle, in order, at its vertex's position in metres.
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
    for (std::size_t c = 0; c < 3; ++c) {
      const Eigen::Vector3d& v = sphere.vertices[sphere.triangles[t][c]];
      const std::size_t i = indices[3 * t + c];
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(positions[3 * i + static_cast<std::size_t>(k)], static_cast<float>(v[k] / 1000.0));
      }
      // Area-weighted normals of a fine icosphere lie within a few degrees of the radius.
      const Eigen::Vector3d n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
      EXPECT_NEAR(n.norm(), 1.0, 1e-6);
      EXPECT_GT(n.dot((v - centre).normalized()), std::cos(5 * M_PI / 180)) << "triangle " << t;
    }
  }
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (const Eigen::Vector3d& v : sphere.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  const nlohmann::json& accessor = glb.json["accessors"][attribute(glb, "POSITION")];
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(accessor["min"][k].get<float>(), static_cast<float>(low[k] / 1000.0));
    EXPECT_EQ(accessor["max"][k].get<float>(), static_cast<float>(high[k] / 1000.0));
  }
  EXPECT_FALSE(primitive(glb)["attributes"].contains("COLOR_0"));
  EXPECT_EQ(glb.json["scenes"][0]["extras"]["vakhum_mesh"]["triangles"], sphere.triangles.size());
  EXPECT_EQ(glb.json["scenes"][0]["extras"]["vakhum_mesh"]["decimated"], false);
}

TEST(MeshGlb, colours_are_linear_per_vertex_and_a_vertex_between_two_colours_is_split) {
  const TriMesh cube = box({0, 0, 0}, {10, 10, 10});
  MeshGlbOptions options;
  // The box's first two facets (one side) white, the others sRGB (0, 128, 255).
  for (std::size_t t = 0; t < cube.triangles.size(); ++t) {
    options.triangle_colours.push_back(t < 2 ? std::array<std::uint8_t, 3>{255, 255, 255}
                                             : std::array<std::uint8_t, 3>{0, 128, 255});
  }
  options.extras = {{"vakhum_test", {{"answer", 42}}}};
  const Glb glb(mesh_glb(cube, options));
  test::expect_valid_structure(glb);
  const std::vector<float> positions = glb.floats(attribute(glb, "POSITION"));
  const std::vector<float> colours = glb.floats(attribute(glb, "COLOR_0"));
  // The white side's 4 corners appear twice: once white, once blue.
  EXPECT_EQ(positions.size(), 3 * (8 + 4));
  ASSERT_EQ(colours.size(), positions.size());
  // IEC 61966-2-1: sRGB 255 is linear 1, 0 is 0, 128 is 0.2158605.
  std::size_t white = 0, blue = 0;
  for (std::size_t i = 0; i < colours.size(); i += 3) {
    if (colours[i] == 1.0f) {
      ++white;
      EXPECT_EQ(colours[i + 1], 1.0f);
      EXPECT_EQ(colours[i + 2], 1.0f);
    } else {
      ++blue;
      EXPECT_EQ(colours[i], 0.0f);
      EXPECT_NEAR(colours[i + 1], 0.2158605, 1e-6);
      EXPECT_EQ(colours[i + 2], 1.0f);
    }
  }
  EXPECT_EQ(white, 4u);
  EXPECT_EQ(blue, 8u);
  EXPECT_EQ(glb.json["scenes"][0]["extras"]["vakhum_test"]["answer"], 42);
  EXPECT_EQ(glb.json["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"], nlohmann::json({1, 1, 1, 1}));
}

TEST(MeshGlb, a_mesh_above_max_triangles_is_decimated_within_its_bounds) {
  const TriMesh sphere = icosphere(5, 30.0);  // 20480 facets
  MeshGlbOptions options;
  options.max_triangles = 2000;
  const Glb glb(mesh_glb(sphere, options));
  test::expect_valid_structure(glb);
  const nlohmann::json& summary = glb.json["scenes"][0]["extras"]["vakhum_mesh"];
  EXPECT_EQ(summary["triangles"], 20480);
  EXPECT_EQ(summary["decimated"], true);
  EXPECT_LE(summary["shown_triangles"].get<std::size_t>(), 2000u);
  EXPECT_GE(summary["shown_triangles"].get<std::size_t>(), 1990u);
  EXPECT_EQ(glb.json["accessors"][primitive(glb)["indices"].get<std::size_t>()]["count"],
            3 * summary["shown_triangles"].get<std::size_t>());
  const std::vector<float> positions = glb.floats(attribute(glb, "POSITION"));
  for (std::size_t i = 0; i < positions.size(); i += 3) {
    const double r = Eigen::Vector3d(positions[i], positions[i + 1], positions[i + 2]).norm() * 1000;
    EXPECT_NEAR(r, 30.0, 1.0);  // quadric placement stays near the sphere
  }
}

TEST(MeshGlb, bad_input_is_refused) {
  EXPECT_THROW(mesh_glb(TriMesh{}), InputError);
  MeshGlbOptions options;
  options.triangle_colours = {{1, 2, 3}};
  EXPECT_THROW(mesh_glb(box(), options), InputError);
  MeshGlbOptions not_object;
  not_object.extras = nlohmann::json::array();
  EXPECT_THROW(mesh_glb(box(), not_object), InputError);
}

TEST(MeshGlb, vtk_reads_the_same_vertex_count_and_bounds_in_metres) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (Debian python3-vtk9)");
  ScratchDirectory scratch;
  const TriMesh sphere = icosphere(3, 25.0, Eigen::Vector3d(-60, 140, 1210));
  MeshGlbOptions options;
  options.triangle_colours.assign(sphere.triangles.size(), {200, 180, 150});
  scratch.write("sphere.glb", mesh_glb(sphere, options));
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
import vtk
reader = vtk.vtkGLTFReader()
reader.SetFileName(')" + (scratch / "sphere.glb").string() + R"(')
reader.Update()
blocks = reader.GetOutput()
points, triangles, bounds = 0, 0, [1e300, -1e300] * 3
iterator = blocks.NewIterator()
iterator.InitTraversal()
while not iterator.IsDoneWithTraversal():
    poly = iterator.GetCurrentDataObject()
    points += poly.GetNumberOfPoints()
    triangles += poly.GetNumberOfPolys()
    b = poly.GetBounds()
    for k in range(3):
        bounds[2 * k] = min(bounds[2 * k], b[2 * k])
        bounds[2 * k + 1] = max(bounds[2 * k + 1], b[2 * k + 1])
    iterator.GoToNextItem()
print(points, triangles, ' '.join('%.9g' % v for v in bounds))
)",
                                           ok);
  ASSERT_TRUE(ok) << out;
  std::istringstream in(out);
  std::size_t points = 0, triangles = 0;
  std::array<double, 6> bounds{};
  in >> points >> triangles;
  for (double& b : bounds) in >> b;
  ASSERT_TRUE(in) << out;
  EXPECT_EQ(points, sphere.vertices.size());
  EXPECT_EQ(triangles, sphere.triangles.size());
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (const Eigen::Vector3d& v : sphere.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(bounds[2 * static_cast<std::size_t>(k)], low[k] / 1000, 1e-7) << "axis " << k;
    EXPECT_NEAR(bounds[2 * static_cast<std::size_t>(k) + 1], high[k] / 1000, 1e-7) << "axis " << k;
  }
}

}  // namespace
}  // namespace vakhum
