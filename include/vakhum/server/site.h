#pragma once
// The repository website of a VAKHUM tree (guide chapter I): what every
// route shares. The catalog (database/catalog.h) says what the tree holds;
// a file is only ever reached through its catalog entry, never through a
// path taken from a URL. Static files of the front end (web/) are served
// from a list made when the site opens, so neither can a URL reach them
// by path.
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "vakhum/database/catalog.h"
#include "vakhum/server/http_exchange.h"
#include "vakhum/server/preview_cache.h"

namespace vakhum::server {

struct SiteOptions {
  std::filesystem::path root;     ///< the VAKHUM tree (DOC/ and DATA/)
  /// The catalog's location (open_catalog: an SQLite file, or a PostgreSQL
  /// URL or connection string); empty: default_catalog_path(root).
  std::string catalog;
  /// The front end: web/ of the source tree or of the installation
  /// (web_directory()).
  std::filesystem::path web;
  /// The project's documentation, rendered at /docs/ (docs/*.md).
  std::filesystem::path docs;
  std::size_t preview_budget_bytes = std::size_t{512} << 20;
  /// Previews made at once, and how long a request waits for a slot
  /// (server/preview_cache.h).
  std::size_t preview_slots = 2;
  std::chrono::milliseconds preview_wait{10'000};
};

/// web/ of the installation ($prefix/share/vakhum/web) or, in a build tree,
/// of the sources; VAKHUM_WEB_DIR overrides both.
std::filesystem::path web_directory();
/// docs/ likewise ($prefix/share/doc/vakhum, or the sources'; VAKHUM_DOCS_DIR).
std::filesystem::path docs_directory();

class Site {
 public:
  /// Opens the catalog read-only and lists the front end's files. Throws
  /// InputError when the catalog is missing or unreadable.
  explicit Site(SiteOptions options);

  const SiteOptions& options() const { return options_; }
  const std::filesystem::path& root() const { return options_.root; }
  const Catalog& catalog() const { return *catalog_; }
  PreviewCache& previews() { return previews_; }

  /// The entry of `id` (a decimal catalog id) with its JSON form
  /// (entry_json) and that JSON's sha256; nullptr when there is none.
  /// Entries are kept in memory for entry_lifetime after being read from
  /// the catalog, so that a busy entry costs no query per request; a
  /// re-index is seen within that time.
  struct EntryRecord {
    CatalogEntry entry;
    std::string json;
    std::string json_sha256;
  };
  std::shared_ptr<const EntryRecord> entry_record(const std::string& id);
  /// The entry alone, as entry_record has it.
  std::shared_ptr<const CatalogEntry> entry(const std::string& id);
  static constexpr std::chrono::milliseconds entry_lifetime{1000};

  /// The bytes of an entry's file; nullopt unless it is a file inside ROOT
  /// once symbolic links are resolved (a link out of the tree is never
  /// followed). Its size, and for a loose file its modification time, must
  /// be those indexed: throws InputError naming the entry when they are not.
  /// A loose file is mapped, not copied.
  struct FileBytes {
    std::shared_ptr<const void> owner;
    std::string_view bytes;
  };
  /// With `read` false, only that the file is there is checked: an archive
  /// member is not inflated (a revalidation that the ETag answers).
  std::optional<FileBytes> file_bytes(const CatalogEntry& entry, bool read = true) const;

  /// The front-end file served at `url_path` ("/static/site.js",
  /// "/vendor/three/build/three.module.js"), read once, with its sha256;
  /// nullptr when there is none.
  struct WebFile {
    std::filesystem::path path;
    std::string bytes;
    std::string sha256;
  };
  std::shared_ptr<const WebFile> web_file(const std::string& url_path);

 private:
  SiteOptions options_;
  std::filesystem::path canonical_root_;
  std::unique_ptr<Catalog> catalog_;
  PreviewCache previews_;
  struct CachedRecord {
    std::shared_ptr<const EntryRecord> record;
    std::chrono::steady_clock::time_point read;
  };
  std::mutex entries_mutex_;
  std::unordered_map<std::int64_t, CachedRecord> entries_;
  // A file of the tree as last resolved: which file it was, and a loose
  // file's mapping.
  struct SeenFile {
    std::uint64_t device = 0, inode = 0, size = 0;
    std::int64_t mtime_ns = 0;
    std::shared_ptr<const void> mapping;
    std::string_view bytes;
  };
  mutable std::mutex mapped_mutex_;
  mutable std::unordered_map<std::string, SeenFile> seen_;
  std::map<std::string, std::filesystem::path> web_paths_;
  std::mutex web_mutex_;
  std::map<std::string, std::shared_ptr<const WebFile>> web_files_;
};

/// The MIME type of a file by its name ("femur_r.stl" -> model/stl).
std::string content_type_of(const std::string& name);
/// Whether a body of that type is worth gzip (text, JSON, JavaScript, SVG).
bool is_compressible_type(const std::string& content_type);

}  // namespace vakhum::server
