// Small decks typed from the format specifications (docs/fe-formats.md),
// and the errors each reader gives: file, line, what was expected.
#include <gtest/gtest.h>

#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "fe_test_support.h"
#include "vakhum/fe/abaqus_inp.h"
#include "vakhum/fe/ansys_apdl.h"
#include "vakhum/fe/ansys_cdb.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/nastran.h"
#include "vakhum/fe/patran_neutral.h"
#include "vakhum/fe/vtu.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

std::size_t index_of(const FeMesh& mesh, std::int64_t id) {
  return static_cast<std::size_t>(std::find(mesh.node_ids.begin(), mesh.node_ids.end(), id) - mesh.node_ids.begin());
}

// ---- NASTRAN -------------------------------------------------------------------

TEST(NastranDeck, reads_small_large_and_free_field_with_implicit_exponents_and_continuations) {
  const ScratchDirectory scratch;
  const auto path = scratch.write("deck.bdf",
                                  "SOL 101\n"
                                  "CEND\n"
                                  "TITLE = femur test\n"
                                  "BEGIN BULK\n"
                                  "$ a comment\n"
                                  "GRID           1              0.      0.      0.\n"
                                  "GRID*                  2               0 1.2345678901234          -2.5-3+\n"
                                  "*       3.0+2\n"
                                  "GRID,3,,1.,1.,-1.5-3\n"
                                  "GRID\t4\t\t0.\t1.\t0.\n"
                                  "GRID           5              0.      0.      1.\n"
                                  "GRID           6              1.      0.      1.\n"
                                  "GRID           7              1.      1.      1.\n"
                                  "GRID           8              0.      1.      1.\n"
                                  "CTETRA   10      7       1       2       3       5\n"
                                  "CHEXA    11      7       1       2       3       4       5       6\n"
                                  "         7       8\n"
                                  "PSOLID   7       3\n"
                                  "MAT1     3      2.9+7           .32     .283\n"
                                  "PARAM    POST    -1\n"
                                  "ENDDATA\n"
                                  "text after ENDDATA is not read\n");
  const FeMesh mesh = read_nastran(path);
  EXPECT_EQ(mesh.title, "femur test");
  ASSERT_EQ(mesh.nodes.size(), 8u);
  EXPECT_EQ(mesh.nodes[1], Eigen::Vector3d(1.2345678901234, -2.5e-3, 300.0));
  EXPECT_EQ(mesh.nodes[2], Eigen::Vector3d(1.0, 1.0, -1.5e-3));
  EXPECT_EQ(mesh.nodes[3], Eigen::Vector3d(0.0, 1.0, 0.0));  // tabs expand to 8 columns
  ASSERT_EQ(mesh.elements.size(), 2u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra4);
  EXPECT_EQ(mesh.elements[0].material, 3);
  EXPECT_EQ(mesh.elements[0].property, 7);
  EXPECT_EQ(mesh.elements[1].type, ElementType::hexa8);
  EXPECT_EQ(mesh.elements[1].nodes, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].youngs_modulus, 2.9e7);
  EXPECT_EQ(mesh.materials[0].poisson_ratio, 0.32);
  EXPECT_EQ(mesh.materials[0].density, 0.283);
  ASSERT_EQ(mesh.extras.size(), 2u);  // the executive and case control, PARAM
  EXPECT_EQ(mesh.extras[1].text, "PARAM    POST    -1\n");
}

TEST(NastranDeck, reads_the_quadratic_hexahedron_in_vtk_order) {
  const ScratchDirectory scratch;
  std::string deck = "BEGIN BULK\n";
  for (int n = 1; n <= 20; ++n) deck += "GRID    " + std::string(8 - std::to_string(n).size(), ' ') + std::to_string(n) + "        0.      0.      0.\n";
  deck += "CHEXA    1       1       1       2       3       4       5       6\n"
          "+       7       8       9       10      11      12      13      14\n"
          "+       15      16      17      18      19      20\n";
  const FeMesh mesh = read_nastran(scratch.write("hex20.bdf", deck));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::hexa20);
  // G9-G12 bottom edges, G13-G16 vertical, G17-G20 top -> VTK bottom, top, vertical
  EXPECT_EQ(mesh.elements[0].nodes,
            (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15}));
}

