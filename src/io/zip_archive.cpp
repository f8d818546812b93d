// Zip archives read in place through libzip (see zip_archive.h).
#include "vakhum/io/zip_archive.h"

#include <sys/stat.h>
#include <zip.h>

#include <algorithm>
#include <cctype>
#include <memory>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

std::string zip_message(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

std::string quoted(std::string_view member) { return "member '" + std::string(member) + "'"; }

// Why libzip could not open an archive, in the user's words.
std::string open_failure(int code) {
  switch (code) {
    case ZIP_ER_NOZIP:
      return "not a zip archive, or truncated (no end of central directory record)";
    case ZIP_ER_INCONS:
      return "inconsistent zip archive (damaged central directory)";
    case ZIP_ER_OPEN:
    case ZIP_ER_NOENT:
      return "cannot open file: " + zip_message(code);
    default:
      return "cannot read the zip archive: " + zip_message(code);
  }
}

// Why a member could not be read.
std::string read_failure(int code) {
  switch (code) {
    case ZIP_ER_CRC:
      return "CRC error: the data are damaged";
    case ZIP_ER_COMPNOTSUPP:
      return "unsupported compression method (expected stored or deflate)";
    case ZIP_ER_ENCRNOTSUPP:
    case ZIP_ER_NOPASSWD:
    case ZIP_ER_WRONGPASSWD:
      return "encrypted member (vakhum reads unencrypted archives only)";
    case ZIP_ER_EOF:
    case ZIP_ER_READ:
      return "truncated or unreadable data: " + zip_message(code);
    default:
      return "cannot be read: " + zip_message(code);
  }
}

// The archives this thread has open, the most recent first; an archive that
// changed on disk (another file renamed over it, or rewritten in place: its
// device and inode, size, modification or status-change time differ) is
// opened again. Size and modification time alone are not enough: a copy that
// keeps times, or two writes within one tick of a coarse file-system clock,
// leave both as they were.
class OpenArchives {
 public:
  ~OpenArchives() {
    for (Entry& entry : open_) zip_discard(entry.zip);
  }

  // `context` prefixes the messages ("member 'x': "), so that they name the member being read.
  zip_t* get(const std::filesystem::path& archive, const std::string& context) {
    struct stat status {};
    if (::stat(archive.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) {
      throw ParseError(archive.string(), 0, context + "cannot open the zip archive: no such file");
    }
    const std::string key = archive.string();
    for (auto it = open_.begin(); it != open_.end(); ++it) {
      if (it->key != key) continue;
      if (it->stamp == Stamp::of(status)) {
        std::rotate(open_.begin(), it, it + 1);
        return open_.front().zip;
      }
      zip_discard(it->zip);
      open_.erase(it);
      break;
    }
    int code = 0;
    zip_t* zip = zip_open(key.c_str(), ZIP_RDONLY, &code);
    if (zip == nullptr) throw ParseError(key, 0, context + open_failure(code));
    if (open_.size() == capacity) {
      zip_discard(open_.back().zip);
      open_.pop_back();
    }
    open_.insert(open_.begin(), Entry{key, zip, Stamp::of(status)});
    return zip;
  }

 private:
  // What identifies one version of a file on disk.
  struct Stamp {
    dev_t device;
    ino_t inode;
    off_t size;
    long long mtime_ns;
    long long ctime_ns;

    static Stamp of(const struct stat& status) {
      return {status.st_dev, status.st_ino, status.st_size, nanoseconds(status.st_mtim), nanoseconds(status.st_ctim)};
    }
    bool operator==(const Stamp&) const = default;
  };
  struct Entry {
    std::string key;
    zip_t* zip;
    Stamp stamp;
  };
  static constexpr std::size_t capacity = 4;
  static long long nanoseconds(const struct timespec& time) {
    return static_cast<long long>(time.tv_sec) * 1000000000LL + time.tv_nsec;
  }
  std::vector<Entry> open_;
};

zip_t* open_archive(const std::filesystem::path& archive, const std::string& context = {}) {
  thread_local OpenArchives archives;
  return archives.get(archive, context);
}

ZipMember member_at(zip_t* zip, zip_uint64_t index, const std::string& archive) {
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(zip, index, 0, &stat) != 0 || (stat.valid & ZIP_STAT_NAME) == 0) {
    throw ParseError(archive, 0, "central directory entry " + std::to_string(index) + " cannot be read: " +
                                     zip_strerror(zip));
  }
  ZipMember member;
  member.name = stat.name;
  if (stat.valid & ZIP_STAT_SIZE) member.size = stat.size;
  if (stat.valid & ZIP_STAT_COMP_SIZE) member.compressed_size = stat.comp_size;
  if (stat.valid & ZIP_STAT_CRC) member.crc = stat.crc;
  if (stat.valid & ZIP_STAT_COMP_METHOD) member.method = stat.comp_method;
  if (stat.valid & ZIP_STAT_ENCRYPTION_METHOD) member.encrypted = stat.encryption_method != ZIP_EM_NONE;
  if (stat.valid & ZIP_STAT_MTIME) member.mtime = static_cast<std::int64_t>(stat.mtime);
  return member;
}

struct ZipFileCloser {
  void operator()(zip_file_t* file) const { zip_fclose(file); }
};

}  // namespace

