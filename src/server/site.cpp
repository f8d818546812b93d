// What every route of the website shares (see site.h).
#include "vakhum/server/site.h"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/mapped_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"

namespace vakhum::server {
namespace fs = std::filesystem;

namespace {

fs::path configured_directory(const char* variable, const fs::path& installed, const fs::path& sources) {
  const char* value = std::getenv(variable);
  if (value != nullptr && *value != '\0') return value;
  std::error_code error;
  if (fs::is_directory(sources, error)) return sources;
  return installed;
}

bool inside(const fs::path& path, const fs::path& folder) {
  const auto [a, b] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  return a == folder.end();
}

// The files of `folder` below `subfolders` (all of it when empty) served
// under `prefix`: prefix + their '/'-separated path relative to `folder`.
void list_files(const fs::path& folder, const std::vector<std::string>& subfolders, const std::string& prefix,
                const std::vector<std::string>& skip, std::map<std::string, fs::path>& files) {
  std::error_code error;
  const std::vector<std::string> starts = subfolders.empty() ? std::vector<std::string>{""} : subfolders;
  for (const std::string& start : starts) {
    const fs::path base = folder / start;
    if (!fs::is_directory(base, error)) continue;
    for (fs::recursive_directory_iterator it(base, error), end; !error && it != end; it.increment(error)) {
      const std::string relative = it->path().lexically_relative(folder).generic_string();
      if (std::any_of(skip.begin(), skip.end(), [&](const std::string& s) { return relative.starts_with(s); })) {
        if (it->is_directory(error)) it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(error)) files[prefix + relative] = it->path();
    }
  }
}

}  // namespace

fs::path web_directory() {
  return configured_directory("VAKHUM_WEB_DIR", VAKHUM_INSTALL_DATA_DIR "/web", VAKHUM_SOURCE_DIR "/web");
}

fs::path docs_directory() {
  return configured_directory("VAKHUM_DOCS_DIR", VAKHUM_INSTALL_DATA_DIR "/docs", VAKHUM_SOURCE_DIR "/docs");
}

Site::Site(SiteOptions options)
    : options_(std::move(options)),
      previews_(options_.preview_budget_bytes, options_.preview_slots, options_.preview_wait) {
  std::error_code error;
  canonical_root_ = fs::canonical(options_.root, error);
  if (error) throw InputError(options_.root.string() + ": cannot open the tree: " + error.message());
  catalog_ = open_catalog(options_.catalog.empty() ? default_catalog_path(options_.root).string() : options_.catalog,
                          true);
  if (options_.web.empty()) options_.web = web_directory();
  if (options_.docs.empty()) options_.docs = docs_directory();
  // The front end: web/'s own files, and the parts of the npm packages that
  // the pages import (web/package.json), never node_modules as a whole.
  list_files(options_.web, {}, "/static/", {"node_modules", "package.json", "package-lock.json"}, web_paths_);
  list_files(options_.web / "node_modules", {"three/build", "three/examples/jsm", "uplot/dist"}, "/vendor/", {},
             web_paths_);
}

std::shared_ptr<const Site::EntryRecord> Site::entry_record(const std::string& id) {
  if (id.empty() || id.size() > 18 || !std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return nullptr;
  }
  std::int64_t value = 0;
  std::from_chars(id.data(), id.data() + id.size(), value);
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(entries_mutex_);
    const auto it = entries_.find(value);
    if (it != entries_.end() && now - it->second.read < entry_lifetime) return it->second.record;
  }
  std::optional<CatalogEntry> entry = catalog_->entry(value);
  if (!entry) return nullptr;
  auto record = std::make_shared<EntryRecord>();
  record->json = entry_json(*entry).dump();
  record->json_sha256 = sha256_hex(record->json);
  record->entry = std::move(*entry);
  std::lock_guard lock(entries_mutex_);
  if (entries_.size() > 100000) entries_.clear();  // bounded: a crawler walking every id
  entries_[value] = {record, now};
  return record;
}

std::shared_ptr<const CatalogEntry> Site::entry(const std::string& id) {
  auto record = entry_record(id);
  if (!record) return nullptr;
  return std::shared_ptr<const CatalogEntry>(record, &record->entry);
}