TEST(NastranDeck, follows_include_relative_to_the_including_file) {
  const ScratchDirectory scratch;
  std::filesystem::create_directories(scratch / "sub");
  scratch.write("sub/nodes.inc", "GRID     1              0.      0.      0.\nINCLUDE 'more.inc'\n");
  scratch.write("sub/more.inc", "GRID     2              1.      0.      0.\n");
  const auto path = scratch.write("main.bdf", "BEGIN BULK\nINCLUDE 'sub/nodes.inc'\nGRID     3              0.      1.      0.\nENDDATA\n");
  const FeMesh mesh = read_nastran(path);
  EXPECT_EQ(mesh.node_ids, (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(NastranDeck, an_include_cycle_is_a_parse_error_at_the_include) {
  const ScratchDirectory scratch;
  scratch.write("a.inc", "INCLUDE 'b.inc'\n");
  const auto b = scratch.write("b.inc", "GRID     1              0.      0.      0.\nINCLUDE 'a.inc'\n");
  const auto path = scratch.write("main.bdf", "INCLUDE 'a.inc'\n");
  test::expect_parse_error([&] { read_nastran(path); }, b, 2, "includes itself");
}

TEST(NastranDeck, errors_name_the_file_the_line_and_the_field) {
  const ScratchDirectory scratch;
  const auto bad_real = scratch.write("r.bdf", "BEGIN BULK\nGRID     1              0.      x.5     0.\n");
  test::expect_parse_error([&] { read_nastran(bad_real); }, bad_real, 2, "field 5 (X) is 'x.5', expected a real");
  const auto frame = scratch.write("f.bdf", "GRID     1       2      0.      0.      0.\n");
  test::expect_parse_error([&] { read_nastran(frame); }, frame, 1, "CP is not 0");
  const auto node = scratch.write("n.bdf", "GRID     1              0.      0.      0.\nCTETRA   1       1       1       2       3       4\n");
  test::expect_parse_error([&] { read_nastran(node); }, node, 2, "node 2 is 2, expected the id of a node");
  const auto count = scratch.write("c.bdf", "CTETRA   1       1       1       2       3\n");
  test::expect_parse_error([&] { read_nastran(count); }, count, 1, "3 nodes, expected 4 or 10");
  const auto lone = scratch.write("l.bdf", "+       1       2\n");
  test::expect_parse_error([&] { read_nastran(lone); }, lone, 1, "continuation card with no card before it");
}

// ---- Patran ----------------------------------------------------------------------

TEST(PatranDeck, reads_abutting_fields_by_column_and_bonemat_one_line_elements) {
  const ScratchDirectory scratch;
  std::string deck =
      "25       0       0       1       0       0       0       0       0\n"
      "hand-written deck\n"
      "26       0       0       1       5       1       1       0       0\n"
      "01-Jan-70   00:00:00         2.5\n";
  const char* coordinates[] = {"-1.234567890E+01-2.000000000E+00 3.000000000E+00",  // abutting, as HyperMesh writes
                               " 1.000000000E+00 0.000000000E+00 0.000000000E+00",
                               " 0.000000000E+00 1.000000000E+00 0.000000000E+00",
                               " 0.000000000E+00 0.000000000E+00 1.000000000E+00",
                               " 1.000000000E+00 1.000000000E+00 1.000000000E+00"};
  for (int n = 0; n < 5; ++n) {
    deck += " 1" + std::string(7, ' ') + std::to_string(n + 1) + "       0       2       0       0       0       0       0\n";
    deck += std::string(coordinates[n]) + "\n1G       6       0       0  000000\n";
  }
  deck += " 2       9       5       2       0       0       0       0       0\n"
          "       4       0       2       0 0.000000000E+00 0.000000000E+00 0.000000000E+00\n"
          "       1       2       3       4\n";
  deck += " 3       2       1      20       0       0       0       0       0\n";
  for (int card = 0; card < 19; ++card) {
    for (int v = 0; v < 5; ++v) {
      const int value = card * 5 + v + 1;  // 1-based
      deck += value == 2 ? " 1.500000000E+00" : value == 27 ? " 1.700000000E+04" : value == 30 ? " 3.000000000E-01" : " 0.000000000E+00";
    }
    deck += '\n';
  }
  deck += " 0.000000000E+00\n";
  deck += "21       1       8       2       0       0       0       0       0\nBONE\n       5       9       0       0\n";
  deck += "99       0       0       1       0       0       0       0       0\n";
  const FeMesh mesh = read_patran_neutral(scratch.write("deck.neu", deck));
  EXPECT_EQ(mesh.title, "hand-written deck");
  ASSERT_EQ(mesh.nodes.size(), 5u);
  EXPECT_EQ(mesh.nodes[0], Eigen::Vector3d(-12.3456789, -2.0, 3.0));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra4);
  EXPECT_EQ(mesh.elements[0].material, 2);  // PID names packet 3 material 2
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].density, 1.5);
  EXPECT_EQ(mesh.materials[0].youngs_modulus, 17000.0);
  EXPECT_EQ(mesh.materials[0].poisson_ratio, 0.3);
  ASSERT_EQ(mesh.extras.size(), 1u);
  EXPECT_EQ(mesh.extras[0].text.substr(0, 2), "21");
}

