// isosurface against analytic truth (an ellipsoid with partial-volume HU in
// a rotated frame with 1 mm and 3 mm slices), against the combinatorial
// rules (closed, manifold, oriented on random volumes where every case
// occurs), and against VTK's vtkFlyingEdges3D and vtkMarchingCubes.
#include "vakhum/imaging/isosurface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <sstream>

#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "analytic_volume.h"
#include "python_check.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"

namespace vakhum {
namespace {

// A closed latitude-longitude tessellation of an ellipsoid, fine enough
// (chord error below 0.001 mm here) to stand for the analytic surface.
TriMesh uv_ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& axes, int rings, int segments) {
  TriMesh m;
  m.vertices.push_back(centre - Eigen::Vector3d(0, 0, axes.z()));
  for (int r = 1; r < rings; ++r) {
    const double theta = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * M_PI * s / segments;
      m.vertices.push_back(centre + Eigen::Vector3d(axes.x() * std::sin(theta) * std::cos(phi),
                                                    axes.y() * std::sin(theta) * std::sin(phi),
                                                    -axes.z() * std::cos(theta)));
    }
  }
  m.vertices.push_back(centre + Eigen::Vector3d(0, 0, axes.z()));
  const auto ring = [&](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
  const auto top = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int s = 0; s < segments; ++s) m.triangles.push_back({0, ring(1, s + 1), ring(1, s)});
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
    }
  }
  for (int s = 0; s < segments; ++s) m.triangles.push_back({ring(rings - 1, s), ring(rings - 1, s + 1), top});
  return m;
}

struct EllipsoidCase {
  Volume volume;
  Eigen::Vector3d centre, axes;
  double voxel_diagonal = 0;
};

// 18 x 14 x 28 mm semi-axes; slices 3 mm, then 1 mm through the middle,
// then 3 mm (guide Table 1); the grid turned 15 degrees about (1, 1, 0.3).
EllipsoidCase ellipsoid_case() {
  test::AnalyticGrid grid;
  grid.columns = 56;
  grid.rows = 52;
  grid.column_spacing = 1.1;
  grid.row_spacing = 0.9;
  test::add_slices(grid.slice_offsets, 10, 3.0);
  test::add_slices(grid.slice_offsets, 30, 1.0);
  test::add_slices(grid.slice_offsets, 8, 3.0);
  grid.direction = Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d(1, 1, 0.3).normalized()).toRotationMatrix();
  grid.origin = Eigen::Vector3d(-30, 20, 100);
  const Eigen::Vector3d middle(double(grid.columns) / 2 * grid.column_spacing, double(grid.rows) / 2 * grid.row_spacing,
                               grid.slice_offsets.back() / 2);
  EllipsoidCase c;
  c.centre = grid.origin + grid.direction * middle;
  c.axes = Eigen::Vector3d(18, 14, 28);
  const Eigen::Vector3d centre = c.centre, axes = c.axes;
  c.volume = test::analytic_volume(
      grid, [&](const Eigen::Vector3d& p) { return (p - centre).cwiseQuotient(axes).squaredNorm() <= 1.0; }, 1200, -100,
      4);
  c.voxel_diagonal = std::sqrt(1.1 * 1.1 + 0.9 * 0.9 + 3.0 * 3.0);
  return c;
}

TEST(Isosurface, ellipsoid_with_uneven_slices_is_within_a_voxel_of_the_analytic_surface) {
  const EllipsoidCase c = ellipsoid_case();
  const TriMesh mesh = isosurface(c.volume, 550);  // half way between -100 and 1200
  const MeshReport report = check_mesh(mesh);
  EXPECT_TRUE(report.watertight()) << report.boundary_edge_count << " boundary, " << report.non_manifold_edge_count
                                   << " non-manifold edges, " << report.self_intersection_count << " intersections, "
                                   << report.degenerate_triangle_count << " degenerate";
  EXPECT_EQ(report.component_count, 1u);
  EXPECT_EQ(report.unused_vertex_count, 0u);
  const double analytic = 4.0 / 3.0 * M_PI * c.axes.prod();
  EXPECT_GT(report.signed_volume, 0.0) << "normals must point to the lower HU, outward";
  EXPECT_NEAR(report.signed_volume / analytic, 1.0, 0.01);
  DistanceOptions options;
  options.samples = 200000;
  const SurfaceDistance d = surface_distance(mesh, uv_ellipsoid(c.centre, c.axes, 360, 720), options);
  EXPECT_LE(d.hausdorff, c.voxel_diagonal);  // the issue's goal
  EXPECT_LE(d.hausdorff, 0.5);               // what it does: well under a 1 mm voxel
  EXPECT_LE(d.mean, 0.1);
  std::cout << "ellipsoid: " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
            << " facets; Hausdorff " << d.hausdorff << " mm (voxel diagonal " << c.voxel_diagonal << "), mean "
            << d.mean << " mm; volume " << report.signed_volume / analytic - 1.0 << " relative\n";
}

