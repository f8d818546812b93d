// libFuzzer harness: read_fiducial_table, the balls of one CT dataset
// (imaging/fiducial_table.h). A table it reads must write out as text that
// reads back to the same canonical text.
#include "vakhum/imaging/fiducial_table.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.tsv");
  fuzz::accept_input_errors([&] {
    const std::string canonical = vakhum::format_fiducial_table(vakhum::read_fiducial_table(path));
    std::string again;
    try {
      again = vakhum::format_fiducial_table(vakhum::parse_fiducial_table(canonical, "canonical.tsv"));
    } catch (const vakhum::ParseError& error) {
      fuzz::fail(std::string("format_fiducial_table wrote what the reader refuses: ") + error.what());
    }
    if (again != canonical) fuzz::fail("format_fiducial_table is not canonical: its text reads back as another text");
  });
  return 0;
}
