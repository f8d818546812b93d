// Hostile inputs for the CT readers (issue 13, §1): DICOM element streams
// that aborted GDCM or made it allocate gigabytes, rescale and bit layouts
// that wrapped the pixel arithmetic, NIfTI vox_offset and NRRD sizes that
// were trusted before they were checked. Every input is built here, byte by
// byte; each must become a ParseError naming the file and the byte (or
// line), and, for DICOM, one listed problem of the scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "../test_support/libzip_writer.h"
#include "../test_support/scratch.h"
#include "synthetic_ct.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/imaging/dicom_pixels.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/dicom_screen.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/gzip.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// ---------------------------------------------------------------- DICOM bytes

/// A DICOM element stream written byte by byte, little endian unless told.
class DicomBytes {
 public:
  explicit DicomBytes(bool big_endian = false) : big_(big_endian) {}

  DicomBytes& raw(std::string_view bytes) {
    bytes_ += bytes;
    return *this;
  }
  DicomBytes& u16(std::uint16_t v) {
    const char b[2] = {static_cast<char>(big_ ? v >> 8 : v & 0xff), static_cast<char>(big_ ? v & 0xff : v >> 8)};
    return raw({b, 2});
  }
  DicomBytes& u32(std::uint32_t v) {
    return big_ ? u16(static_cast<std::uint16_t>(v >> 16)).u16(static_cast<std::uint16_t>(v))
                : u16(static_cast<std::uint16_t>(v)).u16(static_cast<std::uint16_t>(v >> 16));
  }
  DicomBytes& tag(std::uint16_t group, std::uint16_t element) { return u16(group).u16(element); }