TEST(Isosurface, output_is_the_same_for_any_thread_count) {
  const EllipsoidCase c = ellipsoid_case();
  const TriMesh one = isosurface(c.volume, 300.5, {.threads = 1});
  for (std::size_t threads : {2u, 3u, 7u}) {
    const TriMesh many = isosurface(c.volume, 300.5, {.threads = threads});
    ASSERT_EQ(one.vertices.size(), many.vertices.size());
    ASSERT_EQ(one.triangles, many.triangles);
    for (std::size_t i = 0; i < one.vertices.size(); ++i) ASSERT_EQ(one.vertices[i], many.vertices[i]);
  }
}

// Every voxel random: all 256 cases, with ambiguous faces everywhere, and
// many voxels exactly at the threshold.
TEST(Isosurface, random_volumes_give_closed_manifold_oriented_surfaces) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Volume v;
    v.columns = 23;
    v.rows = 19;
    v.slices = 17;
    v.column_spacing = 0.7;
    v.row_spacing = 1.3;
    test::add_slices(v.slice_offsets, 9, 1.0);
    test::add_slices(v.slice_offsets, 8, 2.5);
    v.voxels.resize(v.columns * v.rows * v.slices);
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> hu(-3, 3);
    for (auto& x : v.voxels) x = static_cast<std::int16_t>(hu(random));
    const TriMesh mesh = isosurface(v, 0.0);
    const MeshReport report = check_mesh(mesh, {.max_self_intersections = 0});
    EXPECT_TRUE(report.closed()) << seed;
    EXPECT_TRUE(report.manifold()) << seed << ": " << report.non_manifold_edge_count << " edges, "
                                   << report.non_manifold_vertex_count << " vertices";
    EXPECT_TRUE(report.consistently_oriented()) << seed;
    EXPECT_EQ(report.degenerate_triangle_count, 0u) << seed;
    EXPECT_EQ(report.duplicate_triangle_count, 0u) << seed;
    EXPECT_EQ(report.self_intersection_count, 0u) << seed;
    EXPECT_EQ(report.unused_vertex_count, 0u) << seed;
    EXPECT_GT(report.signed_volume, 0.0) << seed;
  }
}

// A volume that is bone everywhere: the padding caps it one voxel out, at
// the crossing between the border voxels and the air, in the CT frame.
TEST(Isosurface, the_border_is_capped_in_the_ct_frame) {
  Volume v;
  v.columns = 6;
  v.rows = 5;
  v.slices = 4;
  v.column_spacing = 0.5;
  v.row_spacing = 0.75;
  v.slice_offsets = {0.0, 1.0, 4.0, 7.0};
  v.origin = Eigen::Vector3d(10, -20, 30);
  v.voxels.assign(v.columns * v.rows * v.slices, 1000);
  const TriMesh mesh = isosurface(v, 0.0);
  const MeshReport report = check_mesh(mesh);
  EXPECT_TRUE(report.watertight());
  const double t = 1000.0 / (1000.0 - outside_hu);  // fraction of a step beyond the border centres
  const Eigen::Vector3d lo = v.origin - t * Eigen::Vector3d(0.5, 0.75, 1.0);
  const Eigen::Vector3d hi = v.origin + Eigen::Vector3d(5 * 0.5, 4 * 0.75, 7.0) + t * Eigen::Vector3d(0.5, 0.75, 3.0);
  EXPECT_LT((report.bounding_box.min() - lo).norm(), 1e-9);
  EXPECT_LT((report.bounding_box.max() - hi).norm(), 1e-9);
}