std::optional<Site::FileBytes> Site::file_bytes(const CatalogEntry& entry, bool read) const {
  const fs::path on_disk = options_.root / (entry.archive.empty() ? entry.path : entry.archive);
  // One stat per request; the path is resolved again (and checked to lie
  // inside ROOT) only when the file it names is not the one seen before, so
  // a link re-pointed out of the tree is caught.
  struct stat status {};
  if (::stat(on_disk.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) return std::nullopt;
  const auto mtime = static_cast<std::int64_t>(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec;
  const auto size = static_cast<std::uint64_t>(status.st_size);
  std::unique_lock lock(mapped_mutex_);
  SeenFile& seen = seen_[on_disk.string()];
  if (seen.device != status.st_dev || seen.inode != status.st_ino || seen.size != size || seen.mtime_ns != mtime) {
    std::error_code error;
    const fs::path resolved = fs::canonical(on_disk, error);
    if (error || !inside(resolved, canonical_root_)) {
      seen_.erase(on_disk.string());
      return std::nullopt;
    }
    if (seen_.size() > 4096) {  // bounded
      seen_.clear();
    }
    SeenFile& fresh = seen_[on_disk.string()];
    fresh = {status.st_dev, status.st_ino, size, mtime, nullptr, {}};
    if (entry.archive.empty()) {
      // Mapped once and kept while unchanged (not mapped per request).
      auto file = std::make_shared<const MappedFile>(resolved);
      fresh.bytes = file->text();
      fresh.mapping = std::move(file);
    }
  }
  const SeenFile& file = seen_[on_disk.string()];
  if (entry.archive.empty()) {
    if (size != entry.bytes || mtime != entry.mtime_ns) {
      throw InputError(entry.path + ": changed since the catalog was made; run `vakhum db index` again");
    }
    return FileBytes{file.mapping, file.bytes};
  }
  lock.unlock();
  if (!read) return FileBytes{};
  auto bytes = std::make_shared<const std::string>(read_file(on_disk / entry.path.substr(entry.archive.size() + 1)));
  if (bytes->size() != entry.bytes) {
    throw InputError(entry.path + ": changed since the catalog was made; run `vakhum db index` again");
  }
  const std::string_view view = *bytes;
  return FileBytes{bytes, view};
}

std::shared_ptr<const Site::WebFile> Site::web_file(const std::string& url_path) {
  const auto path = web_paths_.find(url_path);
  if (path == web_paths_.end()) return nullptr;
  std::lock_guard lock(web_mutex_);
  auto& file = web_files_[url_path];
  if (!file) {
    std::string bytes = read_file(path->second);
    std::string sha = sha256_hex(bytes);
    file = std::make_shared<const WebFile>(WebFile{path->second, std::move(bytes), std::move(sha)});
  }
  return file;
}

std::string content_type_of(const std::string& name) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},   {".css", "text/css; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"}, {".mjs", "text/javascript; charset=utf-8"},
      {".json", "application/json"},           {".map", "application/json"},
      {".md", "text/markdown; charset=utf-8"}, {".txt", "text/plain; charset=utf-8"},
      {".csv", "text/csv; charset=utf-8"},     {".pgd", "text/plain; charset=utf-8"},
      {".svg", "image/svg+xml"},               {".png", "image/png"},
      {".tif", "image/tiff"},                  {".tiff", "image/tiff"},
      {".pdf", "application/pdf"},             {".zip", "application/zip"},
      {".gz", "application/gzip"},             {".dcm", "application/dicom"},
      {".stl", "model/stl"},                   {".wrl", "model/vrml"},
      {".x3d", "model/x3d+xml"},               {".glb", "model/gltf-binary"},
      {".obj", "model/obj"},                   {".ply", "text/plain; charset=utf-8"},
      {".vtu", "application/xml"},             {".xml", "application/xml"},
      {".nrrd", "application/octet-stream"},   {".wasm", "application/wasm"},
  };
  const std::string extension = lower_extension(name);
  const auto it = types.find(extension);
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool is_compressible_type(const std::string& type) {
  return type.starts_with("text/") || type.starts_with("application/json") || type == "image/svg+xml" ||
         type == "application/xml" || type == "model/vrml" || type == "model/x3d+xml" || type == "model/obj";
}

}  // namespace vakhum::server