  /// An explicit VR element header declaring `length` (a lie is allowed).
  DicomBytes& explicit_header(std::uint16_t group, std::uint16_t element, std::string_view vr, std::uint32_t length) {
    tag(group, element).raw(vr);
    static const std::string_view long_vrs[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    if (std::find(std::begin(long_vrs), std::end(long_vrs), vr) != std::end(long_vrs)) return u16(0).u32(length);
    return u16(static_cast<std::uint16_t>(length));
  }
  DicomBytes& explicit_element(std::uint16_t group, std::uint16_t element, std::string_view vr, std::string_view value) {
    return explicit_header(group, element, vr, static_cast<std::uint32_t>(value.size())).raw(value);
  }
  DicomBytes& implicit_header(std::uint16_t group, std::uint16_t element, std::uint32_t length) {
    return tag(group, element).u32(length);
  }
  DicomBytes& implicit_element(std::uint16_t group, std::uint16_t element, std::string_view value) {
    return implicit_header(group, element, static_cast<std::uint32_t>(value.size())).raw(value);
  }
  /// An element of this stream's VR encoding.
  DicomBytes& element(bool explicit_vr, std::uint16_t group, std::uint16_t element_number, std::string_view vr,
                      std::string_view value) {
    return explicit_vr ? explicit_element(group, element_number, vr, value) : implicit_element(group, element_number, value);
  }
  DicomBytes& item(std::uint32_t length) { return tag(0xfffe, 0xe000).u32(length); }
  DicomBytes& item_end() { return tag(0xfffe, 0xe00d).u32(0); }
  DicomBytes& sequence_end() { return tag(0xfffe, 0xe0dd).u32(0); }

  std::size_t size() const { return bytes_.size(); }
  const std::string& str() const { return bytes_; }

 private:
  bool big_;
  std::string bytes_;
};

constexpr std::uint32_t undefined = 0xffffffffu;

std::string even(std::string value, char pad = ' ') {
  if (value.size() % 2 != 0) value += pad;
  return value;
}
std::string le16(std::uint16_t v) { return DicomBytes().u16(v).str(); }

/// 128 zero bytes, "DICM" and a File Meta Information naming `syntax`.
std::string part10_start(const std::string& syntax) {
  DicomBytes meta;
  meta.explicit_element(0x0002, 0x0001, "OB", std::string("\0\1", 2));
  meta.explicit_element(0x0002, 0x0010, "UI", even(syntax, '\0'));
  DicomBytes file;
  file.raw(std::string(128, '\0')).raw("DICM");
  file.explicit_element(0x0002, 0x0000, "UL", DicomBytes().u32(static_cast<std::uint32_t>(meta.size())).str());
  return file.raw(meta.str()).str();
}

const std::string explicit_le = "1.2.840.10008.1.2.1";
const std::string jpeg_lossless = "1.2.840.10008.1.2.4.70";

struct SliceOptions {
  bool explicit_vr = true;
  bool part10 = true;       ///< else a bare data set
  std::string intercept = "-1024";
  std::uint16_t bits_stored = 16;
  std::uint16_t high_bit = 15;
  std::string slope_vr = "DS";     ///< RescaleSlope's VR (explicit VR)
  std::string columns = le16(2);   ///< Columns' value
  /// Elements written between Modality and the image module (sequences, lies).
  std::string extra = {};
};

/// A 2 x 2 CT slice, stored values 1024, 1034, 1124, 2024 (HU 0, 10, 100, 1000
/// with the default rescale): the image modules in the fewest elements.
std::string ct_slice(const SliceOptions& o = {}) {
  const bool x = o.explicit_vr;
  DicomBytes b;
  b.element(x, 0x0008, 0x0016, "UI", even("1.2.840.10008.5.1.4.1.1.2", '\0'));
  b.element(x, 0x0008, 0x0018, "UI", even("1.2.3.4.5", '\0'));
  b.element(x, 0x0008, 0x0060, "CS", "CT");
  b.raw(o.extra);
  b.element(x, 0x0020, 0x000d, "UI", even("1.2.3.4.6", '\0'));
  b.element(x, 0x0020, 0x000e, "UI", even("1.2.3.4.7", '\0'));
  b.element(x, 0x0020, 0x0032, "DS", even("0\\0\\5"));
  b.element(x, 0x0020, 0x0037, "DS", even("1\\0\\0\\0\\1\\0"));
  b.element(x, 0x0028, 0x0002, "US", le16(1));
  b.element(x, 0x0028, 0x0004, "CS", even("MONOCHROME2"));
  b.element(x, 0x0028, 0x0010, "US", le16(2));
  b.element(x, 0x0028, 0x0011, "US", o.columns);
  b.element(x, 0x0028, 0x0030, "DS", even("0.5\\0.5"));
  b.element(x, 0x0028, 0x0100, "US", le16(16));
  b.element(x, 0x0028, 0x0101, "US", le16(o.bits_stored));
  b.element(x, 0x0028, 0x0102, "US", le16(o.high_bit));
  b.element(x, 0x0028, 0x0103, "US", le16(0));
  b.element(x, 0x0028, 0x1052, "DS", even(o.intercept));
  b.element(x, 0x0028, 0x1053, o.slope_vr, even("1"));
  b.element(x, 0x7fe0, 0x0010, "OW", le16(1024) + le16(1034) + le16(1124) + le16(2024));
  return (o.part10 ? part10_start(x ? explicit_le : "1.2.840.10008.1.2") : std::string()) + b.str();
}

/// The ParseError message of reading `file`'s header; fails the test if it reads.
std::string header_error(const std::filesystem::path& file) {
  try {
    read_dicom_header(file);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 0u);
    return e.what();
  }
  ADD_FAILURE() << file << " was read";
  return {};
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

std::vector<std::int16_t> decode(const DicomSlice& slice) {
  std::vector<std::int16_t> hu(std::size_t{slice.rows} * slice.columns);
  std::vector<char> buffer;
  decode_dicom_pixels(slice, hu.data(), buffer);
  return hu;
}

// The inputs built here are what the screen lets through: GDCM reads them.
TEST(DicomScreen, the_slices_built_byte_by_byte_read_and_decode_explicit_implicit_and_bare) {
  ScratchDirectory scratch;
  const std::vector<std::int16_t> expected = {0, 10, 100, 1000};
  for (const bool explicit_vr : {true, false}) {
    for (const bool part10 : {true, false}) {
      const auto file = scratch.write("slice", ct_slice({.explicit_vr = explicit_vr, .part10 = part10}));
      const DicomSlice slice = read_dicom_header(file);
      EXPECT_EQ(slice.rows, 2u);
      EXPECT_DOUBLE_EQ(slice.position.z(), 5.0);
      EXPECT_EQ(decode(slice), expected) << "explicit " << explicit_vr << ", part 10 " << part10;
    }
  }
}

TEST(DicomScreen, nested_sequences_of_defined_and_undefined_length_are_walked_and_read) {
  ScratchDirectory scratch;
  for (const bool x : {true, false}) {
    // (0008,1140) of undefined length: an item of undefined length holding a
    // sequence of defined length with one item of defined length; then an
    // empty item of defined length.
    DicomBytes inner_item;
    inner_item.element(x, 0x0008, 0x1150, "UI", even("1.2.840.10008.5.1.4.1.1.2", '\0'));
    DicomBytes inner_sequence;
    inner_sequence.item(static_cast<std::uint32_t>(inner_item.size())).raw(inner_item.str());
    DicomBytes extra;
    if (x) {
      extra.explicit_header(0x0008, 0x1140, "SQ", undefined);
    } else {
      extra.implicit_header(0x0008, 0x1140, undefined);
    }
    extra.item(undefined);
    if (x) {
      extra.explicit_header(0x0008, 0x1250, "SQ", static_cast<std::uint32_t>(inner_sequence.size()));
    } else {
      extra.implicit_header(0x0008, 0x1250, static_cast<std::uint32_t>(inner_sequence.size()));
    }
    extra.raw(inner_sequence.str()).item_end().item(0).sequence_end();
    const auto file = scratch.write("nested", ct_slice({.explicit_vr = x, .extra = extra.str()}));
    std::ifstream in(file, std::ios::binary);
    const DicomLayout layout = screen_dicom(in, file.string());
    EXPECT_EQ(layout.explicit_vr, x);
    EXPECT_EQ(layout.pixel_length, 8u);
    EXPECT_EQ(decode(read_dicom_header(file)), (std::vector<std::int16_t>{0, 10, 100, 1000}));
  }
}

// GDCM (Debian, with assertions) aborted the process on both: SIGABRT in
// ExplicitDataElement::ReadPreValue, "Should not happen".
TEST(DicomScreen, a_data_element_cut_short_at_the_end_of_the_file_is_a_parse_error_with_its_byte) {
  ScratchDirectory scratch;
  const std::string start = part10_start(explicit_le) + DicomBytes().explicit_element(0x0008, 0x0060, "CS", "CT").str();
  const auto tag_only = scratch.write("tag4", start + DicomBytes().tag(0x7fe0, 0x0010).str());
  EXPECT_CONTAINS(header_error(tag_only), "byte " + std::to_string(start.size()) +
                                              ": a data element cut short: its header needs at least 8 bytes, 4 left "
                                              "before the end of the file");
  const auto tag_and_vr = scratch.write("tag8", start + DicomBytes().tag(0x7fe0, 0x0010).raw("OW").u16(0).str());
  EXPECT_CONTAINS(header_error(tag_and_vr), "byte " + std::to_string(start.size()) +
                                                ": (7FE0,0010) OW: a data element cut short: its header needs 12 bytes, 8 left");
}

// GDCM: SIGABRT in VR16ExplicitDataElement::ReadPreValue after its
// "explicit/implicit" repair attempts.
TEST(DicomScreen, a_bare_data_set_that_switches_between_explicit_and_implicit_vr_is_refused_at_the_switch) {
  ScratchDirectory scratch;
  DicomBytes explicit_first;
  explicit_first.explicit_element(0x0008, 0x0005, "CS", "ISO_IR 100");
  const std::size_t at = explicit_first.size();
  explicit_first.implicit_element(0x0008, 0x0016, even("1.2.840.10008.5.1.4.1.1.2", '\0'));
  explicit_first.implicit_element(0x0028, 0x0010, le16(2));
  const std::string message = header_error(scratch.write("mixed", explicit_first.str()));
  EXPECT_CONTAINS(message, "byte " + std::to_string(at) + ": (0008,0016): bytes 1A 00 is not a VR");
  EXPECT_CONTAINS(message, "an implicit VR element mixed in?");

  DicomBytes implicit_first;
  implicit_first.implicit_element(0x0008, 0x0005, "ISO_IR 100");
  const std::size_t at2 = implicit_first.size();
  implicit_first.explicit_element(0x0008, 0x0016, "UI", even("1.2.840.10008.5.1.4.1.1.2", '\0'));
  const std::string message2 = header_error(scratch.write("mixed2", implicit_first.str()));
  EXPECT_CONTAINS(message2, "byte " + std::to_string(at2) + ": (0008,0016): value length");
  EXPECT_CONTAINS(message2, "goes past the end of the file");
  EXPECT_CONTAINS(message2, "(an explicit VR element in an implicit VR data set?)");
}

// GDCM allocated the declared length before reading it: 1.4 GB and 7 s, or
// 4.2 GB, 19 s and an abort, for files of a few dozen bytes.
TEST(DicomScreen, declared_lengths_of_gigabytes_in_a_small_file_are_refused_before_any_allocation) {
  ScratchDirectory scratch;
  const std::string start = part10_start(explicit_le) + DicomBytes().explicit_element(0x0008, 0x0060, "CS", "CT").str();
  for (const std::uint32_t length : {0x55555554u, 0xfffffffeu}) {
    const auto file = scratch.write("huge", start + DicomBytes().explicit_header(0x0009, 0x1010, "OB", length).raw("abcd").str());
    const auto begin = std::chrono::steady_clock::now();
    EXPECT_CONTAINS(header_error(file), "byte " + std::to_string(start.size()) + ": (0009,1010) OB: value length " +
                                            std::to_string(length) + " goes past the end of the file (4 bytes left)");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 1.0);
  }
  // Implicit VR, inside an item of a sequence: bounded by the item.
  DicomBytes nested;
  nested.implicit_element(0x0008, 0x0005, "ISO_IR 100").implicit_header(0x0008, 0x1140, undefined).item(16);
  const std::size_t at = nested.size();
  nested.implicit_header(0x0008, 0x1150, 0x55555554u).raw("12345678").item_end().sequence_end();
  EXPECT_CONTAINS(header_error(scratch.write("nested", nested.str())),
                  "byte " + std::to_string(at) + ": (0008,1150): value length 1431655764 goes past the end of the item at byte " +
                      std::to_string(at - 8) + " (8 bytes left)");
}