// A grid whose axes are mirrored (direction of determinant -1, as a file
// may give): the facets still face the lower HU.
TEST(Isosurface, a_mirrored_grid_keeps_the_normals_outward) {
  EllipsoidCase c = ellipsoid_case();
  c.volume.direction.col(2) = -c.volume.direction.col(2);
  const MeshReport report = check_mesh(isosurface(c.volume, 550));
  EXPECT_TRUE(report.consistently_oriented() && report.closed());
  EXPECT_NEAR(report.signed_volume / (4.0 / 3.0 * M_PI * c.axes.prod()), 1.0, 0.01);
}

TEST(Isosurface, refuses_a_threshold_at_or_below_the_air_padding) {
  const EllipsoidCase c = ellipsoid_case();
  EXPECT_THROW(isosurface(c.volume, outside_hu), InputError);
  EXPECT_TRUE(isosurface(c.volume, 5000).triangles.empty());
}

// Peer: VTK on the same volume (uniform slices, identity direction: VTK 9.1
// image data has neither). Both put one vertex on each crossing edge by
// linear interpolation, so the vertex counts must agree exactly; area and
// volume differ only where the case tables triangulate differently.
TEST(Isosurface, agrees_with_vtk_flying_edges_and_marching_cubes) {
  if (!test::python_has("vtkmodules.vtkFiltersCore")) VAKHUM_SKIP_OR_FAIL("python3-vtk9 is not installed");
  test::AnalyticGrid grid;
  grid.columns = 64;
  grid.rows = 60;
  grid.column_spacing = 0.8;
  grid.row_spacing = 0.9;
  test::add_slices(grid.slice_offsets, 50, 1.25);
  grid.origin = Eigen::Vector3d(-25, -30, 40);
  const Eigen::Vector3d centre(0.5, -3, 70);
  const Volume volume = test::analytic_volume(
      grid,
      [&](const Eigen::Vector3d& p) {
        const Eigen::Vector3d q = p - centre;
        return q.norm() <= 20 || (q - Eigen::Vector3d(12, 8, -5)).norm() <= 9;  // a ball with a knob
      },
      1000, -50, 3, 20.0, 7);
  ScratchDirectory scratch;
  write_nrrd(volume, scratch / "v.nrrd");
  const double threshold = 400.5;
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
from vtkmodules.vtkIOImage import vtkNrrdReader
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkMarchingCubes, vtkMassProperties
r = vtkNrrdReader()
r.SetFileName(")" + (scratch / "v.nrrd").string() + R"(")
r.Update()
for f in (vtkFlyingEdges3D(), vtkMarchingCubes()):
    f.SetInputConnection(r.GetOutputPort())
    f.SetValue(0, )" + std::to_string(threshold) + R"()
    f.ComputeNormalsOff()
    f.Update()
    m = vtkMassProperties()
    m.SetInputData(f.GetOutput())
    m.Update()
    print(f.GetOutput().GetNumberOfPoints(), f.GetOutput().GetNumberOfCells(), repr(m.GetSurfaceArea()), repr(m.GetVolume()),
          " ".join(repr(b) for b in f.GetOutput().GetBounds()))
)",
                                          ok);
  ASSERT_TRUE(ok) << out;
  const TriMesh mesh = isosurface(volume, threshold);
  const MeshReport report = check_mesh(mesh);
  EXPECT_TRUE(report.watertight());
  std::istringstream lines(out);
  for (const char* peer : {"vtkFlyingEdges3D", "vtkMarchingCubes"}) {
    std::size_t points = 0, cells = 0;
    double area = 0, vol = 0;
    double bounds[6];
    lines >> points >> cells >> area >> vol;
    for (double& b : bounds) lines >> b;
    ASSERT_TRUE(lines) << out;
    EXPECT_EQ(mesh.vertices.size(), points) << peer;
    EXPECT_NEAR(report.area / area, 1.0, 0.01) << peer;
    EXPECT_NEAR(report.signed_volume / vol, 1.0, 0.01) << peer;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(report.bounding_box.min()[a], bounds[2 * a], 1e-3) << peer;
      EXPECT_NEAR(report.bounding_box.max()[a], bounds[2 * a + 1], 1e-3) << peer;
    }
    std::cout << peer << ": " << points << " points, " << cells << " facets, area " << area << " (vakhum "
              << report.area << "), volume " << vol << " (vakhum " << report.signed_volume << ")\n";
  }
}

}  // namespace
}  // namespace vakhum
