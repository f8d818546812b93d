#pragma once
// Zip archives for the tests, written with libzip's writing API (an
// independent writer: vakhum's own reader is what the tests check), then
// damaged byte by byte where a test needs a hostile one (PKWARE APPNOTE
// 6.3: local file header §4.3.7, central directory header §4.3.12, end of
// central directory record §4.3.16). No binary fixture is committed.
//
//   test::write_zip(dir / "a.zip", {test::stored("notes.txt", text), test::folder("dir/"),
//                                   test::deflated("dir/data.bin", bytes)});

#include <zip.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace vakhum::test {

enum class Method { store, deflate };

struct ZipEntry {
  std::string name;  ///< a folder's ends with '/' (and has no bytes)
  std::string bytes;
  Method method = Method::deflate;
};

inline ZipEntry stored(std::string name, std::string bytes) { return {std::move(name), std::move(bytes), Method::store}; }
inline ZipEntry deflated(std::string name, std::string bytes) {
  return {std::move(name), std::move(bytes), Method::deflate};
}
inline ZipEntry folder(std::string name) { return {std::move(name), "", Method::store}; }

/// Writes `entries`, in this order, into the zip archive `file` (deflate at
/// level 9); std::runtime_error naming the file and entry if libzip fails.
inline void write_zip(const std::filesystem::path& file, const std::vector<ZipEntry>& entries) {
  int code = 0;
  zip_t* zip = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (zip == nullptr) throw std::runtime_error(file.string() + ": libzip cannot create the archive");
  for (const ZipEntry& entry : entries) {
    zip_int64_t index = -1;
    if (entry.name.ends_with('/') && entry.bytes.empty()) {
      index = zip_dir_add(zip, entry.name.c_str(), ZIP_FL_ENC_UTF_8);
    } else {
      zip_source_t* source = zip_source_buffer(zip, entry.bytes.data(), entry.bytes.size(), 0);
      index = source == nullptr ? -1 : zip_file_add(zip, entry.name.c_str(), source, ZIP_FL_ENC_UTF_8);
      if (index < 0 && source != nullptr) zip_source_free(source);
      if (index >= 0) {
        const bool store = entry.method == Method::store;
        zip_set_file_compression(zip, static_cast<zip_uint64_t>(index), store ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                                 store ? 0 : 9);
      }
    }
    if (index < 0) {
      const std::string why = zip_strerror(zip);
      zip_discard(zip);
      throw std::runtime_error(file.string() + ": libzip cannot add '" + entry.name + "': " + why);
    }
  }
  if (zip_close(zip) != 0) {
    const std::string why = zip_strerror(zip);
    zip_discard(zip);
    throw std::runtime_error(file.string() + ": libzip cannot write the archive: " + why);
  }
}

/// The bytes of a file on disk, as they are (no archive paths, no gzip).
inline std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The CRC-32 of `bytes` by zlib (not libzip's), which a member's entry must carry.
inline std::uint32_t zlib_crc32(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

}  // namespace vakhum::test