TEST(PatranDeck, reads_twenty_nodes_on_one_line_although_kc_counts_two_node_cards) {
  const ScratchDirectory scratch;
  std::string deck;
  for (int n = 1; n <= 20; ++n) {
    char header[100];
    std::snprintf(header, sizeof header, " 1%8d       0       2       0       0       0       0       0\n", n);
    deck += std::string(header) + " 0.000000000E+00 0.000000000E+00 0.000000000E+00\n1G       6       0       0  000000\n";
  }
  deck += " 2       1       8       3       0       0       0       0       0\n"
          "      20       0       0       0 0.000000000E+00 0.000000000E+00 0.000000000E+00\n";
  for (int n = 1; n <= 20; ++n) deck += std::string(8 - std::to_string(n).size(), ' ') + std::to_string(n);
  deck += "\n99       0       0       1       0       0       0       0       0\n";
  const FeMesh mesh = read_patran_neutral(scratch.write("one_line.neu", deck));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::hexa20);
}

TEST(PatranDeck, errors_name_the_file_the_line_and_the_columns) {
  const ScratchDirectory scratch;
  const auto bad = scratch.write("bad.neu", " 1       1       0       2       0       0       0       0       0\n 1.0E+00 oops    0.0E+00\n");
  test::expect_parse_error([&] { read_patran_neutral(bad); }, bad, 2, "columns 1-16: expected X (E16.9)");
  const auto end = scratch.write("end.neu", "25       0       0       1       0       0       0       0       0\ntitle\n");
  test::expect_parse_error([&] { read_patran_neutral(end); }, end, 2, "expected packet 99");
  const auto shape = scratch.write("shape.neu", " 2       1       8       2       0       0       0       0       0\n       7       0       0       0\n");
  test::expect_parse_error([&] { read_patran_neutral(shape); }, shape, 2, "shape 8 with 7 nodes");
}

// ---- ANSYS -----------------------------------------------------------------------

