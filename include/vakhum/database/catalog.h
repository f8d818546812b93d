#pragma once
// The catalog of a VAKHUM repository tree (guide chapter I): one
// CatalogEntry per data file (archive members included), the files seen by
// the last index run (what makes re-indexing incremental), and a full-text
// index over the entries' paths and facts for the website's search.
//
// One interface, two backends, chosen by the catalog's location
// (open_catalog):
// - a file path: SQLite, the embedded default, by default
//   ROOT/.vakhum/catalog.sqlite, with FTS5 (src/database/sqlite_catalog.cpp);
// - a PostgreSQL connection URL (postgresql://...) or libpq key=value string
//   ("host=... dbname=..."): the catalog that several `vakhum serve`
//   processes share (src/database/postgres_catalog.cpp, docs/deployment.md).
// Both hold the same tables and columns (docs/database-layout.md), versioned
// by catalog_schema_version: an older catalog is migrated forward when it is
// opened for writing; a newer one is refused.
//
// Concurrency: the const members of an open catalog may be called from
// several threads at once (each call takes a connection of its own from a
// small pool). apply() writes one transaction: readers, in this process or
// another, see the catalog before it or after it, never between.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vakhum/database/catalog_entry.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

inline constexpr int catalog_schema_version = 1;

/// The default catalog of a tree: ROOT/.vakhum/catalog.sqlite.
std::filesystem::path default_catalog_path(const std::filesystem::path& root);

/// Which entries to list; an unset field does not filter. Values are
/// normalised as names are (normalised_filter): "subj006" is subject006,
/// "r" is right, "femur_r" is the right femur (bone and side).
struct EntryFilter {
  std::optional<std::string> section, subject, registered_to, kind, format, bone, side, resolution, task, simulation;
  std::optional<int> level, dataset, sequence;
  std::optional<bool> smoothed;
  /// Full-text query over paths and facts, in SQLite FTS5's syntax: "jump",
  /// "femu*", "femur right" (AND), "femur OR tibia", "\"femur r\"" (a
  /// phrase). The PostgreSQL catalog takes the same words, prefixes, AND, OR,
  /// NOT, phrases and parentheses (text_search.h, docs/deployment.md).
  std::string text;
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

/// The catalog's server cannot be reached: PostgreSQL down or refusing the
/// connection, or a lost connection not re-established. An InputError (the
/// CLI exits 4); the website answers 503, so that a load balancer asks
/// another replica.
class CatalogUnavailable : public InputError {
 public:
  using InputError::InputError;
};

/// An open catalog, of either backend. Errors are InputError naming the
/// catalog (location()).
class Catalog {
 public:
  virtual ~Catalog() = default;
  Catalog(const Catalog&) = delete;
  Catalog& operator=(const Catalog&) = delete;

  /// The catalog as messages name it: the file, or the PostgreSQL URL or
  /// connection string with its password hidden.
  virtual const std::string& location() const = 0;
  /// The catalog's file (SQLite), which the index does not read as part of
  /// the tree; empty for a catalog on a server (PostgreSQL).
  virtual std::filesystem::path file() const = 0;

  /// The entries that pass `filter`, by path.
  virtual std::vector<CatalogEntry> entries(const EntryFilter& filter = {}) const = 0;
  virtual std::optional<CatalogEntry> entry(const std::string& path) const = 0;
  virtual std::optional<CatalogEntry> entry(std::int64_t id) const = 0;
  /// The subjects with their entry counts.
  virtual std::map<std::string, std::size_t> subjects() const = 0;

  /// The files table of the last run, keyed by relative path.
  virtual std::map<std::string, FileStamp> file_stamps() const = 0;
  /// The members of one archive with their path, size, time and CRC only
  /// (what the index compares with), keyed by path.
  virtual std::map<std::string, CatalogEntry> member_stamps(const std::string& archive) const = 0;

  /// Entry counts per section and kind, with how many have a problem.
  struct KindCount {
    std::string section;  ///< empty for entries outside any section
    std::string kind;
    std::size_t entries = 0;
    std::size_t problems = 0;
  };
  virtual std::vector<KindCount> kind_counts() const = 0;
  /// "PATH: problem" of every entry that has one, by path.
  virtual std::vector<std::string> problems() const = 0;

  /// One index run's changes, in one transaction: either all of them are in
  /// the catalog afterwards, or none (an interrupted run leaves the previous
  /// catalog intact). `keep_archives`' entries and `keep_paths` stay; every
  /// other entry not in `changed` is removed; `changed` entries are inserted
  /// or replaced (an existing path keeps its id). Two runs writing one
  /// catalog at once are serialised: the later one's changes win whole.
  struct Update {
    std::vector<CatalogEntry> changed;
    std::vector<std::string> keep_paths;
    std::vector<std::string> keep_archives;
    std::map<std::string, FileStamp> files;
    std::string root;  ///< recorded in the meta table
  };
  /// Returns how many entries were removed. Throws InputError on a catalog
  /// opened read-only.
  virtual std::size_t apply(const Update& update) = 0;

 protected:
  Catalog() = default;
};

/// True if `location` names a PostgreSQL catalog: a URL postgresql://... or
/// postgres://..., or a libpq key=value connection string whose first key
/// is one of libpq's (host=, hostaddr=, port=, dbname=, user=, service=...).
/// Anything else is a file path.
bool is_postgres_location(const std::string& location);

/// Opens the catalog at `location` (a file path, or a PostgreSQL location as
/// is_postgres_location says): read_only, or read-write, creating or
/// migrating its schema (and, for a file, its folder).
std::unique_ptr<Catalog> open_catalog(const std::string& location, bool read_only);

}  // namespace vakhum
