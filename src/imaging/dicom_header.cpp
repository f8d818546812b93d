// DICOM image headers (PS3.3 C.7.6.2 Image Plane, C.7.6.3 Image Pixel,
// C.11.1 Modality LUT), read with GDCM up to, and without, the Pixel Data.
#include "vakhum/imaging/dicom_header.h"

#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <istream>
#include <memory>
#include <mutex>
#include <vector>

#include "vakhum/imaging/dicom_screen.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

const gdcm::Tag gdcm_pixel_data_tag(0x7fe0, 0x0010);

// GDCM reports to std::cerr by default; our messages say it better.
void silence_gdcm() {
  static std::once_flag once;
  std::call_once(once, [] {
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
    gdcm::Trace::DebugOff();
  });
}

class HeaderFields {
 public:
  HeaderFields(const gdcm::File& file, std::string name) : file_(file), name_(std::move(name)) { filter_.SetFile(file); }

  bool has(std::uint16_t group, std::uint16_t element) const {
    return file_.GetDataSet().FindDataElement(gdcm::Tag(group, element));
  }
  std::string text(std::uint16_t group, std::uint16_t element) const {
    if (!has(group, element)) return {};
    return std::string(trim(strip_padding(filter_.ToString(gdcm::Tag(group, element)))));
  }
  /// The backslash-separated numbers of a DS/IS/US element; `count` of them expected.
  std::vector<double> numbers(std::uint16_t group, std::uint16_t element, std::size_t count, const char* what) const {
    const std::string value = text(group, element);
    std::vector<double> result;
    std::size_t begin = 0;
    while (begin <= value.size() && !value.empty()) {
      const std::size_t end = std::min(value.find('\\', begin), value.size());
      double number = 0;
      if (!parse_number(trim(std::string_view(value).substr(begin, end - begin)), number)) {
        throw ParseError(name_, 0, std::string(what) + ": expected " + std::to_string(count) + " numbers, found '" +
                                       value + "'");
      }
      result.push_back(number);
      begin = end + 1;
    }
    if (result.size() != count) {
      throw ParseError(name_, 0, std::string(what) + ": expected " + std::to_string(count) + " numbers, found " +
                                     std::to_string(result.size()) + (value.empty() ? "" : " ('" + value + "')"));
    }
    return result;
  }
  double number_or(std::uint16_t group, std::uint16_t element, double fallback, const char* what) const {
    if (text(group, element).empty()) return fallback;
    return numbers(group, element, 1, what)[0];
  }

 private:
  static std::string_view strip_padding(const std::string& value) {
    std::string_view view(value);
    while (!view.empty() && view.back() == '\0') view.remove_suffix(1);
    return view;
  }
  const gdcm::File& file_;
  std::string name_;
  gdcm::StringFilter filter_;
};

// The error about byte `at` of the first fragment.
[[noreturn]] void fail_in_fragment(const DicomLayout& layout, const std::string& name, std::uint64_t at,
                                   const std::string& what) {
  throw ParseError(name, 0, "byte " + std::to_string(layout.first_fragment_offset + at) + ": " + what);
}

