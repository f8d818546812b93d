// decimate on the real bone models of ../shared/reference (SOURCES.md
// there), to the medium and small facet counts of Table 2 (typed into
// tests/data/table2.tsv): each result has the Table 2 count, is closed,
// manifold and consistently oriented, keeps its components and its Euler
// characteristic, and stays within a bound of the full model fixed by the
// element size (symmetric Hausdorff distance, printed and recorded as test
// properties). Skipped when ../shared/reference is absent (a failure with
// CI=true).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../test_support/guide_data.h"
#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/surface/decimate.h"
#include "vakhum/surface/decimate_shells.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/mesh_topology.h"
#include "vakhum/surface/model_resolution.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {

using test::reference_dir;

struct Case {
  const char* path;  // under reference_dir
  const char* bone;  // the Table 2 row, as the guide prints it
  ModelResolution resolution;
};

const Case cases[] = {
    {"bones/vakhum_s6/femur_r.stl", "Femur", ModelResolution::medium},
    {"bones/vakhum_s6/femur_r.stl", "Femur", ModelResolution::small},
    {"bones/vakhum_s6/tibia_r.stl", "Tibia", ModelResolution::medium},
    {"bones/vakhum_s6/tibia_r.stl", "Tibia", ModelResolution::small},
    {"bones/vakhum_s6/patella_r.stl", "Patella", ModelResolution::medium},
    {"bones/vakhum_s6/patella_r.stl", "Patella", ModelResolution::small},
    {"bones/vakhum_s6/talus_r.stl", "Talus", ModelResolution::medium},
    {"bones/vakhum_s6/talus_r.stl", "Talus", ModelResolution::small},
    {"bones/tlem2/femur_r.stl", "Femur", ModelResolution::medium},  // 75486 facets, below 85000: copied
    {"bones/tlem2/femur_r.stl", "Femur", ModelResolution::small},
};

/// Table 2's facet count of `bone` at `resolution` (tests/data/table2.tsv).
std::size_t table2_facets(const char* bone, ModelResolution resolution) {
  const test::Table2Row row = test::table2_row(bone);
  return resolution == ModelResolution::medium ? row.medium : row.small;
}

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return area;
}

// The distance bound, from the element size alone (never from a measured
// distance). With N facets on the full model's area A, a facet is on average
// the equilateral triangle of side h = sqrt(4 A / (sqrt(3) N)). A surface of
// curvature radius rho approximated by elements of size h deviates from them
// by the sagitta of a chord h, rho - sqrt(rho^2 - h^2 / 4) ~ h^2 / (8 rho).
// These models were reconstructed from CT slices 1 mm apart at the joints
// (guide Table 1), so no feature they hold is sharper than rho = 1 mm; and a
// feature smaller than the elements is cut off, not pushed further out, so
// the deviation is at most h / 2 (the sagitta of a half circle of diameter
// h). Bound: min(h / 2, h^2 / (8 rho)), rho = 1 mm. For the S6 femur, medium
// (85000 facets, h = 1.24 mm) gives 0.19 mm, small (3000, h = 6.6 mm)
// 3.3 mm. A result that has the full model's facets is the model itself: 0.
double hausdorff_bound_mm(const TriMesh& full, std::size_t facets) {
  if (facets >= full.triangles.size()) return 1e-9;
  constexpr double rho = 1.0;  // mm
  const double h = std::sqrt(4.0 * surface_area(full) / (std::sqrt(3.0) * static_cast<double>(facets)));
  return std::min(h / 2.0, h * h / (8.0 * rho));
}

long euler_characteristic(const TriMesh& mesh) {
  return static_cast<long>(mesh.vertices.size()) - static_cast<long>(mesh_edges(mesh).edges.size()) +
         static_cast<long>(mesh.triangles.size());
}

class BoneDecimation : public testing::TestWithParam<Case> {};