TEST(DicomScreen, sequences_items_and_fragments_that_break_the_grammar_are_refused_with_their_byte) {
  ScratchDirectory scratch;
  const auto refused = [&](const std::string& extra, const std::string& part) {
    EXPECT_CONTAINS(header_error(scratch.write("bad", ct_slice({.extra = extra}))), part);
  };
  // The extra elements start just after Modality (0008,0060) CS "CT".
  const std::string modality = DicomBytes().explicit_element(0x0008, 0x0060, "CS", "CT").str();
  const std::size_t at = ct_slice().find(modality) + modality.size();
  // A sequence of undefined length that never ends (its items eat the file).
  refused(DicomBytes().explicit_header(0x0008, 0x1140, "SQ", undefined).str(),
          "byte " + std::to_string(at + 12) + ": expected an Item (FFFE,E000) or a Sequence Delimitation (FFFE,E0DD) in the sequence (0008,1140) at byte " +
              std::to_string(at) + ", found (0020,000D)");
  // An item of defined length longer than its sequence.
  refused(DicomBytes().explicit_header(0x0008, 0x1140, "SQ", 8).item(100).str(),
          "byte " + std::to_string(at + 12) + ": the Item of 100 bytes goes past the end of the sequence at byte " + std::to_string(at));
  // Undefined length where only SQ, UN and Pixel Data may have it.
  refused(DicomBytes().explicit_header(0x0009, 0x1010, "OB", undefined).str(),
          "byte " + std::to_string(at) + ": (0009,1010) OB: undefined length (FFFFFFFF) is allowed only for SQ, UN and Pixel Data");
  // A delimiter outside any sequence.
  refused(DicomBytes().sequence_end().str(),
          "byte " + std::to_string(at) + ": a Sequence Delimitation (FFFE,E0DD) outside a sequence of undefined length");
  // Sequences nested deeper than dicom_max_nesting.
  DicomBytes deep;
  for (std::size_t i = 0; i <= dicom_max_nesting; ++i) deep.explicit_header(0x0008, 0x1140, "SQ", undefined).item(undefined);
  refused(deep.str(), "sequences nested deeper than 32 levels");

  // Encapsulated Pixel Data: fragments that overrun the file, or no end.
  const std::string start = part10_start(jpeg_lossless) + DicomBytes().explicit_element(0x0008, 0x0060, "CS", "CT").str();
  const std::string pixel = DicomBytes().explicit_header(0x7fe0, 0x0010, "OB", undefined).item(0).str();
  EXPECT_CONTAINS(header_error(scratch.write("frag", start + pixel + DicomBytes().item(0x7fffffff).raw("0123456789").str())),
                  "byte " + std::to_string(start.size() + pixel.size()) + ": fragment 1 of the encapsulated Pixel Data at byte " +
                      std::to_string(start.size()) + " declares 2147483647 bytes, 10 present");
  EXPECT_CONTAINS(header_error(scratch.write("open", start + pixel + DicomBytes().item(2).raw("01").str())),
                  "the encapsulated Pixel Data at byte " + std::to_string(start.size()) + " is not closed");
  // GDCM allocated a delimiter's length as a fragment's (2 GB, found by fuzzing).
  const std::string fragment = DicomBytes().item(2).raw("01").str();
  EXPECT_CONTAINS(header_error(scratch.write("delimiter", start + pixel + fragment + DicomBytes().tag(0xfffe, 0xe0dd).u32(2248146944u).str())),
                  "byte " + std::to_string(start.size() + pixel.size() + fragment.size()) +
                      ": the Sequence Delimitation (FFFE,E0DD) of the encapsulated Pixel Data at byte " +
                      std::to_string(start.size()) + " has length 2248146944, 0 expected (PS3.5 A.4)");
  EXPECT_CONTAINS(header_error(scratch.write("notable", start + DicomBytes().explicit_header(0x7fe0, 0x0010, "OB", undefined).sequence_end().str())),
                  "expected the Basic Offset Table, an Item (FFFE,E000), in the encapsulated Pixel Data");
}

