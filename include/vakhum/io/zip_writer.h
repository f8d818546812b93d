#pragma once
// Writing zip archives (guide chapter I: the DATA section is made of .zip
// files, "each of which is available in a separate .zip file"), through
// libzip (PKWARE APPNOTE 6.3), so that a generated database is laid out as
// the guide's repository. zip_archive.h reads them back.
//
// Deterministic: the same members give the same bytes on every run, machine
// and time zone. Members are written in the order given; each carries the
// given DOS date and time (default 1980-01-01 00:00:00, the earliest a zip
// can hold) written as is, never through the local time zone; the external
// attributes are a Unix regular file 0644 (a folder 0755); libzip adds no
// extra field (no extended timestamp, no Zip64 below 4 GiB). Deflate output
// is zlib's, fixed for a given zlib version and level.
//
// The archive is built in memory (the members are not copied: libzip reads
// them where they are), then written with write_file_atomically: a failure
// leaves no file, and any path an OutputSet hands out can be written.
// One archive is deflated on one thread (libzip compresses at zip_close);
// write several archives on parallel_for's threads (io/parallel.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vakhum {

enum class ZipMethod { deflate, store };

/// One member to write.
struct ZipOutputMember {
  /// '/'-separated, relative; a folder's name ends with '/' and it has no bytes.
  std::string name;
  std::string bytes;
  ZipMethod method = ZipMethod::deflate;
};

/// A member's modification time as the archive stores it (DOS date and
/// time: local time of no stated zone, 2-second steps).
struct ZipTime {
  int year = 1980;  ///< 1980 to 2107
  int month = 1;    ///< 1 to 12
  int day = 1;      ///< 1 to 31
  int hour = 0;     ///< 0 to 23
  int minute = 0;   ///< 0 to 59
  int second = 0;   ///< 0 to 59, even (DOS time has 2-second steps)
};

struct ZipWriteOptions {
  /// zlib's level for deflated members, 1 (fastest) to 9 (smallest); 6 is
  /// zlib's own default. Give 1 for CT slices: their noise makes deflate
  /// slow and the higher levels gain little (bench/writer_kernels.cpp: 600
  /// slices of 256 x 256, 75.7 MiB of DICOM, take 1.9 s of CPU at level 1
  /// for 41.2 MiB, 9 s at level 6 for 39.4 MiB; stored, 0.6 s).
  int deflate_level = 6;
  ZipTime time = {};      ///< of every member
};

/// The archive holding `members` in this order. Throws InputError naming
/// the member for an unsafe name (is_safe_member_name in zip_archive.h:
/// absolute, "..", "\\", a drive letter, control characters), a name given
/// twice, a folder with bytes; and for a level or a time out of range.
/// `archive_name` only names the archive in messages.
std::string zip_archive_bytes(const std::vector<ZipOutputMember>& members, const ZipWriteOptions& options = {},
                              const std::string& archive_name = "zip archive");

/// Writes zip_archive_bytes(members, options) to `archive`, atomically
/// (io/atomic_output.h). Throws as zip_archive_bytes does, and
/// OutputPathError / std::runtime_error as write_file_atomically does.
void write_zip_archive(const std::filesystem::path& archive, const std::vector<ZipOutputMember>& members,
                       const ZipWriteOptions& options = {});

}  // namespace vakhum