TEST_P(BoneDecimation, a_bone_at_a_table_2_resolution_stays_closed_manifold_and_near_the_full_model) {
  const Case& c = GetParam();
  const std::filesystem::path path = reference_dir / c.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh full = read_stl(path);
  const std::size_t target = table2_facets(c.bone, c.resolution);
  ASSERT_GT(target, 0u) << c.bone << ": Table 2 gives no " << to_string(c.resolution) << " model";
  const std::string stem = std::filesystem::path(c.path).stem().string();  // "femur_r"
  EXPECT_EQ(model_resolution_facets(stem, c.resolution), target) << "the library's Table 2 row for " << stem;
  DecimateOptions options;
  options.target_facets = target;
  const DecimateResult result = decimate(full, options);
  const TriMesh& mesh = result.mesh;

  EXPECT_TRUE(result.target_reached);
  const std::size_t expected = std::min(target, full.triangles.size());
  EXPECT_LE(mesh.triangles.size(), expected);
  EXPECT_GE(mesh.triangles.size(), expected - expected / 100);  // within 1 % ("slight differences", Table 2)

  const MeshReport before = check_mesh(full);
  const MeshReport after = check_mesh(mesh);
  EXPECT_TRUE(after.closed()) << after.boundary_edge_count << " boundary edges";
  EXPECT_TRUE(after.manifold());
  EXPECT_TRUE(after.consistently_oriented()) << after.misoriented_edge_count << " misoriented edges";
  EXPECT_EQ(after.degenerate_triangle_count, 0u);
  EXPECT_EQ(after.duplicate_triangle_count, 0u);
  EXPECT_EQ(after.component_count, before.component_count);
  EXPECT_EQ(euler_characteristic(mesh), euler_characteristic(full));
  EXPECT_NEAR(after.signed_volume, before.signed_volume, 0.02 * before.signed_volume);

  DistanceOptions distance_options;
  distance_options.samples = 200000;
  const SurfaceDistance d = surface_distance(full, mesh, distance_options);
  const double bound = hausdorff_bound_mm(full, expected);
  RecordProperty("facets", std::to_string(mesh.triangles.size()));
  RecordProperty("hausdorff_bound_mm", std::to_string(bound));
  RecordProperty("hausdorff_mm", std::to_string(d.hausdorff));
  RecordProperty("rms_mm", std::to_string(d.rms));
  RecordProperty("self_intersections", std::to_string(after.self_intersection_count));
  std::printf("  %s %s: %zu -> %zu facets, Hausdorff %.4f mm (bound %.4f), RMS %.4f mm, %zu self-intersecting pairs\n",
              c.path, std::string(to_string(c.resolution)).c_str(), full.triangles.size(), mesh.triangles.size(),
              d.hausdorff, bound, d.rms, after.self_intersection_count);
  EXPECT_LE(d.hausdorff, bound);
}

// An independent self-intersection count for the cross-check: facet pairs
// that share no vertex and meet, found by brute force over the cells of a
// uniform grid (every pair of facets whose boxes share a cell), each pair
// tested by whether an edge of one crosses the other (signed volumes, and a
// 2D test for an edge in the other's plane: models segmented from CT slices
// have facets in the slice planes). Pairs that share a vertex are left out, so this is a lower bound
// of check_mesh's count, and equal to it when no such pair meets.
double orient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a);
}

// 2D: whether segments pq and ab meet (endpoints included).
double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

bool on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_meet_2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b) {
  const double d1 = cross2(a, b, p), d2 = cross2(a, b, q), d3 = cross2(p, q, a), d4 = cross2(p, q, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(p, a, b)) || (d2 == 0 && on_segment(q, a, b)) || (d3 == 0 && on_segment(a, p, q)) ||
         (d4 == 0 && on_segment(b, p, q));
}

