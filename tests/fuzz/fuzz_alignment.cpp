// libFuzzer harness: read_alignment, the C_low->up alignment files
// (skeleton/alignment.h). An alignment it reads must write out as text that
// reads back to the same matrix and frames.
#include "vakhum/skeleton/alignment.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.txt");
  fuzz::accept_input_errors([&] {
    const vakhum::Alignment alignment = vakhum::read_alignment(path);
    vakhum::Alignment again;
    try {
      again = vakhum::parse_alignment(vakhum::format_alignment(alignment), "canonical.txt");
    } catch (const vakhum::ParseError& error) {
      fuzz::fail(std::string("format_alignment wrote what parse_alignment refuses: ") + error.what());
    }
    if (again.matrix != alignment.matrix || again.from_frame != alignment.from_frame ||
        again.to_frame != alignment.to_frame) {
      fuzz::fail("format_alignment: its text reads back as another alignment");
    }
    // What the commands do with it next: the rigid part, or a clear error.
    (void)vakhum::rigidity(alignment.matrix);
    (void)vakhum::rigid_alignment(alignment.matrix, path.string());
  });
  return 0;
}
