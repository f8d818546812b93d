#pragma once
// Zip archives read in place (guide chapter I: the DATA section is made of
// .zip files), through libzip (PKWARE APPNOTE 6.3). Members are listed from
// the central directory and read one at a time; reading a member inflates
// only that member. Nothing is ever written into an archive, and a member's
// name is only ever a key inside its archive: it never becomes a path on the
// file system (see is_safe_member_name).
//
// Limits against hostile archives (zip bombs): a member is refused when it
// declares or expands to more than max_member_bytes, or, above
// ratio_checked_from bytes, when it expands more than max_expansion_ratio
// times its compressed size. The expansion is checked as it happens, so
// memory is never taken beyond the declared size.
//
// Every handle is per thread (libzip's archives are not thread-safe): each
// thread keeps a few archives open, so that reading the members of one
// archive one after another parses its central directory once per thread.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

inline constexpr std::uint64_t max_member_bytes = std::uint64_t{1} << 30;  // 1 GiB
inline constexpr std::uint64_t max_expansion_ratio = 1000;                 // 1000:1
inline constexpr std::uint64_t ratio_checked_from = std::uint64_t{1} << 16;  // 64 KiB: smaller members cannot be bombs

struct ZipMember {
  std::string name;                  ///< as stored, '/'-separated; a folder ends with '/'
  std::uint64_t size = 0;            ///< uncompressed bytes, as the central directory declares
  std::uint64_t compressed_size = 0; ///< bytes in the archive
  std::uint32_t crc = 0;             ///< CRC-32 of the uncompressed bytes
  std::uint16_t method = 0;          ///< 0 stored, 8 deflate, ... (ZIP_CM_*)
  bool encrypted = false;
  std::int64_t mtime = 0;            ///< modification time, seconds since 1970 (DOS time, local)

  bool is_folder() const { return !name.empty() && name.back() == '/'; }
};

/// Whether a member name may be used: relative, '/'-separated, without "..",
/// "." , empty components, backslashes, drive letters or control characters.
/// Names such as "../../x", "/etc/x" or "C:\\x" are refused.
bool is_safe_member_name(std::string_view name);

/// Whether `path` names a zip archive by its extension (".zip", any case).
bool has_zip_extension(const std::filesystem::path& path);

/// Every member of the archive, in central-directory order. Throws
/// ParseError naming the archive when it is not a zip file, is truncated
/// (no end of central directory) or its directory is inconsistent.
std::vector<ZipMember> list_zip_members(const std::filesystem::path& archive);

/// The member called `name` (a folder's name ends with '/'), or nullopt.
/// Throws as list_zip_members does for a bad archive.
std::optional<ZipMember> find_zip_member(const std::filesystem::path& archive, std::string_view name);

/// The whole member `name`, verified: its CRC is checked by libzip at the end
/// of the data, and its size against the central directory. Throws ParseError
/// naming the archive and member for a missing member, an unsafe name, an
/// encrypted member, an unsupported compression method, a bad CRC, truncated
/// data or an absurd expansion (see the limits above).
std::string read_zip_member(const std::filesystem::path& archive, std::string_view name);

/// The first `bytes` bytes of member `name` (fewer if it is shorter), for
/// sniffing its format: only those bytes are inflated. Throws as
/// read_zip_member does, except that the CRC is not checked.
std::string read_zip_member_head(const std::filesystem::path& archive, std::string_view name, std::size_t bytes);

}  // namespace vakhum
