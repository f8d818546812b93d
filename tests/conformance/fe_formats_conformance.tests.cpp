// Conformance of the FE readers on the third-party files of
// ../shared/reference/{nastran,ansys,patran} (SOURCES.md there): node,
// element and material counts as SOURCES.md gives them, the format that
// content sniffing finds, and, for NASTRAN, the points and cells that
// python3-meshio reads from the same file. Every file is then written in
// every format that can hold it and read back (ids, types, connectivity,
// coordinates to the format's precision), and meshio must read the
// NASTRAN, Abaqus and VTU files we write with the same counts and
// coordinates. Skipped when ../shared/reference is absent; the meshio part
// when no python3 with meshio is at hand.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "../fe/fe_test_support.h"
#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/nastran.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using test::reference_dir;
constexpr std::size_t any = static_cast<std::size_t>(-1);

struct ExpectedFeFile {
  const char* path;  // under reference_dir
  FeFormat format;   // what detect_fe_format finds
  std::size_t nodes;
  std::size_t elements;
  std::size_t materials;  // any: not checked
  const char* types;      // "hexa8:1 wedge6:2 ..." per FeMesh type
  bool meshio;            // meshio reads it (SOURCES.md)
};

const ExpectedFeFile expected_fe_files[] = {
    {"nastran/static_solid_shell_bar.bdf", FeFormat::nastran, 25, 5, 1, "hexa8:1 tetra4:2 wedge6:2", true},
    {"nastran/cantilevered_plate_3D.bdf", FeFormat::nastran, 312, 125, any, "hexa8:125", true},
    {"nastran/nx_composite_solids_test.bdf", FeFormat::nastran, 36, 12, any, "hexa8:12", true},
    {"ansys/academic_rotor.cdb", FeFormat::ansys_cdb, 786, 524, any, "", false},
    {"ansys/sector.cdb", FeFormat::ansys_cdb, 655, 105, any, "", false},
    {"ansys/mixed_missing_midside.cdb", FeFormat::ansys_cdb, 584, 287, any, "", false},
    {"ansys/etblock.cdb", FeFormat::ansys_cdb, 4, 1, any, "", false},
    {"ansys/workbench_193.cdb", FeFormat::ansys_cdb, 3, 0, 0, "", false},
    {"ansys/HexBeam.cdb", FeFormat::ansys_cdb, 321, 40, any, "hexa20:40", false},
    {"ansys/alba_mid_one.cdb", FeFormat::ansys_cdb, 57, 15, 485, "tetra10:15", false},
    {"ansys/alba_inp/Tetra10NodesIdJumpingMaterialsIdJumpingMaterialsGroupingNoTimevar.inp", FeFormat::ansys_apdl, 86, 17, 4, "tetra10:17", false},
    {"ansys/alba_inp/Tetra10NodesIdJumpingMaterialsIdJumpingMaterialsGroupingNoTimevarRotatedNodes.inp", FeFormat::ansys_apdl, 86, 17, 4, "tetra10:17", false},
    {"ansys/alba_inp/mesh_22_elementi.inp", FeFormat::ansys_cdb, 60, 22, any, "tetra10:22", false},
    {"ansys/alba_inp/mesh_3_elementi.inp", FeFormat::ansys_cdb, 18, 3, any, "tetra10:3", false},
    {"ansys/alba_inp/tet10_v0.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"ansys/alba_inp/tet10_v1.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"ansys/alba_inp/tet10_v2.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"ansys/alba_inp/tet10_v3.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"ansys/alba_inp/tet10_v4.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"ansys/alba_inp/tet10_v5.inp", FeFormat::ansys_apdl, 14, 2, 2, "tetra10:2", false},
    {"patran/cyl_cyl.out", FeFormat::patran, 2409, 1552, 0, "line2:1280 quad9:272", false},
    {"patran/square.1.patran.neutral", FeFormat::patran, 16, 9, 0, "quad4:9", false},
};

std::string type_counts(const FeMesh& mesh) {
  std::map<std::string, std::size_t> counts;
  for (const FeElement& e : mesh.elements) ++counts[std::string(element_type_name(e.type))];
  std::string text;
  for (const auto& [name, count] : counts) text += (text.empty() ? "" : " ") + name + ":" + std::to_string(count);
  return text;
}

// meshio's type names for ours.
const std::map<std::string, std::string> meshio_types = {
    {"line2", "line"},         {"tri3", "triangle"},  {"quad4", "quad"},           {"tetra4", "tetra"},
    {"pyramid5", "pyramid"},   {"wedge6", "wedge"},   {"hexa8", "hexahedron"},     {"tri6", "triangle6"},
    {"quad8", "quad8"},        {"tetra10", "tetra10"}, {"pyramid13", "pyramid13"}, {"wedge15", "wedge15"},
    {"hexa20", "hexahedron20"}, {"quad9", "quad9"},
};

// The first python3 that imports meshio: the Debian one (python3-meshio),
// else the one on PATH.
std::optional<std::string> meshio_python() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    const std::string command = std::string(python) + " -c 'import meshio' >/dev/null 2>&1";
    if (std::system(command.c_str()) == 0) return std::string(python);
  }
  return std::nullopt;
}

