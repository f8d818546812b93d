// Screening DICOM element streams before GDCM reads them: DICOM PS3.5 §7.1
// (data element structure, explicit and implicit VR), §7.5 (nesting of data
// sets: items, delimitation items), A.4 (encapsulated pixel data); PS3.10
// §7.1 (preamble, "DICM", File Meta Information). The decisions where the
// standard leaves GDCM room (how a bare data set's encoding is guessed, the
// lengths it repairs) follow GDCM 3.0's gdcmFileMetaInformation.cxx
// (ReadCompat), gdcmExplicitDataElement.txx and gdcmImplicitDataElement.txx,
// so that GDCM then reads the very stream that was checked here.
#include "vakhum/imaging/dicom_screen.h"

#include <gdcmDictEntry.h>
#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr std::uint32_t undefined_length = 0xffffffffu;

struct ScreenTag {
  std::uint16_t group = 0;
  std::uint16_t element = 0;
  bool operator==(const ScreenTag&) const = default;
};

constexpr ScreenTag item_tag{0xfffe, 0xe000};
constexpr ScreenTag item_end_tag{0xfffe, 0xe00d};
constexpr ScreenTag sequence_end_tag{0xfffe, 0xe0dd};
constexpr ScreenTag pixel_data_tag{0x7fe0, 0x0010};

std::string tag_text(ScreenTag tag) {
  std::array<char, 16> text{};
  std::snprintf(text.data(), text.size(), "(%04X,%04X)", tag.group, tag.element);
  return text.data();
}

// PS3.5 Table 7.1-1: the VRs whose value length takes 4 bytes (after 2
// reserved ones) in explicit VR; every other VR of Table 6.2-1 takes 2.
constexpr std::array<const char*, 13> long_vrs = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                                   "SV", "UC", "UN", "UR", "UT", "UV"};
constexpr std::array<const char*, 21> short_vrs = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO",
                                                    "LT", "PN", "SH", "SL", "SS", "ST", "TM", "UI", "UL", "US"};

enum class VrKind { none, short_length, long_length };

VrKind vr_kind(const unsigned char* p) {
  const auto is = [p](const char* vr) { return p[0] == static_cast<unsigned char>(vr[0]) && p[1] == static_cast<unsigned char>(vr[1]); };
  if (std::any_of(long_vrs.begin(), long_vrs.end(), is)) return VrKind::long_length;
  if (std::any_of(short_vrs.begin(), short_vrs.end(), is)) return VrKind::short_length;
  return VrKind::none;
}

// Two bytes where a VR belongs, as the message shows them.
std::string vr_text(const unsigned char* p) {
  if (p[0] >= 0x20 && p[0] < 0x7f && p[1] >= 0x20 && p[1] < 0x7f) {
    std::string text = "'";
    text += static_cast<char>(p[0]);
    text += static_cast<char>(p[1]);
    return text + "'";
  }
  std::array<char, 24> text{};
  std::snprintf(text.data(), text.size(), "bytes %02X %02X", p[0], p[1]);
  return text.data();
}

// The number of values of a fixed VM, 0 for a variable one (1-n, 2-2n...).
// (gdcm::VM::GetLength asserts on VMs it does not list.)
unsigned fixed_values(gdcm::VM::VMType vm) {
  switch (vm) {
    case gdcm::VM::VM1: return 1;
    case gdcm::VM::VM2: return 2;
    case gdcm::VM::VM3: return 3;
    case gdcm::VM::VM4: return 4;
    case gdcm::VM::VM5: return 5;
    case gdcm::VM::VM6: return 6;
    case gdcm::VM::VM8: return 8;
    case gdcm::VM::VM9: return 9;
    case gdcm::VM::VM10: return 10;
    case gdcm::VM::VM12: return 12;
    case gdcm::VM::VM16: return 16;
    case gdcm::VM::VM18: return 18;
    case gdcm::VM::VM24: return 24;
    case gdcm::VM::VM28: return 28;
    case gdcm::VM::VM32: return 32;
    case gdcm::VM::VM35: return 35;
    case gdcm::VM::VM99: return 99;
    case gdcm::VM::VM256: return 256;
    default: return 0;
  }
}

