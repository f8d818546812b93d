// libFuzzer harness: read_nifti, NIfTI-1 single file, plain or gzip content (imaging/nifti.h).
// The volume it returns must pass check_volume.
#include "vakhum/imaging/nifti.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.nii");
  fuzz::accept_input_errors([&] { fuzz::expect_consistent(vakhum::read_nifti(path), "read_nifti"); });
  return 0;
}
