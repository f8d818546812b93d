// libFuzzer harness: read_stl, STL, ASCII and binary (surface/stl.h).
// The mesh it returns must pass check_tri_mesh.
#include "vakhum/surface/stl.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.stl");
  fuzz::accept_input_errors([&] { fuzz::expect_consistent(vakhum::read_stl(path), "read_stl"); });
  return 0;
}