struct Encoding {
  bool explicit_vr = true;
  bool big_endian = false;
};

// The file through a window of its bytes: element headers are small and
// mostly in order, values are skipped without being read.
class ByteWindow {
 public:
  explicit ByteWindow(std::istream& in) : in_(in) {
    in_.clear();
    in_.seekg(0, std::ios::end);
    const std::streamoff end = in_.tellg();
    size_ = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  }

  std::uint64_t size() const { return size_; }

  /// The `count` bytes at `offset` (the caller has checked that they lie in
  /// the file), or nullptr if the stream cannot give them.
  const unsigned char* at(std::uint64_t offset, std::size_t count) {
    if (offset < start_ || offset + count > start_ + filled_) {
      const auto wanted = static_cast<std::size_t>(std::min<std::uint64_t>(window, size_ - offset));
      buffer_.resize(window);
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(offset));
      in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(wanted));
      start_ = offset;
      filled_ = in_.gcount() > 0 ? static_cast<std::size_t>(in_.gcount()) : 0;
      if (filled_ < count) return nullptr;
    }
    return buffer_.data() + (offset - start_);
  }

 private:
  static constexpr std::size_t window = 1 << 16;
  std::istream& in_;
  std::uint64_t size_ = 0;
  std::vector<unsigned char> buffer_;
  std::uint64_t start_ = 0;
  std::size_t filled_ = 0;
};

// What holds the bytes being walked: the file, an item, a sequence.
struct ScreenScope {
  enum Kind { file, item, sequence, pixel_data } kind = file;
  std::uint64_t end = 0;     ///< its bytes end here
  std::uint64_t opened = 0;  ///< where its header starts
};

std::string describe(const ScreenScope& scope) {
  switch (scope.kind) {
    case ScreenScope::item: return "the end of the item at byte " + std::to_string(scope.opened);
    case ScreenScope::sequence: return "the end of the sequence at byte " + std::to_string(scope.opened);
    case ScreenScope::pixel_data: return "the end of the Pixel Data at byte " + std::to_string(scope.opened);
    case ScreenScope::file: break;
  }
  return "the end of the file";
}

struct ScreenElement {
  ScreenTag tag;
  /// The VR in explicit VR, NUL-terminated; empty for items, delimiters and implicit VR.
  std::array<char, 3> vr{};
  std::uint32_t length = 0;
  std::uint64_t start = 0;  ///< first byte of its header
  std::uint64_t value = 0;  ///< first byte of its value

  bool is(const char* name) const { return std::strcmp(vr.data(), name) == 0; }
};

class Screen {
 public:
  Screen(std::istream& in, const std::string& name) : bytes_(in), name_(name) {}

  DicomLayout run() {
    layout_.file_size = bytes_.size();
    const ScreenScope whole{ScreenScope::file, bytes_.size(), 0};
    std::uint64_t pos = 0;
    if (bytes_.size() >= 132 && std::memcmp(read(128, 4), "DICM", 4) == 0) {
      layout_.part10 = true;
      pos = 132;
    }
    Encoding encoding;
    if (whole.end - pos >= 4 && load_le16(read(pos, 2)) == 0x0002) {
      pos = meta_group(pos, whole, encoding);
      // GDCM reads the tag after group 0002 to see the group end, and
      // asserts that it can.
      if (whole.end - pos < 8) {
        fail(pos, "no data set after the File Meta Information (group 0002): " + std::to_string(whole.end - pos) +
                      " bytes left");
      }
    } else {
      encoding = guess_encoding(pos, whole);
    }
    layout_.data_set_offset = pos;
    layout_.explicit_vr = encoding.explicit_vr;
    layout_.big_endian = encoding.big_endian;
    data_set(pos, whole, encoding, 0, nullptr);
    return layout_;
  }