TEST(DicomScreen, a_file_meta_information_without_a_known_transfer_syntax_is_refused) {
  ScratchDirectory scratch;
  DicomBytes no_syntax;
  no_syntax.raw(std::string(128, '\0')).raw("DICM").explicit_element(0x0002, 0x0001, "OB", std::string("\0\1", 2));
  no_syntax.explicit_element(0x0008, 0x0060, "CS", "CT");
  EXPECT_CONTAINS(header_error(scratch.write("nots", no_syntax.str())),
                  "byte 132: the File Meta Information (group 0002) has no TransferSyntaxUID (0002,0010)");
  EXPECT_CONTAINS(header_error(scratch.write("unknown", part10_start("1.2.3.4") + ct_slice({.part10 = false}))),
                  "transfer syntax '1.2.3.4' is not one GDCM knows");
  EXPECT_CONTAINS(header_error(scratch.write("deflate", part10_start("1.2.840.10008.1.2.1.99") + ct_slice({.part10 = false}))),
                  "Deflated Explicit VR Little Endian (1.2.840.10008.1.2.1.99) is not supported");
  // Group 0002 up to the end of the file, with or without a preamble: GDCM
  // asserted that a tag follows it (found by fuzzing).
  const std::string meta_only = part10_start(explicit_le);
  EXPECT_CONTAINS(header_error(scratch.write("metaonly", meta_only)),
                  "byte " + std::to_string(meta_only.size()) + ": no data set after the File Meta Information (group 0002): 0 bytes left");
  EXPECT_CONTAINS(header_error(scratch.write("bare_meta", meta_only.substr(132) + "ab")),
                  "byte " + std::to_string(meta_only.size() - 132) + ": no data set after the File Meta Information (group 0002): 2 bytes left");
  EXPECT_CONTAINS(header_error(scratch.write("dicm_only", meta_only.substr(0, 132))),
                  "byte 132: the file ends after 'DICM'");
  EXPECT_EQ(header_error(scratch.write("text", "not DICOM at all\n")),
            (scratch / "text").string() + ": not a DICOM file (neither a Part-10 file nor a bare data set)");
}