// The first bytes (at most `most`, 64 KiB unless told) of the first fragment
// of encapsulated Pixel Data, where a codestream's size header is.
std::string first_fragment_head(std::istream& in, const DicomLayout& layout, const std::string& name, const char* codec,
                                std::uint32_t most = 1 << 16) {
  const std::uint32_t length = std::min(layout.first_fragment_length, most);
  std::string bytes(length, '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(layout.first_fragment_offset));
  in.read(bytes.data(), static_cast<std::streamsize>(length));
  if (in.gcount() != static_cast<std::streamsize>(length)) {
    fail_in_fragment(layout, name, 0, std::string("cannot read the ") + codec + " stream");
  }
  return bytes;
}

// What a codestream holds against what the header says; an error at byte
// `at` of the first fragment when they differ.
void check_codestream_size(const DicomLayout& layout, const DicomSlice& slice, const std::string& name, const char* codec,
                           std::uint64_t at, unsigned components, std::uint64_t width, std::uint64_t height,
                           unsigned precision) {
  if (components != 1 || width != slice.columns || height != slice.rows || precision == 0 || precision > 16 ||
      (precision <= 8) != (slice.bits_allocated == 8)) {
    fail_in_fragment(layout, name, at,
                     std::string("the ") + codec + " codestream holds " + std::to_string(components) +
                         " component(s) of " + std::to_string(width) + " x " + std::to_string(height) + " pixels, " +
                         std::to_string(precision) + " bits; the header says 1 of " + std::to_string(slice.columns) +
                         " x " + std::to_string(slice.rows) + ", BitsAllocated " + std::to_string(slice.bits_allocated));
  }
}

// JPEG 2000 (ISO/IEC 15444-1 A.5.1 the SIZ marker segment, I.5 the JP2
// boxes). GDCM sizes its output from Rows, Columns and BitsAllocated but
// copies what the codestream holds, and asserts that it has SamplesPerPixel
// components (gdcmJPEG2000Codec.cxx, DecodeByStreamsCommon): a codestream of
// another size, depth or number of components overran the buffer (found by
// fuzzing). Its SIZ must agree with the header.
void check_jpeg2000_size(std::istream& in, const DicomLayout& layout, const DicomSlice& slice, const std::string& name) {
  const std::string bytes = first_fragment_head(in, layout, name, "JPEG 2000");
  const auto length = bytes.size();
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto fail = [&](std::uint64_t at, const std::string& what) { fail_in_fragment(layout, name, at, what); };
  std::size_t at = 0;  // the codestream in `bytes`
  static const unsigned char jp2_signature[12] = {0, 0, 0, 12, 'j', 'P', ' ', ' ', 0x0d, 0x0a, 0x87, 0x0a};
  if (length >= 12 && std::memcmp(b, jp2_signature, 12) == 0) {
    bool found = false;
    for (std::uint64_t pos = 0; pos + 8 <= length;) {
      std::uint64_t box = load_be32(b + pos), header = 8;
      if (box == 1) {
        if (pos + 16 > length) break;
        box = load_be64(b + pos + 8), header = 16;
      }
      if (std::memcmp(b + pos + 4, "jp2c", 4) == 0) {
        // GDCM asserts a jp2c box of 8 bytes or more and walks it to its stated end.
        if (box != 0 && (box < header || pos + box > layout.first_fragment_length)) {
          fail(pos, "the JP2 codestream box (jp2c) of " + std::to_string(box) + " bytes does not fit the fragment (" +
                        std::to_string(layout.first_fragment_length) + " bytes)");
        }
        at = static_cast<std::size_t>(pos + header);
        found = true;
        break;
      }
      if (box < header) break;  // 0: up to the end, and no jp2c before it
      pos += box;
    }
    if (!found) fail(0, "no codestream box (jp2c) in the first " + std::to_string(length) + " bytes of the JP2 stream");
  }
  if (at + 4 + 41 > length || b[at] != 0xff || b[at + 1] != 0x4f || b[at + 2] != 0xff || b[at + 3] != 0x51) {
    fail(at, "the JPEG 2000 codestream does not start with its SOC and SIZ markers");
  }
  const unsigned char* siz = b + at + 4;  // after the marker: Lsiz, Rsiz, Xsiz ...
  const std::uint32_t x = load_be32(siz + 4), y = load_be32(siz + 8), x0 = load_be32(siz + 12), y0 = load_be32(siz + 16);
  const unsigned components = load_be16(siz + 36);
  const unsigned precision = (siz[38] & 0x7fu) + 1u, dx = siz[39], dy = siz[40];
  const auto ceil_div = [](std::uint64_t a, std::uint64_t d) { return (a + d - 1) / d; };
  const std::uint64_t width = dx == 0 || x0 > x ? 0 : ceil_div(x, dx) - ceil_div(x0, dx);
  const std::uint64_t height = dy == 0 || y0 > y ? 0 : ceil_div(y, dy) - ceil_div(y0, dy);
  check_codestream_size(layout, slice, name, "JPEG 2000", at, components, width, height, precision);
  // GDCM then walks the marker segments itself, to SOD, for the COD's
  // transformation (gdcmJPEG2000Codec.cxx, parsej2k_imp), trusting each
  // length: one longer than the stream sent it past the end (SIGSEGV, found
  // by fuzzing). The same walk here, within the first fragment.
  for (std::size_t pos = at + 2;;) {  // after SOC
    if (pos + 2 > length) {
      if (length < layout.first_fragment_length) return;  // past the bytes read: a header over 64 KiB
      fail(pos, "the JPEG 2000 codestream ends before its first tile's data (SOD)");
    }
    const unsigned marker = load_be16(b + pos);
    pos += 2;
    if (marker == 0xff93) return;  // SOD
    const bool has_length = !((marker >= 0xff30 && marker <= 0xff3f) || marker == 0xff4f || marker == 0xffd9 ||
                              marker == 0xff92);
    if (!has_length) continue;
    if (pos + 2 > length) continue;  // the next turn ends the walk
    const std::size_t segment = load_be16(b + pos);
    if (segment < 2) fail(pos - 2, "a JPEG 2000 marker segment of length " + std::to_string(segment));
    if (marker == 0xff52 && (segment < 12 || pos + 12 > length)) {  // COD: Scod ... transformation at +11
      fail(pos - 2, "the JPEG 2000 COD marker segment is cut short");
    }
    if (pos + segment > length) {
      if (length < layout.first_fragment_length) return;
      fail(pos - 2, "a JPEG 2000 marker segment of " + std::to_string(segment) + " bytes runs past the end of the fragment (" +
                        std::to_string(layout.first_fragment_length) + " bytes)");
    }
    pos += segment;
  }
}

// check_jpeg_size's walk of the markers in `bytes`, the first bytes of the
// stream: true when done, false when it needs bytes past them and `more`
// says the fragment has them (an error otherwise).
bool walk_jpeg_header(const std::string& bytes, bool more, const DicomLayout& layout, const DicomSlice& slice,
                      const std::string& name, const char* codec, bool to_scan) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t length = bytes.size();
  const auto fail = [&](std::uint64_t at, const std::string& what) { fail_in_fragment(layout, name, at, what); };
  if (length < 2 || b[0] != 0xff || b[1] != 0xd8) fail(0, std::string("the ") + codec + " stream does not start with SOI");
  const std::string wanted = to_scan ? "scan header (SOS)" : "frame header";
  bool frame_seen = false;
  for (std::size_t at = 2;;) {
    if (at < length && b[at] != 0xff) {
      fail(at, std::string("expected a marker in the ") + codec + " stream, found byte " + std::to_string(b[at]) +
                   " (only fill bytes 0xFF may come between marker segments)");
    }
    while (at + 1 < length && b[at + 1] == 0xff) ++at;  // fill bytes
    if (at + 2 > length) {
      if (more) return false;
      fail(at, "no " + std::string(codec) + " " + wanted + " in the first " + std::to_string(length) + " bytes of the stream");
    }
    const unsigned marker = b[at + 1];
    if (marker == 0x00) fail(at, std::string("a stuffed zero (FF 00) where a marker of the ") + codec + " stream belongs");
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {  // TEM, RSTn: no length
      at += 2;
      continue;
    }
    if (marker == 0xd8 || marker == 0xd9 || (marker == 0xda && !frame_seen)) {
      fail(at, std::string("the ") + codec + " stream has no frame header before its " +
                   (marker == 0xda ? "scan" : marker == 0xd9 ? "end (EOI)" : "second SOI"));
    }
    if (at + 4 > length) {
      if (more) return false;
      fail(at, std::string("a ") + codec + " marker segment is cut short");
    }
    const std::size_t segment = load_be16(b + at + 2);
    if (segment < 2) fail(at, std::string("a ") + codec + " marker segment of length " + std::to_string(segment));
    if (at + 2 + segment > length) {
      if (more) return false;
      fail(at, std::string("a ") + codec + " marker segment of " + std::to_string(segment) + " bytes runs past the " +
                   std::to_string(length) + " bytes read of the stream");
    }
    if (marker == 0xda) return true;  // the scan header, after the frame header
    const bool frame = marker == 0xf7 || (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc);
    if (frame && !frame_seen) {
      if (segment < 8) fail(at, std::string("the ") + codec + " frame header is cut short");
      const unsigned char* f = b + at + 4;  // P, Y (2), X (2), Nf
      check_codestream_size(layout, slice, name, codec, at, f[5], load_be16(f + 3), load_be16(f + 1), f[0]);
      const bool progressive = marker == 0xc2 || marker == 0xc6 || marker == 0xca || marker == 0xce;
      if (progressive && f[0] > 12) {
        fail(at, "a progressive JPEG frame of " + std::to_string(f[0]) + " bits: GDCM decodes 8 or 12");
      }
      frame_seen = true;
      if (!to_scan) return true;
    }
    // JFIF APP0 (its 14 bytes, JFIF 1.02 p. 5): libjpeg warns of a major version other than 1.
    if (marker == 0xe0 && segment >= 16 && std::memcmp(b + at + 4, "JFIF", 5) == 0 && b[at + 9] != 1) {
      fail(at, "a JFIF APP0 of version " + std::to_string(b[at + 9]) + "." + std::to_string(b[at + 10]) +
                   ": libjpeg (and GDCM) take major version 1 only");
    }
    at += 2 + segment;
  }
}

