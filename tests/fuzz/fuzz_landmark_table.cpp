// libFuzzer harness: read_landmark_table, landmark tables in the canonical
// and the printed layouts (landmarks/landmark_table_io.h). A table it reads
// must write out as text that reads back to the same canonical text.
#include "vakhum/landmarks/landmark_table_io.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.tsv");
  fuzz::accept_input_errors([&] {
    const std::string canonical = vakhum::format_landmark_table(vakhum::read_landmark_table(path));
    std::string again;
    try {
      again = vakhum::format_landmark_table(vakhum::parse_landmark_table(canonical, "canonical.tsv"));
    } catch (const vakhum::ParseError& error) {
      fuzz::fail(std::string("format_landmark_table wrote what the reader refuses: ") + error.what());
    }
    if (again != canonical) fuzz::fail("format_landmark_table is not canonical: its text reads back as another text");
  });
  return 0;
}