bool is_safe_member_name(std::string_view name) {
  if (name.empty() || name.front() == '/') return false;
  if (name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':') return false;
  for (const char c : name) {
    if (c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  }
  // Components between '/' separators; a folder's name ends with one '/'.
  const std::string_view body = name.back() == '/' ? name.substr(0, name.size() - 1) : name;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(body.find('/', start), body.size());
    const std::string_view component = body.substr(start, end - start);
    if (component.empty() || component == "." || component == "..") return false;
    if (end == body.size()) break;
    start = end + 1;
  }
  return true;
}

bool has_zip_extension(const std::filesystem::path& path) { return lower_extension(path) == ".zip"; }

std::vector<ZipMember> list_zip_members(const std::filesystem::path& archive) {
  const std::string name = archive.string();
  zip_t* zip = open_archive(archive);
  const zip_int64_t count = zip_get_num_entries(zip, 0);
  if (count < 0) throw ParseError(name, 0, "cannot count the members: " + std::string(zip_strerror(zip)));
  std::vector<ZipMember> members;
  members.reserve(static_cast<std::size_t>(count));
  for (zip_int64_t i = 0; i < count; ++i) members.push_back(member_at(zip, static_cast<zip_uint64_t>(i), name));
  return members;
}

namespace {

// A member opened for reading, after the checks every read makes.
struct OpenMember {
  std::unique_ptr<zip_file_t, ZipFileCloser> file;
  ZipMember member;
};

OpenMember open_member(const std::filesystem::path& archive, std::string_view name) {
  const auto fail = [&](const std::string& why) { return ParseError(archive.string(), 0, quoted(name) + ": " + why); };
  if (!is_safe_member_name(name)) throw fail("unsafe member name (absolute, or with '..', '\\' or a drive letter)");
  zip_t* zip = open_archive(archive, quoted(name) + ": ");
  const zip_int64_t index = zip_name_locate(zip, std::string(name).c_str(), 0);
  if (index < 0) throw fail("no such member in the archive");
  OpenMember open{nullptr, member_at(zip, static_cast<zip_uint64_t>(index), archive.string())};
  const ZipMember& member = open.member;
  if (member.is_folder()) throw fail("is a folder, not a file");
  if (member.encrypted) throw fail(read_failure(ZIP_ER_NOPASSWD));
  if (member.size > max_member_bytes) {
    throw fail("declares " + std::to_string(member.size) + " bytes, over the limit of " +
               std::to_string(max_member_bytes) + " (1 GiB)");
  }
  if (member.size > ratio_checked_from &&
      member.size / std::max<std::uint64_t>(member.compressed_size, 1) > max_expansion_ratio) {
    throw fail("declares an expansion of " + std::to_string(member.size) + " bytes from " +
               std::to_string(member.compressed_size) + " (over " + std::to_string(max_expansion_ratio) +
               ":1): refused as a zip bomb");
  }
  open.file.reset(zip_fopen_index(zip, static_cast<zip_uint64_t>(index), 0));
  if (!open.file) throw fail(read_failure(zip_error_code_zip(zip_get_error(zip))));
  return open;
}

}  // namespace

std::optional<ZipMember> find_zip_member(const std::filesystem::path& archive, std::string_view name) {
  zip_t* zip = open_archive(archive);
  const zip_int64_t index = zip_name_locate(zip, std::string(name).c_str(), 0);
  if (index < 0) return std::nullopt;
  return member_at(zip, static_cast<zip_uint64_t>(index), archive.string());
}

std::string read_zip_member(const std::filesystem::path& archive, std::string_view name) {
  OpenMember open = open_member(archive, name);
  const std::uint64_t size = open.member.size;
  const auto fail = [&](const std::string& why) { return ParseError(archive.string(), 0, quoted(name) + ": " + why); };
  // Read to the end (libzip checks the CRC there), one byte beyond the
  // declared size at most: a member that expands further is refused.
  std::string bytes(static_cast<std::size_t>(size) + 1, '\0');
  std::size_t done = 0;
  while (true) {
    const zip_int64_t got = zip_fread(open.file.get(), bytes.data() + done, bytes.size() - done);
    if (got < 0) throw fail(read_failure(zip_error_code_zip(zip_file_get_error(open.file.get()))));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
    if (done > size) throw fail("expands beyond its declared " + std::to_string(size) + " bytes");
  }
  if (done != size) throw fail("truncated data: " + std::to_string(done) + " of " + std::to_string(size) + " bytes");
  bytes.resize(done);
  return bytes;
}

std::string read_zip_member_head(const std::filesystem::path& archive, std::string_view name, std::size_t bytes) {
  OpenMember open = open_member(archive, name);
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(bytes, open.member.size)), '\0');
  std::size_t done = 0;
  while (done < head.size()) {
    const zip_int64_t got = zip_fread(open.file.get(), head.data() + done, head.size() - done);
    if (got < 0) {
      throw ParseError(archive.string(), 0,
                       quoted(name) + ": " + read_failure(zip_error_code_zip(zip_file_get_error(open.file.get()))));
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  head.resize(done);
  return head;
}

}  // namespace vakhum