// JPEG (ITU T.81 B.2.2 the frame header of SOF0-SOF15) and JPEG-LS (ITU
// T.87 C.2.2, the same fields after SOF55, 0xFFF7): P, Y, X, Nf. GDCM
// asserts that what libjpeg or CharLS decodes fits the buffer it sized from
// the header (gdcmBitmap.cxx, TryJPEGLSCodec: abort, found by fuzzing). The
// markers before the first frame header are walked by their lengths.
//
// For JPEG the walk goes on to the scan header (SOS), as libjpeg reads the
// stream's header: GDCM asserts that libjpeg gave no warning there
// (gdcmJPEGBITSCodec.hxx, GetHeaderInfo: abort, found by fuzzing), and it
// warns of bytes between marker segments (B.1.1.2: only fill bytes 0xFF may
// come between them) and of a JFIF APP0 of a major version other than 1.
// GDCM also asserts on a progressive frame of more than 12 bits.
void check_jpeg_size(std::istream& in, const DicomLayout& layout, const DicomSlice& slice, const std::string& name,
                     const char* codec) {
  const bool to_scan = std::string_view(codec) == "JPEG";
  // The first 64 KiB hold a header but for large APPn segments; for JPEG,
  // up to 1 MiB is read when the walk goes past them.
  const std::uint32_t largest = to_scan ? 1u << 20 : 1u << 16;
  for (std::uint32_t most = 1u << 16;; most = largest) {
    const std::string bytes = first_fragment_head(in, layout, name, codec, most);
    const bool more = bytes.size() < std::min(layout.first_fragment_length, largest);  // to read, if need be
    if (walk_jpeg_header(bytes, more, layout, slice, name, codec, to_scan)) return;
  }
}