TEST(AnsysDeck, reads_apdl_commands_with_e_en_emore_and_dollar_separated_attributes) {
  const ScratchDirectory scratch;
  std::string deck = "/PREP7\n/TITLE, apdl deck\nET,1,SOLID187\nET,2,45\nMP,EX,4,17000.\nMP,PRXY,4,0.3\nMP,DENS,4,1.8\n";
  for (int n = 1; n <= 12; ++n) deck += "N," + std::to_string(n) + "," + std::to_string(n) + ".5,0,-" + std::to_string(n) + "e-3\n";
  deck += "TYPE, 1 $ MAT, 4 $ REAL, 2\n"
          "EN,100,1,2,3,4,5,6,7,8\n"
          "EMORE,9,10\n"
          "TYPE,2\n"
          "E,1,2,3,3,5,6,7,7  ! a degenerate hexahedron: K = L, O = P is a wedge\n"
          "D,1,ALL\n"
          "FINISH\n";
  const FeMesh mesh = read_ansys_apdl(scratch.write("deck.ans", deck));
  EXPECT_EQ(mesh.title, "apdl deck");
  ASSERT_EQ(mesh.nodes.size(), 12u);
  EXPECT_EQ(mesh.nodes[2], Eigen::Vector3d(3.5, 0, -3e-3));
  ASSERT_EQ(mesh.elements.size(), 2u);
  EXPECT_EQ(mesh.elements[0].id, 100);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra10);
  EXPECT_EQ(mesh.elements[0].material, 4);
  EXPECT_EQ(mesh.elements[0].property, 2);
  EXPECT_EQ(mesh.elements[1].id, 101);  // E numbers from the highest id
  EXPECT_EQ(mesh.elements[1].type, ElementType::wedge6);
  EXPECT_EQ(mesh.elements[1].nodes, (std::vector<std::uint32_t>{0, 1, 2, 4, 5, 6}));
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].youngs_modulus, 17000.0);
  EXPECT_EQ(mesh.materials[0].poisson_ratio, 0.3);
  EXPECT_EQ(mesh.materials[0].density, 1.8);
  ASSERT_EQ(mesh.extras.size(), 1u);
  EXPECT_EQ(mesh.extras[0].text, "D,1,ALL\n");
}

TEST(AnsysDeck, reads_cdb_blocks_by_their_format_lines) {
  const ScratchDirectory scratch;
  const auto path = scratch.write(
      "deck.cdb",
      "/PREP7\n"
      "ET,        1,92\n"
      "ET,        2,185\n"
      "NBLOCK,6,SOLID,        10,        10\n"
      "(3i9,6e21.13e3)\n"
      "        1        0        0 0.0000000000000E+000 0.0000000000000E+000 0.0000000000000E+000\n"
      "        2        0        0 1.0000000000000E+000\n"  // trailing zero coordinates left out
      "        3        0        0 0.0000000000000E+000 1.0000000000000E+000\n"
      "        4        0        0 0.0000000000000E+000 0.0000000000000E+000 1.0000000000000E+000\n"
      "N,R5.3,LOC,       -1,\n"
      "NBLOCK,6,SOLID\n"
      "(3i8,6e16.9)\n"
      "       5       0       0 115.01694213736-173.75326070081 -331.3636625965\n"  // HyperMesh: abutting
      "       6       0       0             0.5             0.0             0.0\n"
      "       7       0       0             0.5             0.5             0.0\n"
      "       8       0       0             0.0             0.5             0.0\n"
      "       9       0       0             0.0             0.0             0.5\n"
      "N,R5.3,LOC,       -1,\n"
      "EBLOCK,19,SOLID,         2,         2\n"
      "(19i8)\n"
      "       3       1       1       1       0       0       0       0       9       0      20       1       2       3       4       6       7       8       9\n"
      "       5\n"
      "       3       2       1       1       0       0       0       0       8       0      21       1       2       3       3       4       4       4       4\n"
      "      -1\n"
      "MPTEMP,R5.0, 1, 1,  0.00000000    ,\n"
      "MPDATA,R5.0, 1,EX  ,       3, 1,  24931.7000    ,\n"
      "MPDATA,R5.0, 1,NUXY,       3, 1, 0.300000000    ,\n"
      "FINISH\n");
  const FeMesh mesh = read_ansys_cdb(path);
  ASSERT_EQ(mesh.nodes.size(), 9u);
  EXPECT_EQ(mesh.nodes[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh.nodes[4], Eigen::Vector3d(115.01694213736, -173.75326070081, -331.3636625965));
  ASSERT_EQ(mesh.elements.size(), 2u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra10);  // SOLID92 listing 9 of its 10 nodes
  EXPECT_EQ(mesh.elements[0].nodes.back(), FeElement::missing_node);
  EXPECT_EQ(mesh.elements[0].nodes[8], index_of(mesh, 5));
  EXPECT_EQ(mesh.elements[0].material, 3);
  EXPECT_EQ(mesh.elements[1].type, ElementType::tetra4);  // SOLID185 with K = L, M = N = O = P
  EXPECT_EQ(mesh.elements[1].material, 3);
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].youngs_modulus, 24931.7);
}

