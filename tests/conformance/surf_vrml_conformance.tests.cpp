// Amira HyperSurface and VRML97 files from other projects
// (/work/shared/reference, see its SOURCES.md for origin and the expected
// counts, which come from readers other than ours). Skipped when the
// reference directory is absent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <set>

#include "../test_support/skip.h"
#include "../test_support/scratch.h"
#include "reference_dir.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/surf.h"
#include "vakhum/surface/vrml.h"

namespace vakhum {
namespace {

using test::reference_dir;

#define SKIP_WITHOUT_REFERENCE()                                                  \
  if (!std::filesystem::is_directory(reference_dir)) {                            \
    VAKHUM_SKIP_OR_FAIL("no reference data at " << reference_dir);                \
  }

struct SurfExpectation {
  const char* file;
  std::size_t vertices;
  std::size_t triangles;
  std::vector<std::size_t> triangles_per_patch;
  std::size_t distinct_inner_regions;
  std::vector<std::string> some_inner_regions;
  Eigen::Vector3d box_min, box_max;
};

std::ostream& operator<<(std::ostream& out, const SurfExpectation& e) { return out << e.file; }

// SOURCES.md rows for surf/*; boxes computed from the vertex lists.
std::vector<SurfExpectation> surf_expectations() {
  const Eigen::Vector3d one = Eigen::Vector3d::Ones();
  std::vector<std::size_t> jfrc2 = {346, 940, 112, 5,  52, 50, 46, 2,  152, 11,  5,  45, 5,   90, 359, 39, 47,
                                    14,  7,   41,  10, 12, 73, 115, 17, 6,  262, 952, 15, 118, 2,  64,  41, 35,
                                    151, 16,  35,  101, 351, 23, 33, 13, 17, 55, 25, 14, 76, 119, 1};
  return {
      {"nat_tetrahedron.surf", 4, 4, {4}, 1, {"Inside"}, -one, one},
      {"nat_tetrahedron-bin.surf", 4, 4, {4}, 1, {"Inside"}, -one, one},
      {"nat_tetrahedron-colbrace.surf", 4, 4, {4}, 1, {"Inside"}, -one, one},
      {"nat_tetrahedron-colswap.surf", 4, 4, {4}, 1, {"Inside"}, -one, one},
      {"nat_tetrahedron_nocol.surf", 4, 4, {4}, 1, {"Inside"}, -one, one},
      {"nat_malformed_labels.surf", 85, 166, {166}, 1, {"Interior"},
       {-40.659504, 92.864998, 54.360004}, {-23.390005, 106.759995, 65.670006}},
      {"nat_JFRC2_neuropils_almblh_ascii.surf", 2549, 5120, jfrc2, 19, {"LH_R", "AL_R", "GNG", "SCL_L"},
       {139.300735, 40.291401, 4.171981}, {492.081146, 195.547073, 128.494522}},
      {"ahds_full.surf", 6, 10, {3, 2, 3, 1, 1}, 3, {"Material1", "Material2", "Material3"}, {-1, -1, 0}, one},
      {"ahds_simple.surf", 11, 10, {7, 1, 2}, 2, {"Green", "Magenta"}, Eigen::Vector3d::Zero(), one},
      {"ahds_BinaryHyperSurface.surf", 326, 648, {648}, 1, {"LA"},
       {-0.02651682123541832, -0.004786168225109577, -0.023137027397751808},
       {0.034580063074827194, 0.03860125690698624, 0.02522026002407074}},
  };
}

Eigen::AlignedBox3d bounds(const TriMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.vertices) box.extend(p);
  return box;
}

class SurfReference : public ::testing::TestWithParam<SurfExpectation> {};

TEST_P(SurfReference, reads_the_counts_regions_and_box_that_sources_md_gives) {
  SKIP_WITHOUT_REFERENCE();
  const SurfExpectation& e = GetParam();
  const TriMesh mesh = read_surf(reference_dir / "surf" / e.file);
  EXPECT_EQ(mesh.vertices.size(), e.vertices);
  EXPECT_EQ(mesh.triangles.size(), e.triangles);
  ASSERT_EQ(mesh.patches.size(), e.triangles_per_patch.size());
  ASSERT_EQ(mesh.triangle_patch.size(), mesh.triangles.size());
  std::vector<std::size_t> per_patch(mesh.patches.size(), 0);
  for (const std::uint32_t p : mesh.triangle_patch) ++per_patch[p];
  EXPECT_EQ(per_patch, e.triangles_per_patch);
  std::set<std::string> inner;
  for (const MeshPatch& p : mesh.patches) inner.insert(p.inner_region);
  EXPECT_EQ(inner.size(), e.distinct_inner_regions);
  for (const std::string& region : e.some_inner_regions) EXPECT_EQ(inner.count(region), 1u) << region;
  // Index range (1, #V) in the file's 1-based numbering.
  std::uint32_t low = UINT32_MAX, high = 0;
  for (const auto& t : mesh.triangles) {
    low = std::min({low, t[0], t[1], t[2]});
    high = std::max({high, t[0], t[1], t[2]});
  }
  EXPECT_EQ(low + 1, 1u);
  EXPECT_EQ(high + 1, e.vertices);
  const Eigen::AlignedBox3d box = bounds(mesh);
  EXPECT_NEAR((box.min() - e.box_min).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.max() - e.box_max).norm(), 0.0, 1e-12);
}