// RLE Lossless (PS3.5 G.5 the RLE header, G.3.2 the decoder; A.4.2: one
// fragment a frame). GDCM trusts the header: it reads Offset[i] for as many
// segments as NumSegments says, past its 15 (SIGSEGV in
// RLECodec::DecodeByStreams, found by fuzzing), divides by it, and asserts
// that each segment decodes to exactly Rows x Columns bytes. The same decode
// is walked here, bounded by the fragment, without its output.
void check_rle_segments(std::istream& in, const DicomLayout& layout, const DicomSlice& slice, const std::string& name) {
  const auto fail = [&](std::uint64_t at, const std::string& what) { fail_in_fragment(layout, name, at, what); };
  if (layout.fragments != 1) {
    fail(0, "RLE Lossless Pixel Data in " + std::to_string(layout.fragments) + " fragments: one frame is one fragment (PS3.5 A.4.2)");
  }
  const std::string bytes = first_fragment_head(in, layout, name, "RLE", layout.first_fragment_length);
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t length = bytes.size();
  if (length < 64) fail(0, "the RLE header (64 bytes) is cut short: the fragment holds " + std::to_string(length));
  const std::uint32_t segments = load_le32(b);
  const unsigned expected = slice.bits_allocated / 8u;  // one segment a byte of the single sample
  if (segments != expected) {
    fail(0, "the RLE header holds " + std::to_string(segments) + " segment(s); BitsAllocated " +
                std::to_string(slice.bits_allocated) + " needs " + std::to_string(expected));
  }
  if (load_le32(b + 4) != 64) fail(4, "the first RLE segment starts at byte " + std::to_string(load_le32(b + 4)) + ", not 64");
  const std::uint64_t segment_bytes = std::uint64_t{slice.rows} * slice.columns;
  for (unsigned i = 0; i < segments; ++i) {
    std::size_t at = load_le32(b + 4 + 4 * i);
    if (at >= length) {
      fail(4 + 4 * i, "RLE segment " + std::to_string(i + 1) + " starts at byte " + std::to_string(at) + " of a " +
                          std::to_string(length) + "-byte fragment");
    }
    std::uint64_t out = 0;
    while (out < segment_bytes) {
      if (at >= length) {
        fail(at, "RLE segment " + std::to_string(i + 1) + " ends after " + std::to_string(out) + " of its " +
                     std::to_string(segment_bytes) + " bytes");
      }
      const int n = static_cast<signed char>(b[at]);
      const std::size_t run = n >= 0 ? n + 1u : n == -128 ? 0u : 1u - n;
      const std::size_t source = n >= 0 ? run : n == -128 ? 0u : 1u;  // bytes after the count
      if (at + 1 + source > length) {
        fail(at, "a run of RLE segment " + std::to_string(i + 1) + " is cut short by the end of the fragment");
      }
      if (out + run > segment_bytes) {
        fail(at, "RLE segment " + std::to_string(i + 1) + " decodes to more than its " + std::to_string(segment_bytes) +
                     " bytes (Rows x Columns)");
      }
      out += run;
      at += 1 + source;
    }
  }
}

