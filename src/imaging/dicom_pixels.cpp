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

// Where the stored bits lie in an allocated pixel (PS3.5 §8.1.1).
struct StoredBits {
  unsigned stored = 16;   ///< BitsStored
  unsigned high_bit = 15; ///< HighBit
  bool is_signed = false; ///< PixelRepresentation 1
};

// Stored values (BitsStored bits ending at HighBit) of one pixel format -> HU.
// The caller has checked 1 <= BitsStored <= HighBit + 1 <= 8 * sizeof(Stored).
template <typename Stored>
void rescale(const char* data, std::size_t count, const StoredBits& format, const DicomSlice& slice, std::int16_t* hu) {
  const unsigned stored_bits = format.stored;
  const unsigned shift = format.high_bit + 1u - stored_bits;
  const bool is_signed = format.is_signed;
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

// The rescale's range checks, and the rescale of `decoded` (bytes a pixel) into `hu`.
void check_and_rescale(const DicomSlice& slice, const std::string& name, unsigned bytes, const StoredBits& bits,
                       const char* decoded, std::int16_t* hu) {
  const std::size_t count = std::size_t{slice.rows} * slice.columns;
  // The same bounds as read_dicom_header's: a shift or a mask out of them wraps.
  if (bits.stored < 1 || bits.stored > 8u * bytes || bits.high_bit + 1u < bits.stored || bits.high_bit >= 8u * bytes) {
    throw ParseError(name, 0, "BitsStored " + std::to_string(bits.stored) + " and HighBit " + std::to_string(bits.high_bit) +
                                  " do not fit " + std::to_string(8u * bytes) + "-bit pixels");
  }
  if (!std::isfinite(slice.rescale_slope) || slice.rescale_slope == 0 || !std::isfinite(slice.rescale_intercept) ||
      std::abs(slice.rescale_slope) > dicom_max_rescale || std::abs(slice.rescale_intercept) > dicom_max_rescale) {
    throw ParseError(name, 0, "rescale slope " + std::to_string(slice.rescale_slope) + ", intercept " +
                                  std::to_string(slice.rescale_intercept) + " out of range");
  }
  if (bytes == 2) {
    rescale<std::uint16_t>(decoded, count, bits, slice, hu);
  } else {
    rescale<std::uint8_t>(decoded, count, bits, slice, hu);
  }
}

// Native little-endian pixel data (Implicit or Explicit VR Little Endian,
// PS3.5 A.1, A.2): the value is the pixels themselves, row by row, at the
// offset the header's screen found. They are read straight into `hu` (or
// `buffer` for 8-bit data), with no parse of the data set and no copy.
bool native_little_endian(const DicomSlice& slice) {
  return slice.pixel_bytes > 0 && (slice.bits_allocated == 8 || slice.bits_allocated == 16) &&
         (slice.transfer_syntax == "1.2.840.10008.1.2" || slice.transfer_syntax == "1.2.840.10008.1.2.1");
}

void read_native_pixels(const DicomSlice& slice, const std::string& name, std::int16_t* hu, std::vector<char>& buffer) {
  const unsigned bytes = slice.bits_allocated / 8u;
  const std::size_t length = std::size_t{slice.rows} * slice.columns * bytes;
  if (slice.pixel_bytes != length) {
    throw ParseError(name, 0, "byte " + std::to_string(slice.pixel_offset) + ": " + std::to_string(slice.pixel_bytes) +
                                  " bytes of pixel data for " + std::to_string(slice.rows) + " x " +
                                  std::to_string(slice.columns) + " pixels of " + std::to_string(bytes) + " byte(s)");
  }
  if (bytes == 1) buffer.resize(length);
  char* decoded = bytes == 2 ? reinterpret_cast<char*>(hu) : buffer.data();
  const std::unique_ptr<std::istream> input = open_input_stream(slice.file);  // a file or an archive member
  input->seekg(static_cast<std::streamoff>(slice.pixel_offset));
  input->read(decoded, static_cast<std::streamsize>(length));
  if (static_cast<std::size_t>(input->gcount()) != length) {
    throw ParseError(name, 0, "byte " + std::to_string(slice.pixel_offset) + ": pixel data cut short: " +
                                  std::to_string(length) + " bytes expected, " + std::to_string(input->gcount()) +
                                  " present");
  }
  check_and_rescale(slice, name, bytes, {slice.bits_stored, slice.high_bit, slice.pixel_representation == 1}, decoded, hu);
}

}  // namespace

void decode_dicom_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer) {
  const std::string name = slice.file.string();
  if (native_little_endian(slice)) {
    read_native_pixels(slice, name, hu, buffer);
    return;
  }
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
  // 16-bit data are decoded straight into `hu` and rescaled in place; 8-bit
  // data go through `buffer`.
  if (bytes == 1) buffer.resize(count);
  char* decoded = bytes == 2 ? reinterpret_cast<char*>(hu) : buffer.data();
  if (!image.GetBuffer(decoded)) {
    throw ParseError(name, 0, "cannot decode the pixel data: transfer syntax " + syntax +
                                  " is not supported by GDCM, or the data are damaged or cut short");
  }
  check_and_rescale(slice, name, bytes,
                    {format.GetBitsStored(), format.GetHighBit(), format.GetPixelRepresentation() == 1}, decoded, hu);
}

}  // namespace vakhum