struct MeshioFeMesh {
  std::map<std::string, std::size_t> cells;  // meshio type -> count
  std::vector<double> points;                // x y z per point
};

// meshio's reading of `path` (as `format`): "TYPE COUNT ..." then "points N x y z ...".
std::optional<MeshioFeMesh> run_meshio(const std::string& python, const std::filesystem::path& path, const char* format) {
  const std::string command = python + R"( -c "
import sys, meshio
m = meshio.read(sys.argv[1], file_format=sys.argv[2])
cells = {}
for c in m.cells:
    cells[c.type] = cells.get(c.type, 0) + len(c.data)
print(' '.join('%s %d' % kv for kv in sorted(cells.items())), 'points', len(m.points), ' '.join('%.17g' % v for v in m.points.reshape(-1)))
" ')" + path.string() + "' " + format + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string output;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  if (pclose(pipe) != 0) {
    ADD_FAILURE() << "meshio could not read " << path << ":\n" << output.substr(0, 2000);
    return std::nullopt;
  }
  std::istringstream in(output);
  MeshioFeMesh r;
  std::string word;
  while (in >> word && word != "points") in >> r.cells[word];
  std::size_t n = 0;
  in >> n;
  r.points.resize(3 * n);
  for (double& v : r.points) in >> v;
  return r;
}

// meshio's cell counts, of the types we read, and points must be ours.
void expect_meshio_agrees(const FeMesh& mesh, const MeshioFeMesh& r, const std::string& what, double tolerance) {
  std::map<std::string, std::size_t> ours;
  for (const FeElement& e : mesh.elements) ++ours[meshio_types.at(std::string(element_type_name(e.type)))];
  for (const auto& [type, count] : ours) EXPECT_EQ(r.cells.count(type) ? r.cells.at(type) : 0, count) << what << ": " << type;
  ASSERT_EQ(r.points.size(), 3 * mesh.nodes.size()) << what;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(r.points[3 * n + static_cast<std::size_t>(k)], mesh.nodes[n][k], tolerance * std::max(1.0, std::abs(mesh.nodes[n][k])))
          << what << ": node " << mesh.node_ids[n];
    }
  }
}

class FeFormatsConformance : public ::testing::TestWithParam<ExpectedFeFile> {};

TEST_P(FeFormatsConformance, reads_the_counts_that_sources_md_gives) {
  const ExpectedFeFile& e = GetParam();
  const auto path = reference_dir / e.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  EXPECT_EQ(detect_fe_format(path), e.format);
  const FeMesh mesh = read_fe_mesh(path);
  EXPECT_EQ(mesh.nodes.size(), e.nodes);
  EXPECT_EQ(mesh.elements.size(), e.elements);
  if (e.materials != any) {
    EXPECT_EQ(mesh.materials.size(), e.materials);
  }
  if (*e.types) {
    EXPECT_EQ(type_counts(mesh), e.types);
  }
  EXPECT_NO_THROW(check_fe_mesh(mesh, e.path));
}

TEST_P(FeFormatsConformance, round_trips_through_every_writer_that_can_hold_it) {
  const ExpectedFeFile& e = GetParam();
  const auto path = reference_dir / e.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const FeMesh mesh = read_fe_mesh(path);
  const ScratchDirectory scratch;
  // Relative precision of the coordinates each writer keeps.
  const std::pair<const char*, double> outputs[] = {{"out.neu", 1e-9}, {"out.bdf", 1e-13}, {"out.ans", 0},
                                                    {"out.cdb", 1e-13}, {"out.inp", 0},   {"out.vtu", 0}};
  for (const auto& [name, tolerance] : outputs) {
    SCOPED_TRACE(name);
    const auto out = scratch / name;
    try {
      write_fe_mesh(mesh, out);
    } catch (const InputError& error) {  // an element type the format has no card for
      SCOPED_TRACE(error.what());
      EXPECT_FALSE(std::filesystem::exists(out));
      continue;
    }
    const FeMesh back = read_fe_mesh(out);
    const std::string format(name);
    // Patran and Abaqus carry no property apart from the material; NASTRAN's
    // PID is the material when one property holds several materials.
    const bool property = format == "out.ans" || format == "out.cdb" || format == "out.vtu";
    test::expect_same_mesh(mesh, back, tolerance, property);
  }
}

