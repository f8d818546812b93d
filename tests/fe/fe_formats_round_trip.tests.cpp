// Every FE writer read back by its reader (write -> read -> compare), and
// conversions between the formats: ids, types, connectivity, materials and
// coordinates (bit-exact where the format keeps 17 digits: ANSYS APDL,
// Abaqus, VTU; NASTRAN large field where the shortest form fits 16 columns).
#include <gtest/gtest.h>

#include "fe_test_meshes.h"
#include "../test_support/scratch.h"
#include "fe_test_support.h"
#include "vakhum/fe/abaqus_inp.h"
#include "vakhum/fe/ansys_apdl.h"
#include "vakhum/fe/ansys_cdb.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/nastran.h"
#include "vakhum/fe/patran_neutral.h"
#include "vakhum/fe/vtu.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

struct Case {
  const char* file;
  double tolerance;  // relative, 0 for bit-exact
  bool property;     // the format keeps FeElement::property apart from the material
  bool pyramid13;    // the format has a 13-node pyramid
};

class FeRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(FeRoundTrip, a_written_solid_mesh_reads_back_with_its_ids_types_nodes_and_materials) {
  const Case& c = GetParam();
  const ScratchDirectory scratch;
  const FeMesh mesh = test::solid_test_mesh(c.pyramid13);
  write_fe_mesh(mesh, scratch / c.file);
  const FeMesh back = read_fe_mesh(scratch / c.file);
  test::expect_same_mesh(mesh, back, c.tolerance, c.property);
}

TEST_P(FeRoundTrip, a_written_surface_mesh_reads_back_where_the_format_holds_surfaces) {
  const Case& c = GetParam();
  const ScratchDirectory scratch;
  const FeMesh mesh = test::surface_test_mesh();
  if (std::string(c.file) == "mesh.bdf") {  // the NASTRAN writer has cards for the solids only: it refuses
    EXPECT_THROW(write_fe_mesh(mesh, scratch / c.file), InputError);
    EXPECT_FALSE(std::filesystem::exists(scratch / c.file));
    return;
  }
  write_fe_mesh(mesh, scratch / c.file);
  test::expect_same_mesh(mesh, read_fe_mesh(scratch / c.file), c.tolerance, c.property);
}

TEST_P(FeRoundTrip, the_title_survives_where_the_format_has_one) {
  const Case& c = GetParam();
  const ScratchDirectory scratch;
  const FeMesh mesh = test::solid_test_mesh(c.pyramid13);
  write_fe_mesh(mesh, scratch / c.file);
  // NASTRAN bulk data and VTU have no title field: it is written as a comment, not read back.
  const bool kept = std::string(c.file) != "mesh.bdf" && std::string(c.file) != "mesh.vtu";
  EXPECT_EQ(read_fe_mesh(scratch / c.file).title, kept ? mesh.title : "");
  EXPECT_NE(read_file(scratch / c.file).find(mesh.title), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Formats, FeRoundTrip,
                         ::testing::Values(Case{"mesh.neu", 1e-9, false, true}, Case{"mesh.bdf", 1e-13, false, true},
                                           Case{"mesh.ans", 0, true, true}, Case{"mesh.cdb", 1e-13, true, true},
                                           Case{"mesh.inp", 0, false, false}, Case{"mesh.vtu", 0, true, true}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(param.param.file).substr(5);
                         });

TEST(FeRoundTrip, nastran_large_field_keeps_every_coordinate_whose_shortest_form_fits_16_columns) {
  const ScratchDirectory scratch;
  FeMesh mesh = test::solid_test_mesh();
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) mesh.nodes[n] = Eigen::Vector3d(0.125 * double(n), -1.5e-3, 123.456789012);
  mesh.materials[1].youngs_modulus = 1234.5;
  write_nastran(mesh, scratch / "exact.bdf");
  test::expect_same_mesh(mesh, read_nastran(scratch / "exact.bdf"), 0, false);
}

TEST(FeRoundTrip, nastran_small_field_rounds_to_eight_columns) {
  const ScratchDirectory scratch;
  const FeMesh mesh = test::solid_test_mesh();
  write_nastran(mesh, scratch / "small.bdf", NastranField::small);
  test::expect_same_mesh(mesh, read_nastran(scratch / "small.bdf"), 1e-4, false);
}

TEST(FeRoundTrip, conversions_through_every_format_keep_ids_and_coordinates) {
  const ScratchDirectory scratch;
  FeMesh mesh = test::solid_test_mesh(false);
  // NASTRAN -> Abaqus -> ANSYS APDL -> VTU -> CDB -> Patran -> NASTRAN
  const char* chain[] = {"a.bdf", "b.inp", "c.ans", "d.vtu", "e.cdb", "f.neu", "g.bdf"};
  FeMesh current = mesh;
  for (const char* file : chain) {
    SCOPED_TRACE(file);
    write_fe_mesh(current, scratch / file);
    current = read_fe_mesh(scratch / file);
    test::expect_same_mesh(mesh, current, 1e-9, false);
  }
}

TEST(FeRoundTrip, a_missing_mid_side_node_survives_the_ansys_formats_and_is_refused_by_the_others) {
  const ScratchDirectory scratch;
  FeMesh mesh = test::solid_test_mesh();
  mesh.elements[4].nodes[9] = FeElement::missing_node;  // the tetra10
  for (const char* file : {"m.ans", "m.cdb"}) {
    write_fe_mesh(mesh, scratch / file);
    test::expect_same_mesh(mesh, read_fe_mesh(scratch / file), 1e-13, true);
  }
  for (const char* file : {"m.neu", "m.inp", "m.vtu"}) {
    EXPECT_THROW(write_fe_mesh(mesh, scratch / file), InputError) << file;
    EXPECT_FALSE(std::filesystem::exists(scratch / file)) << file;
  }
}

TEST(FeRoundTrip, an_element_without_material_after_one_with_keeps_none_in_the_ansys_formats) {
  const ScratchDirectory scratch;
  FeMesh mesh = test::solid_test_mesh();
  mesh.elements[1].material = 0;
  for (const char* file : {"m.ans", "m.cdb"}) {
    write_fe_mesh(mesh, scratch / file);
    test::expect_same_mesh(mesh, read_fe_mesh(scratch / file), 1e-13, true);
  }
}

TEST(FeRoundTrip, kept_cards_go_back_into_the_format_they_came_from) {
  const ScratchDirectory scratch;
  FeMesh mesh = test::solid_test_mesh();
  mesh.extras.push_back({"nastran", "SPC1     1       123     101     104\n"});
  mesh.extras.push_back({"abaqus", "*Nset, nset=FIXED\n101, 104\n"});
  write_nastran(mesh, scratch / "k.bdf");
  const FeMesh back = read_nastran(scratch / "k.bdf");
  ASSERT_EQ(back.extras.size(), 2u);  // the writer's BEGIN BULK, the SPC1
  EXPECT_EQ(back.extras[0].text, "BEGIN BULK\n");
  EXPECT_EQ(back.extras[1].format, "nastran");
  EXPECT_EQ(back.extras[1].text, "SPC1     1       123     101     104\n");
  write_nastran(back, scratch / "again.bdf");  // no second BEGIN BULK
  EXPECT_EQ(read_nastran(scratch / "again.bdf").extras.size(), 2u);
}

}  // namespace
}  // namespace vakhum
