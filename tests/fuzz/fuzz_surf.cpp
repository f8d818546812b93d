// libFuzzer harness: read_surf, Amira HyperSurface, ASCII and binary (surface/surf.h).
// The mesh it returns must pass check_tri_mesh.
#include "vakhum/surface/surf.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.surf");
  fuzz::accept_input_errors([&] { fuzz::expect_consistent(vakhum::read_surf(path), "read_surf"); });
  return 0;
}