 private:
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw ParseError(name_, 0, "byte " + std::to_string(offset) + ": " + what);
  }
  [[noreturn]] void not_dicom() const {
    throw ParseError(name_, 0, "not a DICOM file (neither a Part-10 file nor a bare data set)");
  }

  const unsigned char* read(std::uint64_t offset, std::size_t count) {
    const unsigned char* p = bytes_.at(offset, count);
    if (p == nullptr) fail(offset, "cannot read " + std::to_string(count) + " bytes of the " + std::to_string(bytes_.size()) + "-byte file");
    return p;
  }

  std::uint16_t load16(const unsigned char* p, const Encoding& encoding) const {
    return encoding.big_endian ? load_be16(p) : load_le16(p);
  }
  std::uint32_t load32(const unsigned char* p, const Encoding& encoding) const {
    return encoding.big_endian ? load_be32(p) : load_le32(p);
  }

  // A bare data set, or a Part-10 file without group 0002: the encoding of
  // its first element, as GDCM's ReadCompat guesses it.
  Encoding guess_encoding(std::uint64_t pos, const ScreenScope& whole) {
    if (whole.end - pos < 8) {
      if (layout_.part10) fail(pos, "the file ends after 'DICM': expected the File Meta Information (group 0002)");
      not_dicom();
    }
    const unsigned char* p = read(pos, 8);
    const bool has_vr = vr_kind(p + 4) != VrKind::none;
    const bool group_0008 = load_le16(p) == 0x0008, swapped_0008 = load_le16(p) == 0x0800;
    // GDCM takes '??' for a VR (and then reads it as UN): neither guess is safe.
    if ((group_0008 || swapped_0008) && p[4] == '?' && p[5] == '?') fail(pos, "'?\?' where the VR of the first element belongs");
    if (group_0008) return {has_vr, false};
    if (swapped_0008) {
      if (!has_vr) fail(pos, "implicit VR big endian (ACR-NEMA) data sets are not supported");
      return {true, true};
    }
    if (layout_.part10) {
      fail(pos, "expected the File Meta Information (group 0002) after 'DICM', found " +
                    tag_text({load_le16(p), load_le16(p + 2)}));
    }
    not_dicom();
  }

  // The File Meta Information (PS3.10 §7.1): explicit VR little endian
  // elements of group 0002, whatever the data set's transfer syntax. Sets
  // the data set's encoding from its TransferSyntaxUID; returns the offset
  // just after the group.
  std::uint64_t meta_group(std::uint64_t pos, const ScreenScope& whole, Encoding& encoding) {
    const std::uint64_t start = pos;
    std::uint64_t syntax_at = 0;
    std::string syntax_value;
    bool has_syntax = false;
    while (whole.end - pos >= 4 && load_le16(read(pos, 2)) == 0x0002) {
      const ScreenElement e = header(pos, whole, {true, false}, "the File Meta Information (group 0002) is explicit VR little endian");
      if (e.length == undefined_length || e.is("SQ")) {
        fail(e.start, tag_text(e.tag) + ": a sequence or an undefined length in the File Meta Information");
      }
      if (e.length > whole.end - e.value) {
        fail(e.start, tag_text(e.tag) + ": value length " + std::to_string(e.length) + " goes past " + describe(whole) +
                          " (" + std::to_string(whole.end - e.value) + " bytes left)");
      }
      if (e.tag.element == 0x0010 && !has_syntax) {  // GDCM keeps the first of duplicates
        if (e.length > 128) fail(e.start, "TransferSyntaxUID (0002,0010) of " + std::to_string(e.length) + " bytes: a UID has at most 64");
        const unsigned char* p = read(e.value, e.length);
        syntax_value.assign(reinterpret_cast<const char*>(p), e.length);
        syntax_at = e.start;
        has_syntax = true;
      }
      pos = e.value + e.length;
    }
    if (!has_syntax) fail(start, "the File Meta Information (group 0002) has no TransferSyntaxUID (0002,0010)");
    // As GDCM reads it: up to the first NUL, trailing spaces dropped.
    std::string uid(syntax_value.c_str());
    while (!uid.empty() && uid.back() == ' ') uid.pop_back();
    layout_.transfer_syntax = uid;
    const gdcm::TransferSyntax::TSType type = gdcm::TransferSyntax::GetTSType(uid.c_str());
    if (type == gdcm::TransferSyntax::TS_END) {
      std::string shown;
      for (const char c : uid) shown += (c >= 0x20 && c < 0x7f) ? c : '?';
      fail(syntax_at, "transfer syntax '" + shown + "' is not one GDCM knows");
    }
    const gdcm::TransferSyntax syntax(type);
    if (syntax.IsEncoded()) {
      fail(syntax_at, "Deflated Explicit VR Little Endian (" + uid + ") is not supported");
    }
    encoding.explicit_vr = syntax.GetNegociatedType() == gdcm::TransferSyntax::Explicit;
    encoding.big_endian = syntax.GetSwapCode() == gdcm::SwapCode::BigEndian;
    if (!encoding.explicit_vr && encoding.big_endian) {
      fail(syntax_at, "implicit VR big endian (" + uid + ") is not supported");
    }
    return pos;
  }

  // The header of the element at `pos` (PS3.5 §7.1.2, §7.1.3): tag, VR in
  // explicit VR, value length. Items and delimiters (group FFFE) have no VR.
  ScreenElement header(std::uint64_t pos, const ScreenScope& scope, const Encoding& encoding, const char* explicit_expected = nullptr) {
    const std::uint64_t left = scope.end - pos;
    if (left < 8) {
      fail(pos, "a data element cut short: its header needs at least 8 bytes, " + std::to_string(left) + " left before " +
                    describe(scope));
    }
    const unsigned char* p = read(pos, 8);
    ScreenElement e;
    e.tag = {load16(p, encoding), load16(p + 2, encoding)};
    e.start = pos;
    if (e.tag.group == 0xfffe || !encoding.explicit_vr) {
      e.length = load32(p + 4, encoding);
      e.value = pos + 8;
      return e;
    }
    const VrKind kind = vr_kind(p + 4);
    if (kind == VrKind::none) {
      fail(pos, tag_text(e.tag) + ": " + vr_text(p + 4) + " is not a VR: " +
                    (explicit_expected != nullptr ? std::string(explicit_expected)
                                                  : std::string("the data set is explicit VR (an implicit VR element mixed in?)")));
    }
    e.vr = {static_cast<char>(p[4]), static_cast<char>(p[5]), '\0'};
    if (kind == VrKind::long_length) {
      if (left < 12) {
        fail(pos, tag_text(e.tag) + " " + e.vr.data() + ": a data element cut short: its header needs 12 bytes, " +
                      std::to_string(left) + " left before " + describe(scope));
      }
      e.length = load32(read(pos, 12) + 8, encoding);
      e.value = pos + 12;
    } else {
      e.length = load16(p + 6, encoding);
      e.value = pos + 8;
    }
    return e;
  }

  // The tag and the 4-byte length at `pos` (an item, a delimiter or a
  // fragment), checked to lie before scope.end; `what` names the container
  // whose end is missing when they do not.
  ScreenElement item_header(std::uint64_t pos, const ScreenScope& scope, const Encoding& encoding, const std::string& what) {
    if (scope.end - pos < 8) {
      fail(pos, what + " is not closed: " + std::to_string(scope.end - pos) + " bytes left before " + describe(scope) +
                    " where an item or a delimiter (8 bytes) belongs");
    }
    const unsigned char* p = read(pos, 8);
    ScreenElement e;
    e.tag = {load16(p, encoding), load16(p + 2, encoding)};
    e.length = load32(p + 4, encoding);
    e.start = pos;
    e.value = pos + 8;
    return e;
  }

  // The elements of a data set from `pos`: up to scope.end exactly (the
  // file, an item of defined length), or, for an item of undefined length
  // (`open_item`, its header), up to and including its Item Delimitation,
  // which must come before scope.end. Returns the offset just after.
  std::uint64_t data_set(std::uint64_t pos, const ScreenScope& scope, const Encoding& encoding, std::size_t depth,
                         const ScreenElement* open_item) {
    while (true) {
      // Up to 3 stray bytes after the last element of the file: no tag fits
      // there, and GDCM stops at them as at the end of the file.
      if (scope.kind == ScreenScope::file && depth == 0 && scope.end - pos < 4) return scope.end;
      if (pos == scope.end) {
        if (open_item != nullptr) {
          fail(pos, "the item of undefined length at byte " + std::to_string(open_item->start) +
                        " has no Item Delimitation (FFFE,E00D) before " + describe(scope));
        }
        return pos;
      }
      const ScreenElement e = header(pos, scope, encoding);
      if (e.tag.group == 0xfffe) {
        // The delimiter's length, 0 by the standard, is not a value: GDCM reads none.
        if (e.tag == item_end_tag && open_item != nullptr) return e.value;
        fail(pos, e.tag == item_tag       ? std::string("an Item (FFFE,E000) outside a sequence")
                  : e.tag == item_end_tag ? std::string("an Item Delimitation (FFFE,E00D) outside an item of undefined length")
                  : e.tag == sequence_end_tag
                      ? std::string("a Sequence Delimitation (FFFE,E0DD) outside a sequence of undefined length")
                      : tag_text(e.tag) + " where a data element belongs");
      }
      pos = element_value(e, scope, encoding, depth);
    }
  }

  // GDCM's image layer reads the attributes it knows with the VR and VM of
  // its dictionary, and asserts that they fit (gdcm::Attribute,
  // gdcm::Element): an explicit VR the dictionary does not allow, or a
  // binary value with fewer bytes than its VM needs, aborts the process.
  // Checked for every public element GDCM's dictionary knows.
  void check_dictionary(const ScreenElement& e, const std::string& name) const {
    if (e.tag.group % 2 != 0 || e.length == undefined_length) return;
    const gdcm::DictEntry& entry = gdcm::Global::GetInstance().GetDicts().GetDictEntry(gdcm::Tag(e.tag.group, e.tag.element));
    const gdcm::VR dictionary_vr = entry.GetVR();
    if (dictionary_vr == gdcm::VR::INVALID || dictionary_vr == gdcm::VR::VR_END) return;
    gdcm::VR vr = dictionary_vr;
    if (e.vr[0] != '\0' && !e.is("UN")) {
      vr = gdcm::VR(gdcm::VR::GetVRType(e.vr.data()));
      if (!dictionary_vr.Compatible(vr)) {
        fail(e.start, name + ": the VR of " + (entry.GetName() != nullptr ? std::string(entry.GetName()) : tag_text(e.tag)) +
                          " is " + gdcm::VR::GetVRString(dictionary_vr) + " (PS3.6)");
      }
    }
    // The fixed-size binary VRs, and US or SS.
    unsigned size = 0;
    switch (static_cast<gdcm::VR::VRType>(vr)) {
      case gdcm::VR::US: case gdcm::VR::SS: case gdcm::VR::US_SS: case gdcm::VR::OW: size = 2; break;
      case gdcm::VR::UL: case gdcm::VR::SL: case gdcm::VR::FL: case gdcm::VR::AT: case gdcm::VR::OF: case gdcm::VR::OL: size = 4; break;
      case gdcm::VR::FD: case gdcm::VR::SV: case gdcm::VR::UV: case gdcm::VR::OD: case gdcm::VR::OV: size = 8; break;
      default: return;
    }
    const unsigned values = fixed_values(entry.GetVM());
    if (e.length % size != 0 || (e.length != 0 && e.length < std::uint64_t{values} * size)) {
      fail(e.start, name + ": value length " + std::to_string(e.length) + " does not hold " +
                        (values > 1 ? std::to_string(values) + " values" : std::string("whole values")) + " of " +
                        std::to_string(size) + " bytes (" + gdcm::VR::GetVRString(vr) + ", VM " +
                        gdcm::VM::GetVMString(entry.GetVM()) + ")");
    }
  }

  // Checks the value of element `e` and returns the offset just after it.
  std::uint64_t element_value(const ScreenElement& e, const ScreenScope& scope, const Encoding& encoding, std::size_t depth) {
    const std::string name = tag_text(e.tag) + (e.vr[0] != '\0' ? std::string(" ") + e.vr.data() : std::string());
    if (e.length == undefined_length) {
      if (e.tag == pixel_data_tag) {
        if (encoding.explicit_vr && !e.is("OB") && !e.is("OW")) {
          fail(e.start, name + ": encapsulated Pixel Data (undefined length) must be OB or OW");
        }
        return fragments(e, scope, encoding, depth);
      }
      if (!encoding.explicit_vr || e.is("SQ")) return sequence(e, scope, encoding, depth);
      // CP-246: an unknown sequence, its items in implicit VR little endian.
      if (e.is("UN")) return sequence(e, scope, {false, encoding.big_endian}, depth);
      fail(e.start, name + ": undefined length (FFFFFFFF) is allowed only for SQ, UN and Pixel Data");
    }
    const std::uint64_t left = scope.end - e.value;
    if (e.length > left) {
      if (depth == 0 && e.tag == pixel_data_tag) {
        fail(e.value, "pixel data cut short: " + std::to_string(e.length) + " bytes expected, " + std::to_string(left) + " present");
      }
      std::string hint;
      if (!encoding.explicit_vr && vr_kind(read(e.start + 4, 2)) != VrKind::none) {
        hint = " (an explicit VR element in an implicit VR data set?)";
      }
      fail(e.start, name + ": value length " + std::to_string(e.length) + " goes past " + describe(scope) + " (" +
                        std::to_string(left) + " bytes left)" + hint);
    }
    check_dictionary(e, name);
    if (encoding.explicit_vr) {
      if (e.is("SQ")) {
        if (e.tag == pixel_data_tag) fail(e.start, "Pixel Data (7FE0,0010) cannot be a sequence (SQ)");
        return sequence(e, scope, encoding, depth);
      }
      // GDCM's repairs that would read another length than the one declared.
      if (e.tag == ScreenTag{0x00ff, 0x4aa5}) fail(e.start, name + ": GDCM reads the rest of the file from here as Pixel Data");
      if (e.is("UL") && e.length == 6 && e.tag.group == 0x0009) {
        fail(e.start, name + " of 6 bytes: GDCM would read 4 of them (a Siemens repair) and lose its place");
      }
    } else {
      if (e.length == 13 && e.tag != ScreenTag{0x0008, 0x0070} && e.tag != ScreenTag{0x0008, 0x0080}) {
        fail(e.start, name + ": odd value length 13: GDCM would read 10 bytes (a repair for GE files) and lose its place");
      }
      if (e.tag == ScreenTag{0x031e, 0x0324} && e.length == 0x31f031cu) {
        fail(e.start, name + ": GDCM would read 202 bytes of it (a Papyrus repair) and lose its place");
      }
      // A value that opens with an Item is a sequence of defined length,
      // which GDCM parses when its items are asked for.
      if (e.length >= 8 && e.tag != pixel_data_tag) {
        const unsigned char* p = read(e.value, 4);
        if (ScreenTag{load16(p, encoding), load16(p + 2, encoding)} == item_tag) return sequence(e, scope, encoding, depth);
      }
    }
    if (depth == 0 && e.tag == pixel_data_tag && layout_.pixel_offset == 0) {
      layout_.pixel_offset = e.value;
      layout_.pixel_length = e.length;
    }
    return e.value + e.length;
  }

  // A sequence (PS3.5 §7.5): items of defined length or closed by an Item
  // Delimitation; of defined length it ends at its length exactly, of
  // undefined length with a Sequence Delimitation.
  std::uint64_t sequence(const ScreenElement& e, const ScreenScope& scope, const Encoding& encoding, std::size_t depth) {
    if (depth + 1 > dicom_max_nesting) {
      fail(e.start, "sequences nested deeper than " + std::to_string(dicom_max_nesting) + " levels");
    }
    const bool defined = e.length != undefined_length;
    const ScreenScope inside{defined ? ScreenScope::sequence : scope.kind, defined ? e.value + e.length : scope.end,
                       defined ? e.start : scope.opened};
    const std::string what = "the sequence " + tag_text(e.tag) + " at byte " + std::to_string(e.start);
    std::uint64_t pos = e.value;
    while (!defined || pos < inside.end) {
      const ScreenElement item = item_header(pos, inside, encoding, what);
      if (!defined && item.tag == sequence_end_tag) return item.value;
      if (item.tag != item_tag) {
        fail(pos, "expected an Item (FFFE,E000)" + std::string(defined ? "" : " or a Sequence Delimitation (FFFE,E0DD)") +
                      " in " + what + ", found " + tag_text(item.tag));
      }
      if (item.length == undefined_length) {
        pos = data_set(item.value, inside, encoding, depth + 1, &item);
      } else {
        if (item.length > inside.end - item.value) {
          fail(pos, "the Item of " + std::to_string(item.length) + " bytes goes past " + describe(inside) + " (" +
                        std::to_string(inside.end - item.value) + " bytes left)");
        }
        pos = data_set(item.value, {ScreenScope::item, item.value + item.length, item.start}, encoding, depth + 1, nullptr);
      }
    }
    return pos;
  }

  // Encapsulated Pixel Data (PS3.5 A.4): a Basic Offset Table item, fragment
  // items of defined length, a Sequence Delimitation.
  std::uint64_t fragments(const ScreenElement& e, const ScreenScope& scope, const Encoding& encoding, std::size_t depth) {
    const std::string what = "the encapsulated Pixel Data at byte " + std::to_string(e.start);
    std::uint64_t pos = e.value;
    std::size_t count = 0;
    std::uint64_t total = 0;
    std::uint64_t first_offset = 0;
    std::uint32_t first_length = 0;
    for (bool table = true;; table = false) {
      const ScreenElement item = item_header(pos, scope, encoding, what);
      if (item.tag == sequence_end_tag && !table) {
        // GDCM reads the length of this delimiter as a fragment's and
        // allocates it (Fragment::ReadValue; 2 GB, found by fuzzing).
        if (item.length != 0) {
          fail(pos, "the Sequence Delimitation (FFFE,E0DD) of " + what + " has length " + std::to_string(item.length) +
                        ", 0 expected (PS3.5 A.4)");
        }
        if (depth == 0 && layout_.pixel_offset == 0) {
          layout_.pixel_offset = e.value;
          layout_.encapsulated = true;
          layout_.pixel_length = total;
          layout_.fragments = count;
          layout_.first_fragment_offset = first_offset;
          layout_.first_fragment_length = first_length;
        }
        return item.value;
      }
      if (item.tag != item_tag) {
        fail(pos, "expected " + std::string(table ? "the Basic Offset Table, an Item (FFFE,E000)," : "a fragment Item (FFFE,E000) or a Sequence Delimitation (FFFE,E0DD)") +
                      " in " + what + ", found " + tag_text(item.tag));
      }
      if (item.length == undefined_length) fail(pos, "a fragment of undefined length in " + what);
      if (item.length > scope.end - item.value) {
        fail(pos, (table ? std::string("the Basic Offset Table") : "fragment " + std::to_string(count + 1)) + " of " + what +
                      " declares " + std::to_string(item.length) + " bytes, " + std::to_string(scope.end - item.value) +
                      " present");
      }
      if (!table) {
        if (count == 0) first_offset = item.value, first_length = item.length;
        ++count;
        total += item.length;
      }
      pos = item.value + item.length;
    }
  }

  ByteWindow bytes_;
  const std::string& name_;
  DicomLayout layout_;
};

}  // namespace

DicomLayout screen_dicom(std::istream& in, const std::string& name) {
  DicomLayout layout = Screen(in, name).run();
  in.clear();
  in.seekg(0);
  return layout;
}

}  // namespace vakhum