bool segment_meets_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double sp = orient(a, b, c, p), sq = orient(a, b, c, q);
  if ((sp > 0 && sq > 0) || (sp < 0 && sq < 0)) return false;
  if (sp == 0 && sq == 0) {  // in the triangle's plane (segmented data has such facets): a 2D test
    const Eigen::Vector3d n = (b - a).cross(c - a).cwiseAbs();
    const int drop = n.x() >= n.y() && n.x() >= n.z() ? 0 : n.y() >= n.z() ? 1 : 2;
    const auto flat = [drop](const Eigen::Vector3d& x) {
      return Eigen::Vector2d(x[(drop + 1) % 3], x[(drop + 2) % 3]);
    };
    const Eigen::Vector2d p2 = flat(p), q2 = flat(q), a2 = flat(a), b2 = flat(b), c2 = flat(c);
    const double s1 = cross2(a2, b2, p2), s2 = cross2(b2, c2, p2), s3 = cross2(c2, a2, p2);
    const bool inside = (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
    return inside || segments_meet_2d(p2, q2, a2, b2) || segments_meet_2d(p2, q2, b2, c2) ||
           segments_meet_2d(p2, q2, c2, a2);
  }
  const double s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

std::size_t brute_force_crossings(const TriMesh& mesh) {
  Eigen::AlignedBox3d all;
  for (const auto& v : mesh.vertices) all.extend(v);
  const double cell = 4.0 * std::sqrt(surface_area(mesh) / static_cast<double>(mesh.triangles.size()));
  std::map<std::array<long, 3>, std::vector<std::uint32_t>> grid;
  std::vector<Eigen::AlignedBox3d> boxes(mesh.triangles.size());
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    for (const auto v : mesh.triangles[f]) boxes[f].extend(mesh.vertices[v]);
    const Eigen::Vector3d lo = (boxes[f].min() - all.min()) / cell, hi = (boxes[f].max() - all.min()) / cell;
    for (long x = long(lo.x()); x <= long(hi.x()); ++x)
      for (long y = long(lo.y()); y <= long(hi.y()); ++y)
        for (long z = long(lo.z()); z <= long(hi.z()); ++z) grid[{x, y, z}].push_back(f);
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (const auto& [key, facets] : grid) {
    for (std::size_t i = 0; i < facets.size(); ++i) {
      for (std::size_t j = i + 1; j < facets.size(); ++j) {
        const auto& ti = mesh.triangles[facets[i]];
        const auto& tj = mesh.triangles[facets[j]];
        if (!boxes[facets[i]].intersects(boxes[facets[j]])) continue;
        if (std::any_of(ti.begin(), ti.end(), [&](auto v) { return std::count(tj.begin(), tj.end(), v) > 0; })) continue;
        const auto& v = mesh.vertices;
        bool meet = false;
        for (int k = 0; k < 3 && !meet; ++k) {
          meet = segment_meets_triangle(v[ti[k]], v[ti[(k + 1) % 3]], v[tj[0]], v[tj[1]], v[tj[2]]) ||
                 segment_meets_triangle(v[tj[k]], v[tj[(k + 1) % 3]], v[ti[0]], v[ti[1]], v[ti[2]]);
        }
        if (meet) pairs.emplace_back(std::min(facets[i], facets[j]), std::max(facets[i], facets[j]));

      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return static_cast<std::size_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

// The S6 tibia file holds the tibia and the fibula: `mesh decimate
// --resolution` decimates it shell by shell (decimate_shells) to Table 2's
// Tibia count. No facet of the result may cross another.
TEST(TibiaDecimation, medium_and_small_results_have_no_self_intersections) {
  const std::filesystem::path path = reference_dir / "bones/vakhum_s6/tibia_r.stl";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const TriMesh full = read_stl(path);
  bool cross_checked = false;
  for (const ModelResolution resolution : {ModelResolution::medium, ModelResolution::small}) {
    SCOPED_TRACE(std::string(to_string(resolution)));
    const std::vector<ShellTarget> targets = shell_targets(full, table2_facets("Tibia", resolution), resolution);
    const ShellDecimation decimation = decimate_shells(full, targets, DecimateOptions{});
    const TriMesh& mesh = decimation.result.mesh;
    MeshCheckOptions all;
    all.max_self_intersections = 0;
    const MeshReport report = check_mesh(mesh, all);
    EXPECT_EQ(report.self_intersection_count, 0u);
    EXPECT_TRUE(report.watertight());
    EXPECT_EQ(brute_force_crossings(mesh), 0u);
    if (cross_checked) continue;
    // The cross-check of the two counts where there is something to find: the
    // result and a copy of it moved by a fraction of a facet, whose facets
    // cross the original's and share no vertex with them.
    TriMesh doubled = mesh;
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const auto& v : mesh.vertices) doubled.vertices.push_back(v + Eigen::Vector3d(0.31, 0.17, 0.05));
    for (const auto& t : mesh.triangles) doubled.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    doubled.triangle_patch.clear();
    const std::size_t ours = check_mesh(doubled, all).self_intersection_count;
    EXPECT_GT(ours, 1000u);
    EXPECT_EQ(ours, brute_force_crossings(doubled));
    cross_checked = true;
  }
}

INSTANTIATE_TEST_SUITE_P(ReferenceBones, BoneDecimation, testing::ValuesIn(cases), [](const auto& test) {
  std::string name = std::string(test.param.path) + "_" + std::string(to_string(test.param.resolution));
  name = name.substr(name.find('/') + 1);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

}  // namespace
}  // namespace vakhum