TEST(AnsysDeck, reads_a_missing_mid_side_node_given_as_0) {
  const ScratchDirectory scratch;
  std::string deck = "ET,1,187\n";
  for (int n = 1; n <= 9; ++n) deck += "N," + std::to_string(n) + ",0,0,0\n";
  deck += "EN,1,1,2,3,4,5,0,6,7\nEMORE,8,9\n";
  const FeMesh mesh = read_ansys_apdl(scratch.write("m.ans", deck));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].nodes[5], FeElement::missing_node);
}

TEST(AnsysDeck, errors_name_the_file_the_line_and_what_was_expected) {
  const ScratchDirectory scratch;
  const auto format = scratch.write("f.cdb", "NBLOCK,6,SOLID\n3i8,6e16.9\n");
  test::expect_parse_error([&] { read_ansys_cdb(format); }, format, 2, "expected a Fortran format line");
  const auto row = scratch.write("r.cdb", "NBLOCK,6,SOLID\n(3i8,6e16.9)\n       1       0       0 abc\n");
  test::expect_parse_error([&] { read_ansys_cdb(row); }, row, 3, "expected a coordinate");
  const auto unended = scratch.write("u.cdb", "NBLOCK,6,SOLID\n(3i8,6e16.9)\n       1       0       0             0.5\n");
  test::expect_parse_error([&] { read_ansys_cdb(unended); }, unended, 3, "expected N,R5.3,LOC,-1");
  const auto node = scratch.write("n.ans", "ET,1,285\nN,1,0,0,0\nE,1,2,3,4\n");
  test::expect_parse_error([&] { read_ansys_apdl(node); }, node, 3, "node 2 is 2");
  const auto emore = scratch.write("e.ans", "EMORE,1,2\n");
  test::expect_parse_error([&] { read_ansys_apdl(emore); }, emore, 1, "EMORE with no E or EN before it");
  const auto value = scratch.write("v.ans", "MP,EX,1,lots\n");
  test::expect_parse_error([&] { read_ansys_apdl(value); }, value, 1, "expected a number");
}

// ---- Abaqus ----------------------------------------------------------------------

TEST(AbaqusDeck, applies_the_instance_translation_then_its_rotation_about_the_axis_a_b) {
  const ScratchDirectory scratch;
  const auto path = scratch.write("deck.inp",
                                  "*HEADING\nan Abaqus deck\n"
                                  "*part, NAME=Bone\n"
                                  "*Node\n"
                                  "1, 1., 0., 0.\n2, 0., 1., 0.\n3, 0., 0., 1.\n4, 1., 1., 1.\n"
                                  "*Element, type=C3D4, elset=ALL\n"
                                  "10, 1, 2, 3, 4\n"
                                  "*Elset, elset=Cortex, generate\n10, 10, 1\n"
                                  "*Solid Section, elset=CORTEX, material=Bone_Mat\n,\n"
                                  "*End Part\n"
                                  "*Assembly, name=Assembly\n"
                                  "*Instance, name=Bone-1, part=BONE\n"
                                  "0., 0., 5.\n"
                                  "0., 0., 0., 0., 0., 1., 90.\n"
                                  "*End Instance\n"
                                  "*End Assembly\n"
                                  "*MATERIAL, NAME=bone_mat\n*Density\n1.8,\n*Elastic\n17000., 0.3\n"
                                  "*Step\n*Static\n*End Step\n");
  const FeMesh mesh = read_abaqus_inp(path);
  EXPECT_EQ(mesh.title, "an Abaqus deck");
  ASSERT_EQ(mesh.nodes.size(), 4u);
  // (1, 0, 0) + (0, 0, 5), then 90 degrees about z: (0, 1, 5)
  EXPECT_NEAR(mesh.nodes[0].x(), 0, 1e-15);
  EXPECT_NEAR(mesh.nodes[0].y(), 1, 1e-15);
  EXPECT_NEAR(mesh.nodes[0].z(), 5, 1e-15);
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra4);
  EXPECT_EQ(mesh.elements[0].material, 1);
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].name, "bone_mat");
  EXPECT_EQ(mesh.materials[0].youngs_modulus, 17000.0);
  EXPECT_EQ(mesh.materials[0].density, 1.8);
  ASSERT_EQ(mesh.extras.size(), 3u);  // *Step, *Static, *End Step
}