// Both were decoded as silent garbage: every voxel -32768 (the cast of 1e300
// overflowed), or -1024 (HighBit + 1 - BitsStored wrapped).
TEST(DicomPixels, a_rescale_out_of_range_or_a_high_bit_below_the_stored_bits_is_refused_when_the_header_is_read) {
  ScratchDirectory scratch;
  EXPECT_CONTAINS(header_error(scratch.write("intercept", ct_slice({.intercept = "1e300"}))),
                  "RescaleIntercept (0028,1052) '1e300' is out of range: at most 1e+06 in magnitude");
  EXPECT_CONTAINS(header_error(scratch.write("highbit", ct_slice({.bits_stored = 16, .high_bit = 11}))),
                  "BitsStored (0028,0101) 16 and HighBit (0028,0102) 11 do not fit BitsAllocated 16");
  EXPECT_CONTAINS(header_error(scratch.write("stored", ct_slice({.bits_stored = 17, .high_bit = 16}))),
                  "BitsStored (0028,0101) 17 and HighBit (0028,0102) 16 do not fit BitsAllocated 16");
  // 12 bits ending at bit 11, and a large but finite rescale, are read.
  const DicomSlice twelve = read_dicom_header(scratch.write("twelve", ct_slice({.intercept = "-1000000", .bits_stored = 12, .high_bit = 11})));
  EXPECT_EQ(decode(twelve), (std::vector<std::int16_t>{-32768, -32768, -32768, -32768}));
}

// GDCM's image layer reads what it knows with its dictionary's VR and VM,
// and asserted (SIGABRT in gdcm::Attribute::SetFromDataElement, found by
// fuzzing) on a RescaleSlope written as CS, or a US of 1 byte.
TEST(DicomScreen, values_that_do_not_fit_the_dictionary_vr_or_vm_gdcm_reads_them_with_are_refused) {
  ScratchDirectory scratch;
  EXPECT_CONTAINS(header_error(scratch.write("slope_cs", ct_slice({.slope_vr = "CS"}))),
                  ": (0028,1053) CS: the VR of Rescale Slope is DS (PS3.6)");
  for (const bool x : {true, false}) {
    EXPECT_CONTAINS(header_error(scratch.write("columns", ct_slice({.explicit_vr = x, .columns = "\x02"}))),
                    std::string(": (0028,0011)") + (x ? " US" : "") + ": value length 1 does not hold whole values of 2 bytes (US, VM 1)");
  }
}

// GDCM sized its buffer from the header and copied what the codestream
// held: a SIZ of 64 x 16 pixels in a 16 x 16 slice overran it (SIGSEGV in
// JPEG2000Codec::DecodeByStreamsCommon, found by fuzzing).
TEST(DicomPixels, a_jpeg2000_codestream_that_contradicts_the_header_is_refused_before_gdcm_decodes_it) {
  ScratchDirectory scratch;
  const auto file = test::write_one_slice(scratch / "ct", gdcm::TransferSyntax::JPEG2000Lossless);
  EXPECT_EQ(decode(read_dicom_header(file)).size(), 256u);  // as written, it decodes
  const std::string bytes = read_file(file);
  const std::size_t siz = bytes.find("\xff\x4f\xff\x51");
  ASSERT_NE(siz, std::string::npos);
  std::string wider = bytes;
  wider[siz + 10] = 0;  // Xsiz (big endian, at SOC + 8): 16 -> 64
  wider[siz + 11] = 64;
  EXPECT_CONTAINS(header_error(scratch.write("wider.dcm", wider)),
                  "byte " + std::to_string(siz) + ": the JPEG 2000 codestream holds 1 component(s) of 64 x 16 pixels, 16 bits; "
                  "the header says 1 of 16 x 16, BitsAllocated 16");
  std::string colour = bytes;
  colour[siz + 41] = 3;  // Csiz (at SOC + 40)
  EXPECT_CONTAINS(header_error(scratch.write("colour.dcm", colour)), "the JPEG 2000 codestream holds 3 component(s)");
  // GDCM walks the marker segments by their lengths (parsej2k_imp): a COD
  // longer than the stream sent it past the end (SIGSEGV, found by fuzzing).
  const std::size_t cod = bytes.find("\xff\x52", siz);
  ASSERT_NE(cod, std::string::npos);
  std::string longer = bytes;
  longer[cod + 2] = '\xc0';  // Lcod: 0xc0fe
  longer[cod + 3] = '\xfe';
  EXPECT_CONTAINS(header_error(scratch.write("longer.dcm", longer)),
                  "byte " + std::to_string(cod) + ": a JPEG 2000 marker segment of 49406 bytes runs past the end of the fragment");
}

