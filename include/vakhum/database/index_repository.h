#pragma once
// Indexing and checking a VAKHUM repository tree (guide chapter I): every
// file under ROOT, and every member of every .zip archive, becomes one
// catalog entry (catalog.h) with its kind, format and figures from its
// content (entry_content.h) and its facts from its name (name_facts.h).
//
// Indexing is incremental: an archive or loose file whose size and
// modification time are those of the last run is not opened again, and in a
// changed archive only the members whose size, time or CRC changed are read.
// Files are read on all cores; the catalog is written in one transaction at
// the end, so an interrupted run leaves the previous catalog as it was. A
// file that cannot be read does not stop the run: its entry records why.
// The catalog's folder (ROOT/.vakhum, or that of a catalog file given
// inside the tree) and hidden files are not indexed.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vakhum/database/catalog.h"

namespace vakhum {

using Progress = std::function<void(std::size_t done, std::size_t total)>;

struct IndexOptions {
  /// The catalog's location (open_catalog: a file, or a PostgreSQL URL or
  /// connection string); empty: default_catalog_path(root).
  std::string catalog;
  std::size_t threads = 0;        ///< 0: all cores
  Progress progress;              ///< called while files are read
};

struct SectionSummary {
  std::size_t entries = 0;
  std::map<std::string, std::size_t> kinds;  ///< entries per kind
  std::size_t problems = 0;
};

struct IndexSummary {
  std::string catalog;  ///< the catalog as messages name it (Catalog::location(), no password)
  std::map<std::string, SectionSummary> sections;  ///< by section ("" for entries outside any section)
  std::size_t entries = 0;    ///< in the catalog afterwards
  std::size_t read = 0;       ///< entries read in this run (new or changed)
  std::size_t unchanged = 0;  ///< entries kept without reading
  std::size_t removed = 0;    ///< entries gone since the last run
  std::vector<std::string> problems;  ///< "PATH: why", every entry's problem
};

/// Builds or updates the catalog of `root`. Throws InputError if `root` is
/// not a folder or the catalog cannot be written.
IndexSummary index_repository(const std::filesystem::path& root, const IndexOptions& options = {});

/// A problem of `vakhum db check`.
struct CheckProblem {
  std::string path;
  std::string what;  ///< "unreadable: ...", "changed since the index ...", "name not understood: ..."
};

/// Re-reads every entry of the catalog completely and checks its size and
/// sha256; lists the entries that cannot be read, that changed or vanished
/// since the index, the files that are not in the catalog, and the problems
/// the index recorded (unreadable content, names not understood).
std::vector<CheckProblem> check_repository(const std::filesystem::path& root, const IndexOptions& options = {});

/// The problem of an entry whose name the grammar does not understand, or
/// empty: a data file (not in the DOC section, not "other") must name its
/// subject somewhere in its path.
std::string name_problem(const CatalogEntry& entry);

}  // namespace vakhum
