#pragma once
// The catalog of a VAKHUM repository tree (guide chapter I): an SQLite file,
// by default ROOT/.vakhum/catalog.sqlite, holding one CatalogEntry per data
// file (archive members included), the files seen by the last index run
// (what makes re-indexing incremental), and a full-text index (FTS5) over the
// entries' paths and facts for the website's search.
//
// The schema is versioned by `PRAGMA user_version` (catalog_schema_version)
// and migrated forward when an older catalog is opened for writing; a newer
// catalog is refused. Tables and columns are in docs/database-layout.md.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vakhum/database/catalog_entry.h"

struct sqlite3;

namespace vakhum {

inline constexpr int catalog_schema_version = 1;

/// The default catalog of a tree: ROOT/.vakhum/catalog.sqlite.
std::filesystem::path default_catalog_path(const std::filesystem::path& root);

/// Which entries to list; an unset field does not filter. Values are
/// normalised as names are (normalised_filter): "subj006" is subject006,
/// "r" is right, "femur_r" is the femur.
struct EntryFilter {
  std::optional<std::string> section, subject, registered_to, kind, format, bone, side, resolution, task, simulation;
  std::optional<int> level, dataset, sequence;
  std::optional<bool> smoothed;
  std::string text;  ///< full-text query (SQLite FTS5 syntax) over paths and facts: "jump"
};

/// The filter with its values in the catalog's spellings; throws
/// InputError (io/parse_error.h) for a value that names nothing ("--side up").
EntryFilter normalised_filter(EntryFilter filter);

/// What the last index run saw of a file on the file system (an archive, or
/// a loose file): its entries are not read again while these are unchanged.
struct FileStamp {
  std::uint64_t bytes = 0;
  std::int64_t mtime_ns = 0;
};

/// An open catalog. Errors are InputError naming the catalog file.
class Catalog {
 public:
  /// Opens (read_only) or opens and creates/migrates (read-write) `path`.
  Catalog(const std::filesystem::path& path, bool read_only);
  ~Catalog();
  Catalog(const Catalog&) = delete;
  Catalog& operator=(const Catalog&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// The entries that pass `filter`, by path.
  std::vector<CatalogEntry> entries(const EntryFilter& filter = {}) const;
  std::optional<CatalogEntry> entry(const std::string& path) const;
  std::optional<CatalogEntry> entry(std::int64_t id) const;
  /// The subjects with their entry counts.
  std::map<std::string, std::size_t> subjects() const;

  /// The files table of the last run, keyed by relative path.
  std::map<std::string, FileStamp> file_stamps() const;
  /// The members of one archive with their path, size, time and CRC only
  /// (what the index compares with), keyed by path.
  std::map<std::string, CatalogEntry> member_stamps(const std::string& archive) const;

  /// Entry counts per section and kind, with how many have a problem.
  struct KindCount {
    std::string section;  ///< empty for entries outside any section
    std::string kind;
    std::size_t entries = 0;
    std::size_t problems = 0;
  };
  std::vector<KindCount> kind_counts() const;
  /// "PATH: problem" of every entry that has one, by path.
  std::vector<std::string> problems() const;

  /// One index run's changes, in one transaction: either all of them are in
  /// the catalog afterwards, or none (an interrupted run leaves the previous
  /// catalog intact). `keep_archives`' entries and `keep_paths` stay; every
  /// other entry not in `changed` is removed; `changed` entries are inserted
  /// or replaced (an existing path keeps its id).
  struct Update {
    std::vector<CatalogEntry> changed;
    std::vector<std::string> keep_paths;
    std::vector<std::string> keep_archives;
    std::map<std::string, FileStamp> files;
    std::string root;  ///< recorded in the meta table
  };
  /// Returns how many entries were removed.
  std::size_t apply(const Update& update);

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace vakhum