// GDCM asserted that what CharLS decoded fits the buffer it sized from the
// header (abort in Bitmap::TryJPEGLSCodec, found by fuzzing); the frame
// header of JPEG (SOF3 here, lossless) and JPEG-LS (SOF55) must agree with it.
TEST(DicomPixels, a_jpeg_or_jpeg_ls_frame_header_that_contradicts_the_header_is_refused_before_gdcm_decodes_it) {
  struct Case {
    gdcm::TransferSyntax::TSType syntax;
    const char* codec;
    const char* frame_marker;
  };
  for (const Case& c : {Case{gdcm::TransferSyntax::JPEGLSLossless, "JPEG-LS", "\xff\xf7"},
                        Case{gdcm::TransferSyntax::JPEGLosslessProcess14_1, "JPEG", "\xff\xc3"}}) {
    SCOPED_TRACE(c.codec);
    ScratchDirectory scratch;
    const auto file = test::write_one_slice(scratch / "ct", c.syntax);
    EXPECT_EQ(decode(read_dicom_header(file)).size(), 256u);  // as written, it decodes
    const std::string bytes = read_file(file);
    const std::size_t frame = bytes.find(c.frame_marker);
    ASSERT_NE(frame, std::string::npos);
    std::string wider = bytes;
    wider[frame + 7] = 0;  // X (big endian, after the marker, Lf, P and Y): 16 -> 64
    wider[frame + 8] = 64;
    const std::string error = header_error(scratch.write("wider.dcm", wider));
    EXPECT_CONTAINS(error, "byte " + std::to_string(frame) + ": the " + c.codec +
                               " codestream holds 1 component(s) of 64 x 16 pixels, ");
    EXPECT_CONTAINS(error, "the header says 1 of 16 x 16, BitsAllocated 16");
    std::string colour = bytes;
    colour[frame + 9] = 3;  // Nf
    EXPECT_CONTAINS(header_error(scratch.write("colour.dcm", colour)),
                    std::string("the ") + c.codec + " codestream holds 3 component(s)");
  }
}

// libjpeg warns of bytes between marker segments, and GDCM asserts that it
// gave no warning while it read the header (JPEGBITSCodec::GetHeaderInfo:
// abort, found by fuzzing): the JPEG header is walked to its scan.
TEST(DicomPixels, bytes_between_the_marker_segments_of_a_jpeg_header_are_refused_before_gdcm_reads_it) {
  ScratchDirectory scratch;
  const std::string bytes = read_file(
      test::write_one_slice(scratch / "ct", gdcm::TransferSyntax::JPEGLosslessProcess14_1));
  const std::size_t frame = bytes.find("\xff\xc3");  // SOF3, 11 bytes for one component: the next marker after it
  ASSERT_NE(frame, std::string::npos);
  const std::size_t next = frame + 2 + 11;
  ASSERT_EQ(static_cast<unsigned char>(bytes[next]), 0xffu);
  std::string garbage = bytes;
  garbage[next] = '\xf8';
  EXPECT_CONTAINS(header_error(scratch.write("garbage.dcm", garbage)),
                  "byte " + std::to_string(next) + ": expected a marker in the JPEG stream, found byte 248 "
                  "(only fill bytes 0xFF may come between marker segments)");
  std::string stuffed = bytes;
  stuffed[next + 1] = '\0';
  EXPECT_CONTAINS(header_error(scratch.write("stuffed.dcm", stuffed)),
                  "byte " + std::to_string(next) + ": a stuffed zero (FF 00) where a marker of the JPEG stream belongs");
  // Two APP1 segments of 65,000 bytes after SOI: the walk reads past the
  // first 64 KiB to the frame and the scan, and the slice still decodes.
  const std::size_t soi = bytes.find("\xff\xd8");
  ASSERT_NE(soi, std::string::npos);
  const std::size_t item_length = soi - 4;  // the fragment's Item (FFFE,E000) length, just before its value
  const std::uint32_t fragment = load_le32(reinterpret_cast<const unsigned char*>(bytes.data()) + item_length);
  const std::size_t app_length = 65000;  // Lp: the 2 length bytes and the data
  std::string app("\xff\xe1", 2);
  app += static_cast<char>(app_length >> 8);
  app += static_cast<char>(app_length & 0xff);
  app.append(app_length - 2, 'x');
  app += app;
  std::string large = bytes;
  large.insert(soi + 2, app);
  const std::uint32_t longer = fragment + static_cast<std::uint32_t>(app.size());
  for (int i = 0; i < 4; ++i) large[item_length + i] = static_cast<char>(longer >> (8 * i));
  EXPECT_EQ(decode(read_dicom_header(scratch.write("large_app.dcm", large))),
            decode(read_dicom_header(scratch.write("plain.dcm", bytes))));
}

