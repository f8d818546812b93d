// libFuzzer harness: read_registration_table, Table 3 in the printed layout
// and as TSV (skeleton/registration_table.h). A table it reads must write
// out as a TSV that reads back to the same TSV, and name Table 3 segments only.
#include "vakhum/skeleton/registration_table.h"

#include <algorithm>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.txt");
  fuzz::accept_input_errors([&] {
    const vakhum::RegistrationTable table = vakhum::read_registration_table(path);
    for (const vakhum::SegmentRegistration& entry : table.entries) {
      if (std::find(vakhum::table3_segments.begin(), vakhum::table3_segments.end(), entry.segment) ==
          vakhum::table3_segments.end()) {
        fuzz::fail("read_registration_table: segment '" + entry.segment + "' is not a Table 3 segment key");
      }
    }
    const std::string tsv = vakhum::format_registration_table_tsv(table);
    std::string again;
    try {
      again = vakhum::format_registration_table_tsv(vakhum::parse_registration_table(tsv, "canonical.tsv"));
    } catch (const vakhum::ParseError& error) {
      fuzz::fail(std::string("format_registration_table_tsv wrote what the reader refuses: ") + error.what());
    }
    if (again != tsv) fuzz::fail("format_registration_table_tsv: its text reads back as another text");
  });
  return 0;
}
