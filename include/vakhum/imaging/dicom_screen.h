#pragma once
// Screening a DICOM file before GDCM reads it (DICOM PS3.5 §7 data element
// encoding, §7.5 nesting of data sets, A.4 encapsulation; PS3.10 §7 the
// Part-10 file). Debian's GDCM is built with assertions and trusts declared
// lengths: a tag cut short aborts the process, a declared length of 4 GB
// in a 1 KB file is allocated before it is read, and a data set that
// switches between explicit and implicit VR sends it down repair paths
// that end in assert(0). So every file is walked here first, element by
// element, and GDCM only ever sees a file whose every length has been
// checked against the bytes that are really there.
//
// What is accepted, and read by GDCM as it is:
//   * a Part-10 file: 128-byte preamble, "DICM", the File Meta Information
//     (group 0002, explicit VR little endian, with a TransferSyntaxUID that
//     GDCM knows), then the data set in that transfer syntax;
//   * a bare data set (no preamble): a group 0002 as above then the data
//     set, or a data set that starts in group 0008, taken as implicit VR
//     little endian unless its first element carries a VR (then explicit VR
//     little endian), or in group 0008 byte-swapped (explicit VR big endian),
//     as GDCM decides (old GE CT exports are implicit VR bare data sets).
// Every element of the data set, down to the end of the file, must then
// follow the grammar of that transfer syntax:
//   * each element header is whole, and each defined value length fits in
//     what is left of the file, of the enclosing item or of the sequence;
//   * in explicit VR every VR is one of the 34 of PS3.5 Table 6.2-1: any
//     other bytes where a VR belongs (an implicit VR element in an explicit
//     VR data set) are refused, as a VR switch mid-stream;
//   * sequences (VR SQ, or undefined length in implicit VR; UN of undefined
//     length holds implicit VR little endian items, CP-246) hold items
//     (FFFE,E000) only, of defined length or closed by (FFFE,E00D);
//     sequences of undefined length end with (FFFE,E0DD); sequences nest at
//     most dicom_max_nesting deep;
//   * undefined length is refused on any other element, except Pixel Data
//     (7FE0,0010) OB/OW holding encapsulated fragments: a Basic Offset Table
//     item, fragment items of defined length, then (FFFE,E0DD);
//   * the few shapes for which GDCM silently changes a declared length (its
//     "broken implementation" repairs: an implicit VR value of 13 bytes, a
//     Siemens UL of 6 bytes in group 0009, (00FF,4AA5), (031E,0324)) are
//     refused, since GDCM would then read a different stream from this one;
//   * a public element that GDCM's dictionary (PS3.6) knows has a VR the
//     dictionary allows (or UN), and a binary value holds whole values, at
//     least as many as a fixed VM says: GDCM's image layer reads these with
//     the dictionary's VR and VM (gdcm::Attribute) and asserts that they fit;
//   * a group 0002 is followed by a data set.
// Deflated Explicit VR Little Endian is refused: the data set is then a
// zlib stream whose element offsets GDCM does not report.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>

namespace vakhum {

/// Deepest nesting of sequences accepted (real CT headers nest 3 or 4 deep).
constexpr std::size_t dicom_max_nesting = 32;

/// What the element stream of a screened file is.
struct DicomLayout {
  std::uint64_t file_size = 0;         ///< bytes in the stream
  bool part10 = false;                 ///< a 128-byte preamble and "DICM"
  std::uint64_t data_set_offset = 0;   ///< first byte of the data set (after group 0002)
  /// (0002,0010) without its padding; empty for a bare data set without group 0002.
  std::string transfer_syntax;
  bool explicit_vr = false;
  bool big_endian = false;
  /// The top-level Pixel Data (7FE0,0010): the offset of its value (just after
  /// its element header), 0 when the data set has none.
  std::uint64_t pixel_offset = 0;
  bool encapsulated = false;           ///< Pixel Data of undefined length, in fragments
  /// Native: the value length. Encapsulated: the bytes of all fragments
  /// after the Basic Offset Table (their item headers not counted).
  std::uint64_t pixel_length = 0;
  std::size_t fragments = 0;           ///< encapsulated: fragments after the Basic Offset Table
  /// Encapsulated: the value of the first fragment after the Basic Offset
  /// Table (where the compressed stream starts), its offset and length.
  std::uint64_t first_fragment_offset = 0;
  std::uint32_t first_fragment_length = 0;
};

/// Walks the whole of `in` (from byte 0 to its end, whose size is taken from
/// the stream itself) as described above, reading element headers only
/// (values are skipped, except the TransferSyntaxUID). Leaves the stream
/// cleared and at byte 0. Throws ParseError(name, 0, "byte N: ...") naming
/// the first byte that breaks the grammar and what was expected there, or
/// ParseError(name, 0, "not a DICOM file (neither a Part-10 file nor a bare
/// data set)") when the start is neither.
DicomLayout screen_dicom(std::istream& in, const std::string& name);

}  // namespace vakhum
