// libFuzzer harness: read_ply, Stanford PLY, ASCII and both binary byte orders (surface/ply.h).
// The mesh it returns must pass check_tri_mesh.
#include "vakhum/surface/ply.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.ply");
  fuzz::accept_input_errors([&] { fuzz::expect_consistent(vakhum::read_ply(path), "read_ply"); });
  return 0;
}