int integer_or_zero(const HeaderFields& fields, std::uint16_t group, std::uint16_t element, const char* what) {
  return static_cast<int>(fields.number_or(group, element, 0.0, what));
}

}  // namespace

std::string transfer_syntax_name(const std::string& uid) {
  gdcm::UIDs uids;
  if (!uids.SetFromUID(uid.c_str()) || uids.GetName() == nullptr) return uid;
  return uids.GetName();
}

DicomSlice read_dicom_header(const std::filesystem::path& file) {
  silence_gdcm();
  const std::string name = file.string();
  const std::unique_ptr<std::istream> input = open_input_stream(file);  // a file or an archive member
  // Every length checked against the file before GDCM allocates any
  // (dicom_screen.h): GDCM only reads well-formed element streams.
  const DicomLayout layout = screen_dicom(*input, name);
  gdcm::Reader reader;
  reader.SetStream(*input);
  if (!reader.ReadUpToTag(gdcm_pixel_data_tag, {gdcm_pixel_data_tag})) {
    throw ParseError(name, 0, "GDCM cannot read the data set (transfer syntax " +
                                  (layout.transfer_syntax.empty() ? std::string("of a bare data set") : layout.transfer_syntax) + ")");
  }
  const gdcm::File& dicom = reader.GetFile();
  const HeaderFields fields(dicom, name);
  DicomSlice slice;
  slice.file = file;
  slice.transfer_syntax = dicom.GetHeader().GetDataSetTransferSyntax().GetString() ?
                              dicom.GetHeader().GetDataSetTransferSyntax().GetString() : "";
  while (!slice.transfer_syntax.empty() && (slice.transfer_syntax.back() == '\0' || slice.transfer_syntax.back() == ' ')) {
    slice.transfer_syntax.pop_back();
  }

  // Image Pixel module: a single-frame grey-level image.
  const std::string sop_class = fields.text(0x0008, 0x0016);
  const std::uint64_t offset = layout.pixel_offset;
  if (!fields.has(0x0028, 0x0010) || !fields.has(0x0028, 0x0011) || offset == 0) {
    throw ParseError(name, 0, "not an image: no Rows, Columns or Pixel Data" +
                                  (sop_class.empty() ? std::string() : " (SOP Class " + sop_class + ")"));
  }
  if (reader.GetStreamCurrentPosition() != offset) {
    // GDCM stops at the first tag from (7FE0,0010) on: a later tag before the Pixel Data.
    throw ParseError(name, 0, "byte " + std::to_string(reader.GetStreamCurrentPosition()) +
                                  ": data elements out of order: GDCM stops here, the Pixel Data are at byte " +
                                  std::to_string(offset));
  }
  slice.rows = static_cast<std::uint32_t>(fields.numbers(0x0028, 0x0010, 1, "Rows (0028,0010)")[0]);
  slice.columns = static_cast<std::uint32_t>(fields.numbers(0x0028, 0x0011, 1, "Columns (0028,0011)")[0]);
  slice.bits_allocated = static_cast<std::uint16_t>(fields.number_or(0x0028, 0x0100, 0, "BitsAllocated (0028,0100)"));
  slice.pixel_representation =
      static_cast<std::uint16_t>(fields.number_or(0x0028, 0x0103, 0, "PixelRepresentation (0028,0103)"));
  const double samples = fields.number_or(0x0028, 0x0002, 1, "SamplesPerPixel (0028,0002)");
  const double frames = fields.number_or(0x0028, 0x0008, 1, "NumberOfFrames (0028,0008)");
  if (slice.rows == 0 || slice.columns == 0 || slice.rows > 65535 || slice.columns > 65535) {
    throw ParseError(name, 0, "Rows and Columns must be 1 to 65535, found " + std::to_string(slice.rows) + " x " +
                                  std::to_string(slice.columns));
  }
  if (samples != 1) throw ParseError(name, 0, "not a grey-level image: SamplesPerPixel is " + fields.text(0x0028, 0x0002));
  if (frames != 1) throw ParseError(name, 0, "multi-frame images are not supported: NumberOfFrames is " + fields.text(0x0028, 0x0008));
  if (slice.bits_allocated != 8 && slice.bits_allocated != 16) {
    throw ParseError(name, 0, "BitsAllocated must be 8 or 16, found " + std::to_string(slice.bits_allocated));
  }
  // PS3.3 C.7.6.3.1.1: the stored bits lie within the allocated ones and end
  // at HighBit. Refused here, not when decoding, so that the scan lists it.
  const double bits_stored = fields.number_or(0x0028, 0x0101, slice.bits_allocated, "BitsStored (0028,0101)");
  const double high_bit = fields.number_or(0x0028, 0x0102, bits_stored - 1, "HighBit (0028,0102)");
  if (!(bits_stored >= 1 && bits_stored <= slice.bits_allocated && bits_stored == std::floor(bits_stored)) ||
      !(high_bit >= bits_stored - 1 && high_bit < slice.bits_allocated && high_bit == std::floor(high_bit))) {
    throw ParseError(name, 0, "BitsStored (0028,0101) " + format_shortest(bits_stored) + " and HighBit (0028,0102) " +
                                  format_shortest(high_bit) + " do not fit BitsAllocated " +
                                  std::to_string(slice.bits_allocated) +
                                  ": expected 1 <= BitsStored <= BitsAllocated and BitsStored - 1 <= HighBit < BitsAllocated");
  }
  slice.bits_stored = static_cast<std::uint16_t>(bits_stored);
  slice.high_bit = static_cast<std::uint16_t>(high_bit);

  // Native pixel data must all be there (the screen checked that the value
  // fits in the file); encapsulated data are checked when decoded. A
  // compressed slice may not claim more than 1000 times its file size: no
  // allocation is sized by a header alone.
  const gdcm::TransferSyntax syntax = dicom.GetHeader().GetDataSetTransferSyntax();
  const std::uint64_t decoded_bytes = std::uint64_t{slice.rows} * slice.columns * (slice.bits_allocated / 8);
  const std::uint64_t size = layout.file_size;
  slice.pixel_offset = offset;
  if (syntax.IsEncapsulated() != layout.encapsulated) {
    throw ParseError(name, 0, "byte " + std::to_string(offset) + ": " +
                                  (layout.encapsulated ? "Pixel Data in fragments with the native transfer syntax "
                                                       : "Pixel Data of defined length with the encapsulated transfer syntax ") +
                                  transfer_syntax_name(slice.transfer_syntax));
  }
  if (layout.encapsulated) {
    if (decoded_bytes > 1000 * size) {
      throw ParseError(name, 0, "byte " + std::to_string(offset) + ": " + std::to_string(slice.rows) + " x " +
                                    std::to_string(slice.columns) + " pixels cannot come out of a " +
                                    std::to_string(size) + "-byte file");
    }
    if (layout.fragments == 0) throw ParseError(name, 0, "byte " + std::to_string(offset) + ": no fragment in the Pixel Data");
    if (syntax == gdcm::TransferSyntax::JPEG2000Lossless || syntax == gdcm::TransferSyntax::JPEG2000 ||
        syntax == gdcm::TransferSyntax::JPEG2000Part2Lossless || syntax == gdcm::TransferSyntax::JPEG2000Part2) {
      check_jpeg2000_size(*input, layout, slice, name);
    } else if (syntax == gdcm::TransferSyntax::JPEGLSLossless || syntax == gdcm::TransferSyntax::JPEGLSNearLossless) {
      check_jpeg_size(*input, layout, slice, name, "JPEG-LS");
    } else if (syntax == gdcm::TransferSyntax::JPEGBaselineProcess1 || syntax == gdcm::TransferSyntax::JPEGExtendedProcess2_4 ||
               syntax == gdcm::TransferSyntax::JPEGExtendedProcess3_5 ||
               syntax == gdcm::TransferSyntax::JPEGSpectralSelectionProcess6_8 ||
               syntax == gdcm::TransferSyntax::JPEGFullProgressionProcess10_12 ||
               syntax == gdcm::TransferSyntax::JPEGLosslessProcess14 || syntax == gdcm::TransferSyntax::JPEGLosslessProcess14_1) {
      check_jpeg_size(*input, layout, slice, name, "JPEG");
    } else if (syntax == gdcm::TransferSyntax::RLELossless) {
      check_rle_segments(*input, layout, slice, name);
    }
  } else {
    slice.pixel_bytes = decoded_bytes;
    if (layout.pixel_length < slice.pixel_bytes) {
      throw ParseError(name, 0, "byte " + std::to_string(offset) + ": Pixel Data holds " +
                                    std::to_string(layout.pixel_length) + " bytes, " + std::to_string(slice.pixel_bytes) +
                                    " expected for " + std::to_string(slice.rows) + " x " + std::to_string(slice.columns) +
                                    " pixels");
    }
  }

  // Identification.
  slice.study_uid = fields.text(0x0020, 0x000d);
  slice.series_uid = fields.text(0x0020, 0x000e);
  slice.frame_of_reference_uid = fields.text(0x0020, 0x0052);
  slice.sop_instance_uid = fields.text(0x0008, 0x0018);
  slice.modality = fields.text(0x0008, 0x0060);
  slice.series_description = fields.text(0x0008, 0x103e);
  slice.series_number = integer_or_zero(fields, 0x0020, 0x0011, "SeriesNumber (0020,0011)");
  slice.instance_number = integer_or_zero(fields, 0x0020, 0x0013, "InstanceNumber (0020,0013)");

  // Image Plane module: the geometry in the CT frame.
  if (!fields.has(0x0020, 0x0032) || !fields.has(0x0020, 0x0037)) {
    throw ParseError(name, 0, "no ImagePositionPatient (0020,0032) or ImageOrientationPatient (0020,0037): "
                              "the slice cannot be placed in the CT frame");
  }
  const auto ipp = fields.numbers(0x0020, 0x0032, 3, "ImagePositionPatient (0020,0032)");
  const auto iop = fields.numbers(0x0020, 0x0037, 6, "ImageOrientationPatient (0020,0037)");
  slice.position = Eigen::Vector3d(ipp[0], ipp[1], ipp[2]);
  slice.row_direction = Eigen::Vector3d(iop[0], iop[1], iop[2]);
  slice.column_direction = Eigen::Vector3d(iop[3], iop[4], iop[5]);
  if (std::abs(slice.row_direction.norm() - 1) > 1e-3 || std::abs(slice.column_direction.norm() - 1) > 1e-3 ||
      std::abs(slice.row_direction.dot(slice.column_direction)) > 1e-3) {
    throw ParseError(name, 0, "ImageOrientationPatient (0020,0037) is not two orthogonal unit vectors: '" +
                                  fields.text(0x0020, 0x0037) + "'");
  }
  slice.row_direction.normalize();
  slice.column_direction = (slice.column_direction - slice.row_direction * slice.row_direction.dot(slice.column_direction)).normalized();
  const auto spacing = fields.numbers(0x0028, 0x0030, 2, "PixelSpacing (0028,0030)");
  if (!(spacing[0] > 0) || !(spacing[1] > 0)) {
    throw ParseError(name, 0, "PixelSpacing (0028,0030) must be positive, found '" + fields.text(0x0028, 0x0030) + "'");
  }
  slice.row_spacing = spacing[0];
  slice.column_spacing = spacing[1];
  slice.slice_thickness = fields.number_or(0x0018, 0x0050, 0.0, "SliceThickness (0018,0050)");
  slice.gantry_tilt = fields.number_or(0x0018, 0x1120, 0.0, "GantryDetectorTilt (0018,1120)");

  // Modality LUT: stored value -> HU.
  // Beyond dicom_max_rescale every HU would be clamped (int16) and the
  // arithmetic would leave the range of the integer casts.
  slice.rescale_slope = fields.number_or(0x0028, 0x1053, 1.0, "RescaleSlope (0028,1053)");
  slice.rescale_intercept = fields.number_or(0x0028, 0x1052, 0.0, "RescaleIntercept (0028,1052)");
  if (slice.rescale_slope == 0) throw ParseError(name, 0, "RescaleSlope (0028,1053) is 0");
  if (!(std::abs(slice.rescale_slope) <= dicom_max_rescale)) {
    throw ParseError(name, 0, "RescaleSlope (0028,1053) '" + fields.text(0x0028, 0x1053) + "' is out of range: at most " +
                                  format_shortest(dicom_max_rescale) + " in magnitude");
  }
  if (!(std::abs(slice.rescale_intercept) <= dicom_max_rescale)) {
    throw ParseError(name, 0, "RescaleIntercept (0028,1052) '" + fields.text(0x0028, 0x1052) +
                                  "' is out of range: at most " + format_shortest(dicom_max_rescale) + " in magnitude");
  }
  return slice;
}

}  // namespace vakhum