// GDCM read an RLE header's offsets for as many segments as it claimed,
// past its 15 (SIGSEGV in RLECodec::DecodeByStreams, found by fuzzing), and
// asserts that each segment decodes to Rows x Columns bytes: the header and
// each segment's runs are checked first (PS3.5 G.3.2, G.5).
TEST(DicomPixels, an_rle_header_or_segment_that_contradicts_the_header_is_refused_before_gdcm_decodes_it) {
  ScratchDirectory scratch;
  const auto file = test::write_one_slice(scratch / "ct", gdcm::TransferSyntax::RLELossless);
  EXPECT_EQ(decode(read_dicom_header(file)).size(), 256u);  // as written, it decodes
  const std::string bytes = read_file(file);
  // The fragment: the item after the Basic Offset Table (FFFE,E000 of length 0).
  const std::size_t table = bytes.find(std::string("\xfe\xff\x00\xe0\x00\x00\x00\x00", 8));
  ASSERT_NE(table, std::string::npos);
  const std::size_t rle = table + 16;  // the RLE header: NumSegments, Offset[15]
  ASSERT_EQ(bytes.substr(rle, 8), std::string("\x02\x00\x00\x00\x40\x00\x00\x00", 8));
  const std::uint32_t length = load_le32(reinterpret_cast<const unsigned char*>(bytes.data()) + table + 12);
  // The fragment replaced by an RLE header of `segments` and `offsets`, then
  // `runs` at byte 64, then zeros.
  const auto fragment = [&](std::uint32_t segments, std::vector<std::uint32_t> offsets, const std::string& runs) {
    std::string damaged = bytes;
    std::fill_n(damaged.begin() + static_cast<std::ptrdiff_t>(rle), length, '\0');
    offsets.insert(offsets.begin(), segments);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      for (int i = 0; i < 4; ++i) damaged[rle + 4 * k + i] = static_cast<char>(offsets[k] >> (8 * i));
    }
    damaged.replace(rle + 64, runs.size(), runs);
    return damaged;
  };
  // Two segments of two replicate runs of 128 (count -127): 256 bytes each.
  const std::string zeros("\x81\x00\x81\x00", 4);
  const std::string good = fragment(2, {64, 68}, zeros + zeros);
  EXPECT_EQ(decode(read_dicom_header(scratch.write("zeros.dcm", good))), std::vector<std::int16_t>(256, -1024));
  EXPECT_CONTAINS(header_error(scratch.write("many.dcm", fragment(0x7fffffff, {64, 68}, zeros + zeros))),
                  "byte " + std::to_string(rle) + ": the RLE header holds 2147483647 segment(s); BitsAllocated 16 needs 2");
  EXPECT_CONTAINS(header_error(scratch.write("none.dcm", fragment(0, {64, 68}, zeros + zeros))),
                  "the RLE header holds 0 segment(s)");
  EXPECT_CONTAINS(header_error(scratch.write("first.dcm", fragment(2, {60, 68}, zeros + zeros))),
                  "byte " + std::to_string(rle + 4) + ": the first RLE segment starts at byte 60, not 64");
  EXPECT_CONTAINS(header_error(scratch.write("past.dcm", fragment(2, {64, length + 100}, zeros + zeros))),
                  "byte " + std::to_string(rle + 8) + ": RLE segment 2 starts at byte " + std::to_string(length + 100) +
                      " of a " + std::to_string(length) + "-byte fragment");
  // Segment 2 in the fragment's last two bytes: a literal run of one byte (count 0), then the end.
  EXPECT_CONTAINS(header_error(scratch.write("short.dcm", fragment(2, {64, length - 2}, zeros))),
                  "byte " + std::to_string(rle + length) + ": RLE segment 2 ends after 1 of its 256 bytes");
  // Runs of 127 + 128 + 2 bytes: one more than Rows x Columns.
  EXPECT_CONTAINS(header_error(scratch.write("longer.dcm", fragment(2, {64, 70}, std::string("\x82\x00\x81\x00\xff\x00", 6) + zeros))),
                  "byte " + std::to_string(rle + 68) + ": RLE segment 1 decodes to more than its 256 bytes (Rows x Columns)");
  // A literal run of 128 bytes in the last byte of the fragment.
  std::string cut = fragment(2, {64, length - 1}, zeros);
  cut[rle + length - 1] = '\x7f';
  EXPECT_CONTAINS(header_error(scratch.write("cut.dcm", cut)),
                  "byte " + std::to_string(rle + length - 1) + ": a run of RLE segment 2 is cut short by the end of the fragment");
}

// The files that killed `ct info DIR` become one listed problem each.
TEST(DicomScan, each_malformed_file_is_one_listed_problem_and_the_good_slices_are_still_read) {
  ScratchDirectory scratch;
  test::SyntheticStudy study = test::new_study();
  study.size = 8;
  test::write_synthetic_series(scratch / "ct", study, {test::positions(0, 2, 1), 1.0, 1, "ok"});
  const std::string start = part10_start(explicit_le) + DicomBytes().explicit_element(0x0008, 0x0060, "CS", "CT").str();
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"bad_cut_tag", start + DicomBytes().tag(0x7fe0, 0x0010).str()},
      {"bad_huge", start + DicomBytes().explicit_header(0x0009, 0x1010, "OB", 0xfffffffeu).raw("abcd").str()},
      {"bad_mixed", DicomBytes().explicit_element(0x0008, 0x0005, "CS", "ISO_IR 100").implicit_element(0x0008, 0x0060, "CT").str()},
      {"bad_rescale", ct_slice({.intercept = "1e300"})},
      {"bad_high_bit", ct_slice({.high_bit = 11})},
  };
  for (const auto& [name, bytes] : bad) scratch.write("ct/" + name, bytes);
  // And the same inside an archive, with a good slice of its own.
  std::vector<test::ZipEntry> members;
  for (const auto& [name, bytes] : bad) members.push_back(test::deflated(name, bytes));
  members.push_back(test::deflated("good", ct_slice()));
  test::write_zip(scratch / "ct" / "more.zip", members);

  const DicomScan scan = scan_dicom(scratch / "ct", 2);
  EXPECT_EQ(scan.slices.size(), 4u);  // 3 synthetic + the good member
  ASSERT_EQ(scan.problems.size(), 2 * bad.size());
  for (const std::string& problem : scan.problems) {
    EXPECT_TRUE(problem.find("/ct/bad_") != std::string::npos || problem.find("more.zip/bad_") != std::string::npos) << problem;
    EXPECT_TRUE(problem.ends_with("; left out")) << problem;
  }
  EXPECT_CONTAINS(scan.problems[0], (scratch / "ct" / "bad_cut_tag").string() + ": byte " + std::to_string(start.size()) +
                                        ": a data element cut short");
  EXPECT_EQ(decode(read_dicom_header(scratch / "ct" / "more.zip" / "good")), (std::vector<std::int16_t>{0, 10, 100, 1000}));
}

