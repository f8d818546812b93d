// libFuzzer harness: the FE readers (fe/fe_mesh_io.h), every one of them on
// every input, since a reader must survive any bytes whatever their format:
// Patran neutral, NASTRAN, ANSYS APDL and CDB, Abaqus, VTU. The first byte
// picks the file name (a NASTRAN INCLUDE may then name the input itself:
// a cycle). The mesh a reader returns must pass check_fe_mesh, and every
// writer must accept it or refuse it with InputError.
#include "vakhum/fe/abaqus_inp.h"
#include "vakhum/fe/ansys_apdl.h"
#include "vakhum/fe/ansys_cdb.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/nastran.h"
#include "vakhum/fe/patran_neutral.h"
#include "vakhum/fe/vtu.h"
#include "fuzz_support.h"

namespace {

void expect_usable(const vakhum::FeMesh& mesh, const char* reader) {
  try {
    vakhum::check_fe_mesh(mesh, reader);
  } catch (const std::exception& error) {
    vakhum::fuzz::fail(std::string(reader) + ": the mesh read is inconsistent: " + error.what());
  }
  const std::filesystem::path out = vakhum::fuzz::scratch_folder() / "out";
  for (const char* extension : {".neu", ".bdf", ".ans", ".cdb", ".inp", ".vtu"}) {
    try {
      vakhum::write_fe_mesh(mesh, out.string() + extension);
    } catch (const vakhum::InputError&) {  // a type or id the format cannot hold
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  static const char* const names[] = {"input.neu", "input.bdf", "input.cdb", "input.inp", "input.vtu", "input.ans"};
  const char* name = names[size == 0 ? 0 : data[0] % 6];
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), name);
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_patran_neutral(path), "read_patran_neutral"); });
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_nastran(path), "read_nastran"); });
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_ansys_apdl(path), "read_ansys_apdl"); });
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_ansys_cdb(path), "read_ansys_cdb"); });
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_abaqus_inp(path), "read_abaqus_inp"); });
  fuzz::accept_input_errors([&] { expect_usable(vakhum::read_vtu(path), "read_vtu"); });
  fuzz::accept_input_errors([&] { vakhum::read_fe_mesh(path); });
  return 0;
}
