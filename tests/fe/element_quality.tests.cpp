#include "vakhum/fe/element_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../imaging/python_check.h"
#include "../test_support/hexa8_shapes.h"
#include "../test_support/skip.h"

namespace vakhum {
namespace {

Hexa8Corners box(double a, double b, double c) {
  return {Eigen::Vector3d(0, 0, 0), {a, 0, 0}, {a, b, 0}, {0, b, 0},
          Eigen::Vector3d(0, 0, c), {a, 0, c}, {a, b, c}, {0, b, c}};
}

TEST(HexScaledJacobian, a_unit_cube_and_any_cuboid_score_one) {
  EXPECT_NEAR(hexa8_scaled_jacobian(box(1, 1, 1)), 1.0, 1e-15);
  EXPECT_NEAR(hexa8_scaled_jacobian(box(2, 3, 0.1)), 1.0, 1e-15);
}

TEST(HexScaledJacobian, a_sheared_cube_scores_the_cosine_of_its_shear_angle) {
  // x += s z: the vertical edges (s, 0, 1) make an angle atan(s) with the
  // normal of the base, so det / lengths = 1 / sqrt(1 + s^2) everywhere.
  Hexa8Corners c = box(1, 1, 1);
  for (int k = 4; k < 8; ++k) c[k].x() += 1.0;
  EXPECT_NEAR(hexa8_scaled_jacobian(c), 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(HexScaledJacobian, a_frustum_scores_its_corner_value_by_hand) {
  // At corner 0 the edges are (a,0,0), (0,a,0), (d,d,h) with d = (a-b)/2:
  // a^2 h / (a a sqrt(2 d^2 + h^2)); the centre frame is a cuboid's (1).
  // test::frustum(4, 2, 3): 3 / sqrt(11).
  EXPECT_NEAR(hexa8_scaled_jacobian(test::frustum(4, 2, 3)), 3.0 / std::sqrt(11.0), 1e-14);
}

TEST(HexScaledJacobian, a_mirrored_cube_scores_minus_one_and_a_collapsed_edge_zero) {
  Hexa8Corners c = box(1, 1, 1);
  for (auto& p : c) p.z() = -p.z();
  EXPECT_NEAR(hexa8_scaled_jacobian(c), -1.0, 1e-15);
  Hexa8Corners collapsed = box(1, 1, 1);
  collapsed[1] = collapsed[0];
  EXPECT_EQ(hexa8_scaled_jacobian(collapsed), 0.0);
}

TEST(HexScaledJacobian, the_corner_determinant_is_that_of_the_trilinear_jacobian_at_the_corner) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  Hexa8Corners c = box(1, 1, 1);
  for (auto& p : c) p += Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
  double smallest = 1e300;
  for (const auto& rst : {Eigen::Vector3d(0, 0, 0), {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1},
                          {0, 1, 1}}) {
    smallest = std::min(smallest, hexa8_jacobian(c, rst).determinant());
  }
  EXPECT_NEAR(hexa8_min_corner_determinant(c), smallest, 1e-14);
  EXPECT_NEAR(hexa8_min_corner_determinant(box(2, 2, 2)), 8.0, 1e-14);
}

// VTK's vtkMeshQuality (Verdict inside) on the same hexahedra.
TEST(HexScaledJacobian, agrees_with_vtk_mesh_quality_on_distorted_hexahedra) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (python3-vtk9)");
  std::vector<Hexa8Corners> hexes = {box(1, 1, 1), test::frustum(4, 2, 3), box(2, 0.5, 1)};
  // A twisted hexahedron: the top face turned by 40 degrees, where the
  // centre's principal axes differ from every corner frame.
  Hexa8Corners twisted = test::frustum(2, 2, 1.5);
  const double angle = 40.0 * 3.14159265358979323846 / 180.0;
  for (int k = 4; k < 8; ++k) {
    const Eigen::Vector3d p = twisted[k];
    twisted[k] = {std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y(),
                  p.z()};
  }
  hexes.push_back(twisted);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  for (int n = 0; n < 12; ++n) {
    Hexa8Corners c = box(1, 1.5, 0.8);
    for (auto& p : c) p += Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
    hexes.push_back(c);
  }
  std::ostringstream script;
  script.precision(17);
  script << "import vtk\npoints = vtk.vtkPoints()\npoints.SetDataTypeToDouble()\ngrid = vtk.vtkUnstructuredGrid()\nhexes = [\n";
  for (const auto& c : hexes) {
    script << " [";
    for (const auto& p : c) script << "(" << p.x() << "," << p.y() << "," << p.z() << "),";
    script << "],\n";
  }
  script << "]\n"
            "for h in hexes:\n"
            "    ids = [points.InsertNextPoint(*p) for p in h]\n"
            "    grid.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, ids)\n"
            "grid.SetPoints(points)\n"
            "q = vtk.vtkMeshQuality()\nq.SetInputData(grid)\nq.SetHexQualityMeasureToScaledJacobian()\nq.Update()\n"
            "values = q.GetOutput().GetCellData().GetArray('Quality')\n"
            "print(' '.join(repr(values.GetValue(i)) for i in range(values.GetNumberOfTuples())))\n";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vakhum_hex_quality_vtk";
  std::filesystem::create_directories(folder);
  bool ok = false;
  const std::string out = test::run_python(folder, script.str(), ok);
  ASSERT_TRUE(ok) << out;
  std::istringstream values(out);
  for (std::size_t n = 0; n < hexes.size(); ++n) {
    double vtk_value = 0;
    ASSERT_TRUE(values >> vtk_value) << out;
    EXPECT_NEAR(hexa8_scaled_jacobian(hexes[n]), vtk_value, 1e-12) << "hexahedron " << n;
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace vakhum