TEST(AbaqusDeck, reads_continued_element_lines_and_the_c3d20r_order) {
  const ScratchDirectory scratch;
  std::string deck = "*Node\n";
  for (int n = 1; n <= 20; ++n) deck += std::to_string(n) + ", 0, 0, " + std::to_string(n) + "\n";
  deck += "*Element, type=C3D20R\n1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,\n16, 17, 18, 19, 20\n";
  const FeMesh mesh = read_abaqus_inp(scratch.write("hex20.inp", deck));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::hexa20);
  EXPECT_EQ(mesh.elements[0].nodes[19], 19u);
}

TEST(AbaqusDeck, errors_name_the_file_the_line_and_what_was_expected) {
  const ScratchDirectory scratch;
  const auto count = scratch.write("c.inp", "*Node\n1, 0, 0, 0\n*Element, type=C3D8\n1, 1, 1, 1\n");
  test::expect_parse_error([&] { read_abaqus_inp(count); }, count, 4, "4 values, expected the id and 8 nodes");
  const auto type = scratch.write("t.inp", "*Element, type=XYZ9\n");
  test::expect_parse_error([&] { read_abaqus_inp(type); }, type, 1, "type=XYZ9");
  const auto data = scratch.write("d.inp", "1, 2, 3\n");
  test::expect_parse_error([&] { read_abaqus_inp(data); }, data, 1, "expected a keyword line");
  const auto number = scratch.write("n.inp", "*Node\n1, 0, zero, 0\n");
  test::expect_parse_error([&] { read_abaqus_inp(number); }, number, 2, "expected a coordinate, found 'zero'");
}

// ---- VTU -------------------------------------------------------------------------

