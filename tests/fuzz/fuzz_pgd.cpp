// libFuzzer harness: read_pgd, PGD gait kinematics (kinematics/pgd.h).
// A trial it reads must write out (format_pgd) as text that reads back to
// the same canonical text: "a canonical file reads and writes back byte for byte".
#include "vakhum/kinematics/pgd.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.pgd");
  fuzz::accept_input_errors([&] {
    const std::string canonical = vakhum::format_pgd(vakhum::read_pgd(path));
    std::string again;
    try {
      again = vakhum::format_pgd(vakhum::parse_pgd(canonical, "canonical.pgd"));
    } catch (const vakhum::ParseError& error) {
      fuzz::fail(std::string("format_pgd wrote what parse_pgd refuses: ") + error.what());
    }
    if (again != canonical) fuzz::fail("format_pgd is not canonical: its text reads back as another text");
  });
  return 0;
}
