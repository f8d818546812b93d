#pragma once
// A zip archive written front to back to a sink that cannot seek (an HTTP
// response: the website's subset download, /api/download.zip). libzip
// (zip_writer.h) needs a seekable output, as it goes back to complete each
// local header; here every member is stored (method 0) and followed by a
// data descriptor (general purpose flag bit 3) that carries its CRC-32 and
// sizes, so nothing is rewritten (PKWARE APPNOTE 6.3.9, §4.3.9 data
// descriptor, §4.4.4 flag bit 3). The members' sizes are known before the
// first byte, so is the archive's length (an HTTP Content-Length).
// Without Zip64: at most 65,535 members and 4 GiB - 1 in all (refused
// beyond). Every member carries the DOS time 1980-01-01 00:00.
// Stored, not deflated: the DATA section's members are mostly DICOM, STL,
// already-compressed archives and PGD text, and a stored subset streams at
// the disk's speed.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

class ZipStreamWriter {
 public:
  struct Member {
    std::string name;  ///< '/'-separated, relative (checked with is_safe_member_name)
    std::uint64_t bytes = 0;
  };

  /// Throws InputError for an unsafe name, a repeated name, or an archive
  /// beyond the limits above.
  explicit ZipStreamWriter(std::vector<Member> members);

  /// The archive's exact length in bytes.
  std::uint64_t archive_bytes() const { return archive_bytes_; }
  std::size_t members() const { return members_.size(); }

  // The archive is, in order: for each member i, local_header(i), its data
  // given to add_data(i, ...) in pieces, data_descriptor(i); then
  // central_directory().
  std::string local_header(std::size_t i);
  void add_data(std::size_t i, std::string_view piece);
  /// Throws InputError when member i's data were not its declared size.
  std::string data_descriptor(std::size_t i);
  std::string central_directory() const;

 private:
  struct State {
    Member member;
    std::uint32_t offset = 0;
    std::uint32_t crc = 0;
    std::uint64_t written = 0;
  };
  std::vector<State> members_;
  std::uint64_t archive_bytes_ = 0;
};

}  // namespace vakhum