TEST_P(SurfReference, survives_the_other_surf_encoding_and_vrml_unchanged) {
  SKIP_WITHOUT_REFERENCE();
  const ScratchDirectory dir;
  const TriMesh mesh = read_surf(reference_dir / "surf" / GetParam().file);
  // ASCII keeps every double; BINARY every float32 value.
  write_surf(mesh, dir / "a.surf", SurfEncoding::ascii);
  const TriMesh ascii = read_surf(dir / "a.surf");
  EXPECT_EQ(ascii.vertices, mesh.vertices);
  EXPECT_EQ(ascii.triangles, mesh.triangles);
  EXPECT_EQ(ascii.triangle_patch, mesh.triangle_patch);
  if (!mesh.amira_parameters.empty()) {  // else the writer lists the regions as materials
    EXPECT_EQ(ascii.amira_parameters, mesh.amira_parameters);
  }
  write_surf(mesh, dir / "b.surf", SurfEncoding::binary);
  const TriMesh binary = read_surf(dir / "b.surf");
  ASSERT_EQ(binary.vertices.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_EQ(binary.vertices[i], mesh.vertices[i].cast<float>().cast<double>());
  }
  EXPECT_EQ(binary.triangles, mesh.triangles);
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    EXPECT_EQ(binary.patches[p].inner_region, mesh.patches[p].inner_region);
    EXPECT_EQ(binary.patches[p].outer_region, mesh.patches[p].outer_region);
  }
  // SURF -> VRML -> SURF keeps the geometry.
  write_vrml(mesh, dir / "c.wrl");
  const TriMesh vrml = read_vrml(dir / "c.wrl");
  EXPECT_EQ(vrml.vertices, mesh.vertices);
  EXPECT_EQ(vrml.triangles, mesh.triangles);
  write_surf(vrml, dir / "d.surf", SurfEncoding::ascii);
  const TriMesh again = read_surf(dir / "d.surf");
  EXPECT_EQ(again.vertices, mesh.vertices);
  EXPECT_EQ(again.triangles, mesh.triangles);
  if (mesh.patches.size() > 1) {
    EXPECT_EQ(again.triangle_patch, mesh.triangle_patch);
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, SurfReference, ::testing::ValuesIn(surf_expectations()),
                         [](const auto& test_info) {
                           std::string name = test_info.param.file;
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

TEST(SurfReferenceMalformed, both_deliberately_broken_files_are_rejected_naming_the_file) {
  SKIP_WITHOUT_REFERENCE();
  const struct {
    const char* file;
    const char* message_part;
  } cases[] = {{"nat_tetrahedron_badtrianglenum.surf", "Triangles 1000000 declared"},
               {"nat_tetrahedron_notriangles.surf", "patch 1 has no Triangles section"}};
  for (const auto& c : cases) {
    const std::filesystem::path path = reference_dir / "surf" / c.file;
    try {
      read_surf(path);
      ADD_FAILURE() << c.file << ": expected a ParseError";
    } catch (const ParseError& error) {
      EXPECT_EQ(error.file(), path.string());
      EXPECT_EQ(std::string(error.what()).rfind(path.string() + ":", 0), 0u) << error.what();
      EXPECT_NE(std::string(error.what()).find(c.message_part), std::string::npos) << error.what();
    }
  }
}

// ALBA's importer test (albaOpImporterVRMLTest.cpp) expects 2 surfaces: a
// cone with bounds [-2, 2]^3 and a box with bounds [-1, 1]^3 of 6 faces.
TEST(VrmlReference, alba_cone_and_box_give_two_patches_with_their_bounds) {
  SKIP_WITHOUT_REFERENCE();
  const TriMesh mesh = read_vrml(reference_dir / "vrml" / "DatoTestVRMLImporter.wrl");
  ASSERT_EQ(mesh.patches.size(), 2u);
  ASSERT_EQ(mesh.triangle_patch.size(), mesh.triangles.size());
  Eigen::AlignedBox3d box[2];
  std::size_t count[2] = {0, 0};
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t p = mesh.triangle_patch[t];
    ++count[p];
    for (const std::uint32_t v : mesh.triangles[t]) box[p].extend(mesh.vertices[v]);
  }
  EXPECT_EQ(box[0].min(), Eigen::Vector3d(-2, -2, -2));
  EXPECT_EQ(box[0].max(), Eigen::Vector3d(2, 2, 2));
  EXPECT_EQ(box[1].min(), Eigen::Vector3d(-1, -1, -1));
  EXPECT_EQ(box[1].max(), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(count[1], 12u);  // 6 square faces, 2 triangles each
  // VRML -> SURF -> VRML keeps the geometry.
  const ScratchDirectory dir;
  write_surf(mesh, dir / "alba.surf", SurfEncoding::ascii);
  const TriMesh surf = read_surf(dir / "alba.surf");
  write_vrml(surf, dir / "alba.wrl");
  const TriMesh back = read_vrml(dir / "alba.wrl");
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_EQ(back.triangle_patch, mesh.triangle_patch);
}

}  // namespace
}  // namespace vakhum
