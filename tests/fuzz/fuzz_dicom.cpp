// libFuzzer harness: read_dicom_header, then decode_dicom_pixels, one DICOM
// file (imaging/dicom_header.h, imaging/dicom_pixels.h): our screening and
// checks, then GDCM's parser and decoders, as `vakhum ct` reads each file.
#include <vector>

#include "fuzz_support.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/imaging/dicom_pixels.h"

namespace {

// The HU buffer is the caller's (the volume loader allocates it for the
// whole dataset). A header may claim 65535 x 65535 encapsulated pixels in a
// few bytes; the harness decodes up to 8192 x 8192, twice the largest CT.
constexpr std::size_t max_decoded_pixels = std::size_t{8192} * 8192;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::filesystem::path path = fuzz::write_input(fuzz::as_text(data, size), "input.dcm");
  fuzz::accept_input_errors([&] {
    const vakhum::DicomSlice slice = vakhum::read_dicom_header(path);
    if (slice.rows == 0 || slice.columns == 0) fuzz::fail("read_dicom_header: an image without rows or columns");
    const std::size_t pixels = std::size_t{slice.rows} * slice.columns;
    if (pixels > max_decoded_pixels) return;
    std::vector<std::int16_t> hu(pixels);
    std::vector<char> buffer;
    vakhum::decode_dicom_pixels(slice, hu.data(), buffer);
  });
  return 0;
}
