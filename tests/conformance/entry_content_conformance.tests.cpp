// The catalog tells a file's kind and format from its content (guide chapter
// I; database/entry_content.h), here on files written by other programs
// (../shared/reference, see its SOURCES.md): FE decks from NASTRAN, Patran,
// ANSYS and HyperMesh, surfaces from Amira and STL exporters, GE CT images.
// Each file is also given a misleading name, since the name must not decide.
#include "vakhum/database/entry_content.h"

#include <gtest/gtest.h>

#include "../test_support/skip.h"
#include "reference_dir.h"
#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

using test::reference_dir;

struct ReferenceKind {
  const char* file;  // under ../shared/reference
  const char* kind;
  const char* format;
  const char* problem = "";  // the start of EntryContent::problem
};

void PrintTo(const ReferenceKind& r, std::ostream* os) { *os << r.file; }

class EntryContentOfReferenceFiles : public testing::TestWithParam<ReferenceKind> {};

TEST_P(EntryContentOfReferenceFiles, the_kind_and_format_come_from_the_content) {
  const ReferenceKind& r = GetParam();
  const std::filesystem::path path = reference_dir / r.file;
  if (!std::filesystem::exists(path)) VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
  NameFacts misleading;
  misleading.section = "vakhum_pgd_invivo";  // where none of these belongs
  const EntryContent content = read_entry_content(path, read_file(path), misleading);
  EXPECT_EQ(content.kind, r.kind);
  EXPECT_EQ(content.format, r.format);
  EXPECT_EQ(content.problem.substr(0, std::string_view(r.problem).size()), r.problem);
  if (*r.problem == 0) {
    EXPECT_EQ(content.problem, "");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Reference, EntryContentOfReferenceFiles,
    testing::Values(ReferenceKind{"nastran/cantilevered_plate_3D.bdf", "fe", "nastran"},
                    ReferenceKind{"nastran/static_solid_shell_bar.bdf", "fe", "nastran"},
                    ReferenceKind{"nastran/nx_composite_solids_test.bdf", "fe", "nastran"},
                    ReferenceKind{"nastran/geom.inc", "fe", "nastran", "unreadable: "},  // bulk data only: its GRIDs are in the including deck
                    ReferenceKind{"patran/cyl_cyl.out", "fe", "patran"},
                    ReferenceKind{"patran/square.1.patran.neutral", "fe", "patran"},
                    ReferenceKind{"ansys/academic_rotor.cdb", "fe", "ansys-cdb"},
                    ReferenceKind{"ansys/workbench_193.cdb", "fe", "ansys-cdb"},
                    ReferenceKind{"ansys/alba_inp/tet10_v0.inp", "fe", "ansys-apdl"},  // ANSYS, despite Abaqus's .inp
                    ReferenceKind{"stl/ascii_Cube.stl", "mesh", "stl"},
                    ReferenceKind{"stl/binary_StarWithEmptyHeader.stl", "mesh", "stl"},
                    ReferenceKind{"surf/nat_tetrahedron.surf", "mesh", "surf"},
                    ReferenceKind{"surf/ahds_BinaryHyperSurface.surf", "mesh", "surf"},
                    ReferenceKind{"vrml/DatoTestVRMLImporter.wrl", "mesh", "vrml"},
                    ReferenceKind{"bones/vakhum_s6/tibia_r.stl", "mesh", "stl"},
                    ReferenceKind{"dicom/CT_small.dcm", "ct", "dicom"}));

}  // namespace
}  // namespace vakhum
