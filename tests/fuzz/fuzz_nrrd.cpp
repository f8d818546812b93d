// libFuzzer harness: read_nrrd, NRRD, attached header, raw or gzip (imaging/nrrd.h).
// The volume it returns must pass check_volume.
#include "vakhum/imaging/nrrd.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.nrrd");
  fuzz::accept_input_errors([&] { fuzz::expect_consistent(vakhum::read_nrrd(path), "read_nrrd"); });
  return 0;
}