TEST(VtuDeck, reads_inline_base64_arrays_with_their_uint32_header) {
  const ScratchDirectory scratch;
  // Float32 points (0,0,0) (1,0,0) (0,1,0) (0,0,1): header 48 (bytes), then 12 floats.
  // Int32 connectivity 0 1 2 3, offsets 4, UInt8 types 10. Base64 computed by hand
  // from the little-endian bytes (python3 -c "import base64,struct; ...").
  const std::string deck =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">\n"
      "MAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw==\n"
      "</DataArray></Points>\n"
      "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">EAAAAAAAAAABAAAAAgAAAAMAAAA=</DataArray>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">AQAAAAo=</DataArray></Cells>\n"
      "</Piece></UnstructuredGrid></VTKFile>\n";
  const FeMesh mesh = read_vtu(scratch.write("b.vtu", deck));
  ASSERT_EQ(mesh.nodes.size(), 4u);
  EXPECT_EQ(mesh.nodes[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh.node_ids, (std::vector<std::int64_t>{1, 2, 3, 4}));
  ASSERT_EQ(mesh.elements.size(), 1u);
  EXPECT_EQ(mesh.elements[0].type, ElementType::tetra4);
  EXPECT_EQ(mesh.elements[0].nodes, (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(VtuDeck, errors_name_the_file_the_line_and_what_was_expected) {
  const ScratchDirectory scratch;
  const auto type = scratch.write("t.vtu",
                                  "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid><Piece>\n"
                                  "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray></Points>\n"
                                  "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0</DataArray>\n"
                                  "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">1</DataArray>\n"
                                  "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">1</DataArray></Cells>\n"
                                  "</Piece></UnstructuredGrid></VTKFile>\n");
  test::expect_parse_error([&] { read_vtu(type); }, type, 6, "VTK cell type 1 is not an FE element type");
  const auto header = scratch.write("h.vtu",
                                    "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid><Piece>\n"
                                    "<Points><DataArray type=\"Float32\" format=\"binary\">/////wAAAAA=</DataArray></Points>\n");
  test::expect_parse_error([&] { read_vtu(header); }, header, 3, "the header gives 4294967295 bytes");
  const auto text = scratch.write("x.vtu", "<VTKFile type=\"UnstructuredGrid\">\n<Points><DataArray type=\"Float64\" format=\"ascii\">1 two 3</DataArray>\n");
  test::expect_parse_error([&] { read_vtu(text); }, text, 2, "'two' is not a number");
}

// ---- dispatch --------------------------------------------------------------------

TEST(FeMeshIo, content_decides_before_the_extension) {
  const ScratchDirectory scratch;
  EXPECT_EQ(detect_fe_format(scratch.write("ansys.inp", "/PREP7\nN,1,0,0,0\n")), FeFormat::ansys_apdl);
  EXPECT_EQ(detect_fe_format(scratch.write("cdb.inp", "/PREP7\nNBLOCK,6,SOLID\n")), FeFormat::ansys_cdb);
  EXPECT_EQ(detect_fe_format(scratch.write("abaqus.dat", "** comment\n*Heading\n")), FeFormat::abaqus);
  EXPECT_EQ(detect_fe_format(scratch.write("n.txt", "$ nastran\nGRID     1              0.      0.      0.\n")), FeFormat::nastran);
  EXPECT_EQ(detect_fe_format(scratch.write("p.txt", "25       0       0       1       0       0       0       0       0\nt\n")), FeFormat::patran);
  EXPECT_EQ(detect_fe_format(scratch.write("v.xml", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">")), FeFormat::vtu);
  EXPECT_EQ(detect_fe_format(scratch.write("empty.bdf", "")), FeFormat::nastran);  // the extension as fallback
}

TEST(FeMeshIo, the_extension_names_the_output_format_and_an_unknown_one_is_an_input_error) {
  EXPECT_EQ(fe_format_from_extension("a.NEU"), FeFormat::patran);
  EXPECT_EQ(fe_format_from_extension("a.nas"), FeFormat::nastran);
  EXPECT_EQ(fe_format_from_extension("a.mac"), FeFormat::ansys_apdl);
  EXPECT_EQ(fe_format_from_extension("a.cdb"), FeFormat::ansys_cdb);
  EXPECT_EQ(fe_format_from_extension("a.inp"), FeFormat::abaqus);
  EXPECT_EQ(fe_format_from_extension("a.vtu"), FeFormat::vtu);
  EXPECT_THROW(fe_format_from_extension("a.stl"), InputError);
  for (const std::string& extension : fe_extensions) EXPECT_NO_THROW(fe_format_from_extension("x" + extension)) << extension;
  EXPECT_EQ(fe_format_from_name("ansys-cdb"), FeFormat::ansys_cdb);
  EXPECT_EQ(fe_format_name(FeFormat::ansys_apdl), "ansys-apdl");
}

TEST(FeMeshIo, an_explicit_format_overrides_the_extension) {
  const ScratchDirectory scratch;
  FeMesh mesh;
  mesh.node_ids = {1, 2, 3, 4};
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.elements.push_back({1, ElementType::tetra4, {0, 1, 2, 3}, 0, 1});
  write_fe_mesh(mesh, scratch / "mesh.inp", FeFormat::ansys_apdl);
  EXPECT_EQ(detect_fe_format(scratch / "mesh.inp"), FeFormat::ansys_apdl);
  EXPECT_EQ(read_fe_mesh(scratch / "mesh.inp").elements.size(), 1u);
}

TEST(FeMeshIo, a_writer_refuses_an_invalid_mesh_and_leaves_no_file) {
  const ScratchDirectory scratch;
  FeMesh mesh;
  mesh.node_ids = {1};
  mesh.nodes = {{0, 0, 0}};
  mesh.elements.push_back({1, ElementType::tetra4, {0, 0, 0, 5}, 0, 1});
  for (const std::string extension : {".neu", ".bdf", ".ans", ".cdb", ".inp", ".vtu"}) {
    EXPECT_THROW(write_fe_mesh(mesh, scratch / ("bad" + extension)), InputError) << extension;
    EXPECT_FALSE(std::filesystem::exists(scratch / ("bad" + extension)));
  }
}

}  // namespace
}  // namespace vakhum
