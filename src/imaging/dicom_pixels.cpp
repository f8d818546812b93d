// Pixel decoding with GDCM and the Modality LUT (DICOM PS3.3 C.11.1.1.2).
#include "vakhum/imaging/dicom_pixels.h"

#include <gdcmImageReader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Clamped before it is rounded: lround of a value beyond `long` is undefined.
std::int16_t clamp_hu(double value) {
  if (!(value > -32768.0)) return -32768;  // NaN too: a header refuses what could give it
  if (!(value < 32767.0)) return 32767;
  return static_cast<std::int16_t>(std::lround(value));
}

// The common case, stored values that fill their bytes with an integral
// rescale (CT: slope 1, intercept -1024): one add and clamp per pixel.
template <typename Stored, typename Value>
void add_offset(const char* data, std::size_t count, int offset, std::int16_t* hu) {
  for (std::size_t i = 0; i < count; ++i) {
    Stored raw;
    std::memcpy(&raw, data + i * sizeof(Stored), sizeof(Stored));
    const int value = static_cast<int>(static_cast<Value>(raw)) + offset;
    hu[i] = static_cast<std::int16_t>(std::clamp(value, -32768, 32767));
  }
}

// Stored values (BitsStored bits ending at HighBit) of one pixel format -> HU.
// The caller has checked 1 <= BitsStored <= HighBit + 1 <= 8 * sizeof(Stored).
template <typename Stored>
void rescale(const char* data, std::size_t count, const gdcm::PixelFormat& format, const DicomSlice& slice,
             std::int16_t* hu) {
  const unsigned stored_bits = format.GetBitsStored();
  const unsigned shift = format.GetHighBit() + 1u - stored_bits;
  const bool is_signed = format.GetPixelRepresentation() == 1;
  const bool full_width = stored_bits == 8 * sizeof(Stored) && shift == 0;
  const std::uint32_t mask = stored_bits >= 32 ? 0xffffffffu : (1u << stored_bits) - 1u;
  const double slope = slice.rescale_slope, intercept = slice.rescale_intercept;
  const bool integral = slope == 1.0 && intercept == std::floor(intercept) && std::abs(intercept) < 65536;
  const long offset = integral ? static_cast<long>(intercept) : 0L;  // cast only what fits
  if (full_width && integral) {
    if (is_signed) {
      add_offset<Stored, std::make_signed_t<Stored>>(data, count, static_cast<int>(offset), hu);
    } else {
      add_offset<Stored, Stored>(data, count, static_cast<int>(offset), hu);
    }
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    Stored raw;
    std::memcpy(&raw, data + i * sizeof(Stored), sizeof(Stored));
    long value;
    if (full_width) {
      value = is_signed ? static_cast<long>(static_cast<std::make_signed_t<Stored>>(raw)) : static_cast<long>(raw);
    } else {
      const std::uint32_t bits = (static_cast<std::uint32_t>(raw) >> shift) & mask;
      value = static_cast<long>(bits);
      if (is_signed && (bits >> (stored_bits - 1)) != 0) value -= static_cast<long>(mask) + 1;
    }
    hu[i] = integral ? static_cast<std::int16_t>(std::clamp(value + offset, -32768L, 32767L))
                     : clamp_hu(slope * static_cast<double>(value) + intercept);
  }
}

}  // namespace

void decode_dicom_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer) {
  const std::string name = slice.file.string();
  const std::string syntax = transfer_syntax_name(slice.transfer_syntax) +
                             (slice.transfer_syntax.empty() ? "" : " (" + slice.transfer_syntax + ")");
  const std::unique_ptr<std::istream> input = open_input_stream(slice.file);  // a file or an archive member
  gdcm::ImageReader reader;
  reader.SetStream(*input);
  if (!reader.Read()) {
    throw ParseError(name, 0, "GDCM cannot read the image (transfer syntax " + syntax + ")");
  }
  const gdcm::Image& image = reader.GetImage();
  if (image.GetDimension(0) != slice.columns || image.GetDimension(1) != slice.rows ||
      (image.GetNumberOfDimensions() > 2 && image.GetDimension(2) != 1)) {
    throw ParseError(name, 0, "the decoded image is " + std::to_string(image.GetDimension(0)) + " x " +
                                  std::to_string(image.GetDimension(1)) + ", its header says " +
                                  std::to_string(slice.columns) + " x " + std::to_string(slice.rows));
  }
  const gdcm::PixelFormat& format = image.GetPixelFormat();
  const std::size_t count = std::size_t{slice.rows} * slice.columns;
  const unsigned bytes = format.GetBitsAllocated() / 8u;
  if (format.GetSamplesPerPixel() != 1 || (bytes != 1 && bytes != 2) || image.GetBufferLength() != count * bytes) {
    throw ParseError(name, 0, "decoded pixel format " + std::string(format.GetScalarTypeAsString()) +
                                  " is not single-sample 8 or 16 bits");
  }
  // The same bounds as read_dicom_header's: a shift or a mask out of them wraps.
  const unsigned stored_bits = format.GetBitsStored(), high_bit = format.GetHighBit();
  if (stored_bits < 1 || stored_bits > 8u * bytes || high_bit + 1u < stored_bits || high_bit >= 8u * bytes) {
    throw ParseError(name, 0, "BitsStored " + std::to_string(stored_bits) + " and HighBit " + std::to_string(high_bit) +
                                  " do not fit " + std::to_string(8u * bytes) + "-bit pixels");
  }
  if (!std::isfinite(slice.rescale_slope) || slice.rescale_slope == 0 || !std::isfinite(slice.rescale_intercept) ||
      std::abs(slice.rescale_slope) > dicom_max_rescale || std::abs(slice.rescale_intercept) > dicom_max_rescale) {
    throw ParseError(name, 0, "rescale slope " + std::to_string(slice.rescale_slope) + ", intercept " +
                                  std::to_string(slice.rescale_intercept) + " out of range");
  }
  // 16-bit data are decoded straight into `hu` and rescaled in place; 8-bit
  // data go through `buffer`.
  if (bytes == 1) buffer.resize(count);
  char* decoded = bytes == 2 ? reinterpret_cast<char*>(hu) : buffer.data();
  if (!image.GetBuffer(decoded)) {
    throw ParseError(name, 0, "cannot decode the pixel data: transfer syntax " + syntax +
                                  " is not supported by GDCM, or the data are damaged or cut short");
  }
  if (bytes == 2) {
    rescale<std::uint16_t>(decoded, count, format, slice, hu);
  } else {
    rescale<std::uint8_t>(decoded, count, format, slice, hu);
  }
}

}  // namespace vakhum
