// Zip archives written through libzip, in memory, deterministically (see zip_writer.h).
#include "vakhum/io/zip_writer.h"

#include <sys/stat.h>
#include <zip.h>

#include <memory>
#include <set>
#include <string_view>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace {

struct SourceFree {
  void operator()(zip_source_t* source) const { zip_source_free(source); }
};
struct ArchiveDiscard {
  void operator()(zip_t* zip) const { zip_discard(zip); }
};

// The DOS date and time fields of APPNOTE 4.4.6 (MS-DOS FileTimeToDosDateTime layout).
void check_time(const ZipTime& t, const std::string& archive) {
  const bool ok = t.year >= 1980 && t.year <= 2107 && t.month >= 1 && t.month <= 12 && t.day >= 1 && t.day <= 31 &&
                  t.hour >= 0 && t.hour <= 23 && t.minute >= 0 && t.minute <= 59 && t.second >= 0 &&
                  t.second <= 59 && t.second % 2 == 0;
  if (!ok) {
    throw InputError(archive + ": member time " + std::to_string(t.year) + "-" + std::to_string(t.month) + "-" +
                     std::to_string(t.day) + " " + std::to_string(t.hour) + ":" + std::to_string(t.minute) + ":" +
                     std::to_string(t.second) +
                     " cannot be a DOS time (years 1980 to 2107, an even number of seconds)");
  }
}

std::uint16_t dos_date(const ZipTime& t) {
  return static_cast<std::uint16_t>((t.year - 1980) << 9 | t.month << 5 | t.day);
}
std::uint16_t dos_time(const ZipTime& t) {
  return static_cast<std::uint16_t>(t.hour << 11 | t.minute << 5 | t.second / 2);
}

// An archive of no member: libzip writes nothing for one (it removes the
// file), so the 22-byte end of central directory record (APPNOTE 4.3.16) is
// the whole archive, as Python's zipfile writes it.
std::string empty_archive() { return std::string("PK\x05\x06", 4) + std::string(18, '\0'); }

}  // namespace

std::string zip_archive_bytes(const std::vector<ZipOutputMember>& members, const ZipWriteOptions& options,
                              const std::string& archive_name) {
  const auto fail = [&](const std::string& why) { return InputError(archive_name + ": " + why); };
  if (options.deflate_level < 1 || options.deflate_level > 9) {
    throw fail("deflate level " + std::to_string(options.deflate_level) + ": expected 1 to 9");
  }
  check_time(options.time, archive_name);
  std::set<std::string_view> names;
  for (const ZipOutputMember& member : members) {
    if (!is_safe_member_name(member.name)) {
      throw fail("member '" + member.name + "': unsafe member name (empty, absolute, or with '..', '.', an empty "
                 "component, '\\', a drive letter or a control character)");
    }
    if (!names.insert(member.name).second) throw fail("member '" + member.name + "' is given twice");
    if (member.name.back() == '/' && !member.bytes.empty()) {
      throw fail("member '" + member.name + "' is a folder (its name ends with '/') but has bytes");
    }
  }
  if (members.empty()) return empty_archive();

  zip_error_t error;
  zip_error_init(&error);
  const auto libzip_failure = [&](const std::string& what, const char* why) {
    return std::runtime_error(archive_name + ": libzip cannot " + what + ": " + why);
  };
  std::unique_ptr<zip_source_t, SourceFree> target(zip_source_buffer_create(nullptr, 0, 0, &error));
  if (!target) throw libzip_failure("create the archive in memory", zip_error_strerror(&error));
  zip_source_keep(target.get());  // the archive's bytes stay in it after zip_close
  std::unique_ptr<zip_t, ArchiveDiscard> zip(zip_open_from_source(target.get(), ZIP_TRUNCATE, &error));
  if (!zip) {
    zip_source_free(target.get());  // the reference zip_source_keep added, which a failed open does not take
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw libzip_failure("create the archive in memory", why.c_str());
  }
  zip_error_fini(&error);

  for (const ZipOutputMember& member : members) {
    const bool folder = member.name.back() == '/';
    zip_int64_t index = -1;
    if (folder) {
      index = zip_dir_add(zip.get(), member.name.c_str(), ZIP_FL_ENC_UTF_8);
    } else {
      zip_source_t* source = zip_source_buffer(zip.get(), member.bytes.data(), member.bytes.size(), 0);
      if (source != nullptr) {
        index = zip_file_add(zip.get(), member.name.c_str(), source, ZIP_FL_ENC_UTF_8);
        if (index < 0) zip_source_free(source);
      }
    }
    const auto at = static_cast<zip_uint64_t>(index);
    const bool store = folder || member.method == ZipMethod::store;
    if (index < 0 ||
        zip_set_file_compression(zip.get(), at, store ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                                 store ? 0 : static_cast<zip_uint32_t>(options.deflate_level)) != 0 ||
        zip_file_set_dostime(zip.get(), at, dos_time(options.time), dos_date(options.time), 0) != 0 ||
        zip_file_set_external_attributes(zip.get(), at, 0, ZIP_OPSYS_UNIX,
                                         static_cast<zip_uint32_t>((folder ? S_IFDIR | 0755 : S_IFREG | 0644)) << 16) !=
            0) {
      throw libzip_failure("add member '" + member.name + "'", zip_strerror(zip.get()));
    }
  }
  // zip_close compresses and writes every member into `target`.
  if (zip_close(zip.get()) != 0) throw libzip_failure("write the archive", zip_strerror(zip.get()));
  zip.release();  // closed: zip_close freed it

  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_source_stat(target.get(), &stat) != 0 || (stat.valid & ZIP_STAT_SIZE) == 0 ||
      zip_source_open(target.get()) != 0) {
    throw libzip_failure("read the archive back", zip_error_strerror(zip_source_error(target.get())));
  }
  std::string bytes(static_cast<std::size_t>(stat.size), '\0');
  const zip_int64_t read = zip_source_read(target.get(), bytes.data(), stat.size);
  zip_source_close(target.get());
  if (read != static_cast<zip_int64_t>(stat.size)) {
    throw libzip_failure("read the archive back", zip_error_strerror(zip_source_error(target.get())));
  }
  return bytes;
}

void write_zip_archive(const std::filesystem::path& archive, const std::vector<ZipOutputMember>& members,
                       const ZipWriteOptions& options) {
  write_file_atomically(archive, zip_archive_bytes(members, options, archive.string()));
}

}  // namespace vakhum
