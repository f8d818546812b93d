// Input paths, plain or through a zip archive (see input_file.h).
#include "vakhum/io/input_file.h"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace fs = std::filesystem;
namespace {

bool is_regular(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

bool is_archive_file(const fs::path& path) { return has_zip_extension(path) && is_regular(path); }

// The members of `archive` under `prefix` ("" or "dir/"), as input paths.
void list_members(const fs::path& archive, std::string_view prefix, InputListing& listing) {
  std::vector<ZipMember> members;
  try {
    members = list_zip_members(archive);
  } catch (const ParseError& e) {
    listing.problems.push_back(std::string(e.what()) + "; left out");
    return;
  }
  for (const ZipMember& member : members) {
    if (member.is_folder() || !member.name.starts_with(prefix)) continue;
    if (!is_safe_member_name(member.name)) {
      listing.problems.push_back(archive.string() + ": member '" + member.name +
                                 "': unsafe name (absolute, or with '..'); left out");
      continue;
    }
    listing.files.push_back(archive.string() + "/" + member.name);
  }
}

thread_local const InputBytesScope* live_scope = nullptr;

const std::string_view* scoped_bytes(const fs::path& path) { return InputBytesScope::bytes_for(path); }

// The member part of a location that names a folder, ending in '/'.
std::string folder_prefix(const std::string& member) {
  return member.empty() || member.back() == '/' ? member : member + "/";
}

}  // namespace

std::optional<ArchiveLocation> archive_location(const fs::path& path) {
  std::error_code error;
  if (fs::exists(path, error)) return std::nullopt;
  fs::path prefix;
  for (auto it = path.begin(); it != path.end(); ++it) {
    prefix /= *it;
    if (!is_archive_file(prefix)) continue;
    ArchiveLocation location{prefix, {}};
    for (auto rest = std::next(it); rest != path.end(); ++rest) {
      const std::string component = rest->string();
      if (component == "." || component == "..") {
        throw ParseError(prefix.string(), 0, "member path '" + path.string() +
                                                 "': '.' and '..' are not allowed inside an archive");
      }
      if (!location.member.empty() && location.member.back() != '/') location.member += '/';
      location.member += component;  // an empty last component (a trailing '/') keeps the folder's '/'
    }
    return location;
  }
  return std::nullopt;
}

bool is_input_file(const fs::path& path) {
  if (is_regular(path)) return true;
  try {
    const auto location = archive_location(path);
    if (!location || location->member.empty() || location->member.back() == '/') return false;
    const auto member = find_zip_member(location->archive, location->member);
    return member && !member->is_folder();
  } catch (const ParseError&) {
    return false;
  }
}

bool is_input_folder(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error) || is_archive_file(path)) return true;
  try {
    const auto location = archive_location(path);
    if (!location) return false;
    const std::string prefix = folder_prefix(location->member);
    if (prefix.empty()) return true;
    const std::vector<ZipMember> members = list_zip_members(location->archive);
    return std::any_of(members.begin(), members.end(),
                       [&](const ZipMember& m) { return m.name.starts_with(prefix); });
  } catch (const ParseError&) {
    return false;
  }
}

InputBytesScope::InputBytesScope(const fs::path& path, std::string_view bytes) : path_(path), bytes_(bytes) {
  live_scope = this;
}

InputBytesScope::~InputBytesScope() { live_scope = nullptr; }

const std::string_view* InputBytesScope::bytes_for(const fs::path& path) {
  return live_scope != nullptr && live_scope->path_ == path ? &live_scope->bytes_ : nullptr;
}

std::system_error cannot_open_error(const fs::path& path) {
  return std::system_error(errno, std::generic_category(), path.string() + ": cannot open file");
}

std::string read_file(const fs::path& path) {
  if (const std::string_view* bytes = scoped_bytes(path)) return std::string(*bytes);
  if (const auto location = archive_location(path)) return read_zip_member(location->archive, location->member);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cannot_open_error(path);
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw std::runtime_error(path.string() + ": cannot determine file size");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  in.read(bytes.data(), size);
  if (!in) throw std::runtime_error(path.string() + ": read failed");
  return bytes;
}

std::string read_file_head(const fs::path& path, std::size_t bytes) {
  if (const std::string_view* scoped = scoped_bytes(path)) return std::string(scoped->substr(0, bytes));
  try {
    if (const auto location = archive_location(path)) {
      return read_zip_member_head(location->archive, location->member, bytes);
    }
  } catch (const ParseError&) {
    return {};
  }
  std::string head(bytes, '\0');
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return {};
  head.resize(std::fread(head.data(), 1, bytes, file));
  std::fclose(file);
  return head;
}

std::optional<std::uintmax_t> input_file_size(const fs::path& path) {
  if (const std::string_view* bytes = scoped_bytes(path)) return bytes->size();
  try {
    if (const auto location = archive_location(path)) {
      const auto member = find_zip_member(location->archive, location->member);
      return member ? std::optional<std::uintmax_t>(member->size) : std::nullopt;
    }
  } catch (const ParseError&) {
    return std::nullopt;
  }
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  return error ? std::nullopt : std::optional<std::uintmax_t>(size);
}

InputFile::InputFile(const fs::path& path) {
  if (const std::string_view* bytes = scoped_bytes(path)) {
    bytes_ = *bytes;
    file_ = ::fmemopen(bytes_.data(), bytes_.size(), "rb");
  } else if (const auto location = archive_location(path)) {
    bytes_ = read_zip_member(location->archive, location->member);
    file_ = ::fmemopen(bytes_.data(), bytes_.size(), "rb");
  } else {
    file_ = std::fopen(path.c_str(), "rb");
  }
  if (file_ == nullptr) throw cannot_open_error(path);
}

InputFile::~InputFile() { std::fclose(file_); }

std::unique_ptr<std::istream> open_input_stream(const fs::path& path) {
  if (const std::string_view* bytes = scoped_bytes(path)) return std::make_unique<std::istringstream>(std::string(*bytes));
  if (const auto location = archive_location(path)) {
    return std::make_unique<std::istringstream>(read_zip_member(location->archive, location->member));
  }
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw cannot_open_error(path);
  return file;
}

InputListing list_input_files(const fs::path& path) {
  InputListing listing;
  std::error_code error;
  if (fs::is_directory(path, error)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, error), end;
    for (; !error && it != end; it.increment(error)) {
      if (!it->is_regular_file(error)) continue;
      if (has_zip_extension(it->path())) {
        list_members(it->path(), "", listing);
      } else {
        listing.files.push_back(it->path());
      }
    }
    if (error) listing.problems.push_back(path.string() + ": folder not read to the end: " + error.message());
  } else if (is_archive_file(path)) {
    list_members(path, "", listing);
  } else if (is_input_file(path)) {
    listing.files.push_back(path);
  } else if (is_input_folder(path)) {
    const auto location = archive_location(path);
    list_members(location->archive, folder_prefix(location->member), listing);
  } else {
    throw InputError(path.string() + ": no such file or folder");
  }
  std::sort(listing.files.begin(), listing.files.end());
  return listing;
}

}  // namespace vakhum