// ---------------------------------------------------------------- NIfTI

/// A 2 x 2 x 2 NIfTI-1 file written by write_nifti, its vox_offset (byte 108) replaced.
std::string nifti_with_offset(const ScratchDirectory& scratch, float offset) {
  Volume volume;
  volume.columns = volume.rows = volume.slices = 2;
  volume.slice_offsets = {0, 1};
  volume.voxels.assign(8, 7);
  write_nifti(volume, scratch / "v.nii");
  std::string bytes = read_file(scratch / "v.nii");
  const auto bits = std::bit_cast<std::uint32_t>(offset);
  for (int i = 0; i < 4; ++i) bytes[108 + static_cast<std::size_t>(i)] = static_cast<char>((bits >> (8 * i)) & 0xff);
  return bytes;
}

std::string nifti_error(const std::filesystem::path& file) {
  try {
    read_nifti(file);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.what();
  }
  ADD_FAILURE() << file << " was read";
  return {};
}

// vox_offset was cast to an integer before it was checked: NaN or 3e9 was
// undefined behaviour, 1e30 was accepted (the voxels read from the header).
TEST(NiftiLimits, a_vox_offset_that_is_not_a_finite_offset_into_the_file_is_refused_before_any_cast) {
  ScratchDirectory scratch;
  for (const float offset : {std::nanf(""), INFINITY, 1e30f, 3e9f, -352.0f, 369.0f}) {
    const auto file = scratch.write("bad.nii", nifti_with_offset(scratch, offset));
    EXPECT_CONTAINS(nifti_error(file), "byte 108: vox_offset ");
    EXPECT_CONTAINS(nifti_error(file), " is not an offset into the 368-byte file");
  }
  // 0 (old writers) means 352; a fraction is floored, as nifti1_io.c does.
  for (const float offset : {0.0f, 352.0f, 352.75f}) {
    const Volume volume = read_nifti(scratch.write("ok.nii", nifti_with_offset(scratch, offset)));
    EXPECT_EQ(volume.voxels.size(), 8u);
    EXPECT_EQ(volume.voxels[0], 7);
  }
  EXPECT_CONTAINS(nifti_error(scratch.write("late.nii", nifti_with_offset(scratch, 360.0f))),
                  "byte 360: data cut short: 16 bytes expected, 8 present");
}

TEST(NiftiLimits, sizes_beyond_the_largest_volume_read_are_refused_by_the_header) {
  ScratchDirectory scratch;
  std::string bytes = nifti_with_offset(scratch, 352.0f);
  for (const std::size_t at : {42u, 44u, 46u}) bytes.replace(at, 2, le16(32767));
  EXPECT_CONTAINS(nifti_error(scratch.write("big.nii", bytes)),
                  "byte 42: 32767 x 32767 x 32767 voxels: more than the 4 GiB of the largest volume read");
}

// ---------------------------------------------------------------- NRRD

std::string nrrd_error(const std::filesystem::path& file, std::size_t line) {
  try {
    read_nrrd(file);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), line);
    return e.what();
  }
  ADD_FAILURE() << file << " was read";
  return {};
}

// A 105-byte header asked for 8 TB of slice offsets before its sizes were
// checked against the file.
TEST(NrrdLimits, sizes_are_checked_against_the_data_before_anything_is_allocated) {
  ScratchDirectory scratch;
  const std::string header = "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\n";
  const std::string tail = "space directions: (1,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n";
  const auto file = scratch.write("tera.nrrd", header + "sizes: 1 1 1000000000000\n" + tail);
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(nrrd_error(file, 5), "sizes 1 1 1000000000000 need more data than the file's 0 bytes after the header");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 1.0);
  // A product that overflows 64 bits.
  EXPECT_CONTAINS(nrrd_error(scratch.write("wrap.nrrd", header + "sizes: 4294967296 4294967296 4294967296\n" + tail), 5),
                  "need more data than the file's 0 bytes");
  // Raw data one voxel short: the byte where they start.
  const std::string short_header = header + "sizes: 2 2 2\n" + tail;
  EXPECT_CONTAINS(nrrd_error(scratch.write("short.nrrd", short_header + std::string(14, '\0')), 0),
                  "byte " + std::to_string(short_header.size()) + ": data cut short: 16 bytes expected, 14 present");
  // gzip: more than the largest volume read (8 GiB asked), before inflating.
  const std::string gz_header = header + "sizes: 65536 65536 1\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nencoding: gzip\n\n";
  EXPECT_CONTAINS(nrrd_error(scratch.write("big.nrrd", gz_header + std::string(4 << 20, '\x1f')), 5),
                  "sizes 65536 65536 1: more than the 4 GiB of the largest volume read");
}

}  // namespace
}  // namespace vakhum