TEST_P(FeFormatsConformance, meshio_reads_the_file_and_what_we_write_of_it_alike) {
  const ExpectedFeFile& e = GetParam();
  const auto path = reference_dir / e.path;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const std::optional<std::string> python = meshio_python();
  if (!python) VAKHUM_SKIP_OR_FAIL("no python3 imports meshio (python3-meshio)");
  const FeMesh mesh = read_fe_mesh(path);
  // meshio's VTU reader fails on a mesh without cells (workbench_193.cdb): its
  // nodes are checked by the counts test, and what we write of it is not.
  if (mesh.elements.empty()) return;
  const ScratchDirectory scratch;
  if (e.meshio) {
    // meshio does not follow INCLUDE (SOURCES.md): it reads a copy with the included file inlined.
    std::string text = read_file(path);
    const std::size_t include = text.find("INCLUDE '");
    if (include != std::string::npos) {
      const std::size_t end = text.find('\'', include + 9);
      const std::string included = read_file(path.parent_path() / text.substr(include + 9, end - include - 9));
      text.replace(include, text.find('\n', include) - include, included);
    }
    const auto r = run_meshio(*python, scratch.write("inlined.bdf", text), "nastran");
    if (r) expect_meshio_agrees(mesh, *r, e.path, 0);
  }
  for (const auto& [name, format, tolerance] : {std::tuple{"ours.bdf", "nastran", 1e-13}, std::tuple{"ours.inp", "abaqus", 0.0},
                                                std::tuple{"ours.vtu", "vtu", 0.0}}) {
    const auto out = scratch / name;
    try {
      write_fe_mesh(mesh, out);
    } catch (const InputError&) {
      continue;  // round_trips_... checks that these are the types the format has no card for
    }
    const auto r = run_meshio(*python, out, format);
    if (r) expect_meshio_agrees(mesh, *r, std::string(e.path) + " written as " + format, tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(ReferenceFiles, FeFormatsConformance, ::testing::ValuesIn(expected_fe_files),
                         [](const ::testing::TestParamInfo<ExpectedFeFile>& param) {
                           std::string name = std::filesystem::path(param.param.path).stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name + "_" + std::to_string(param.index);
                         });

TEST(FeFormatsConformance, geom_inc_alone_names_nodes_it_does_not_define) {
  const auto path = reference_dir / "nastran/geom.inc";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  try {
    read_nastran(path);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.file(), path.string());
    EXPECT_GT(error.line(), 0u);
    EXPECT_NE(std::string(error.what()).find("expected the id of a node"), std::string::npos) << error.what();
  }
}

TEST(FeFormatsConformance, workbench_193_first_node_is_the_one_mapdl_archive_reads) {
  const auto path = reference_dir / "ansys/workbench_193.cdb";
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  const FeMesh mesh = read_fe_mesh(path);
  ASSERT_EQ(mesh.nodes.size(), 3u);
  EXPECT_EQ(mesh.node_ids[0], 219712);
  EXPECT_NEAR(mesh.nodes[0].x(), 9.89367578e-02, 1e-10);
  EXPECT_NEAR(mesh.nodes[0].y(), -8.07092192e-04, 1e-12);
  EXPECT_NEAR(mesh.nodes[0].z(), 8.53764953e00, 1e-8);
}

}  // namespace
}  // namespace vakhum

namespace vakhum {
namespace {

// py_bonemat_abaqus (../shared/peers) reads the Abaqus file we write of a
// reference mesh: its part, element type, element ids and node coordinates.
TEST(FeFormatsConformance, py_bonemat_abaqus_reads_the_abaqus_file_we_write) {
  const auto path = reference_dir / "ansys/alba_inp/tet10_v0.inp";
  const auto peer = reference_dir.parent_path() / "peers/py_bonemat_abaqus";
  if (!std::filesystem::exists(path) || !std::filesystem::exists(peer)) {
    VAKHUM_SKIP_OR_FAIL(path << " or " << peer << " is absent (../shared)");
  }
  const FeMesh mesh = read_fe_mesh(path);
  const ScratchDirectory scratch;
  write_fe_mesh(mesh, scratch / "tet10.inp");
  const std::string command = "PYTHONPATH='" + peer.string() + "' /usr/bin/python3 -c \"\n"
                              "import sys\n"
                              "from py_bonemat_abaqus.data_import import import_mesh\n"
                              "parts = import_mesh(sys.argv[1], {})\n"
                              "p = parts[0]\n"
                              "print('RESULT', len(parts), p.ele_type, len(p.elements), *[e.indx for e in p.elements])\n"
                              "print(*['%.17g' % v for e in p.elements for pt in e.pts for v in pt])\n"
                              "\" '" + (scratch / "tet10.inp").string() + "' 2>/dev/null";
  std::FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  if (pclose(pipe) != 0) VAKHUM_SKIP_OR_FAIL("py_bonemat_abaqus does not run here (numpy, python3)");
  // py_bonemat prints a warning about the materials of the file first.
  std::istringstream in(output.substr(std::min(output.find("RESULT"), output.size())));
  std::string marker;
  in >> marker;
  std::size_t parts = 0, elements = 0;
  std::string type;
  in >> parts >> type >> elements;
  EXPECT_EQ(parts, 1u);
  EXPECT_EQ(type, "quad_tet");
  ASSERT_EQ(elements, mesh.elements.size());
  for (const FeElement& e : mesh.elements) {
    std::int64_t id = 0;
    in >> id;
    EXPECT_EQ(id, e.id);
  }
  for (const FeElement& e : mesh.elements) {
    for (const std::uint32_t node : e.nodes) {
      for (int k = 0; k < 3; ++k) {
        double v = 0;
        in >> v;
        EXPECT_EQ(v, mesh.nodes[node][k]) << "element " << e.id;
      }
    }
  }
}

}  // namespace
}  // namespace vakhum
