// The SQLite catalog of a repository tree, the embedded default (see
// catalog.h): one file, its schema version in `PRAGMA user_version`, the
// full-text index an FTS5 table. Each thread's call takes a connection of
// its own from the pool (SQLite connections are opened NOMUTEX).
#include <sqlite3.h>

#include <chrono>

#include "catalog_rows.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Schema version 1 (docs/database-layout.md, "The catalog").
constexpr const char* schema_v1 = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE files(path TEXT PRIMARY KEY, bytes INTEGER NOT NULL, mtime_ns INTEGER NOT NULL);
CREATE TABLE entries(
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL UNIQUE,
  archive TEXT,
  section TEXT, kind TEXT NOT NULL, format TEXT,
  subject TEXT, registered_to TEXT, bone TEXT, side TEXT, resolution TEXT, level INTEGER,
  dataset INTEGER, sequence INTEGER, task TEXT, direction TEXT, trial INTEGER, smoothed INTEGER,
  simulation TEXT, role TEXT,
  facts TEXT NOT NULL,
  bytes INTEGER NOT NULL, sha256 TEXT NOT NULL, mtime_ns INTEGER NOT NULL, crc INTEGER NOT NULL,
  figures TEXT NOT NULL, problem TEXT NOT NULL);
CREATE INDEX entries_by_subject ON entries(subject, kind);
CREATE INDEX entries_by_kind ON entries(kind);
CREATE INDEX entries_by_archive ON entries(archive);
CREATE VIRTUAL TABLE entries_text USING fts5(path, facts);
)sql";

// The migrations: migrations[v] takes a catalog from version v to v + 1.
constexpr const char* migrations[] = {schema_v1};
static_assert(std::size(migrations) == catalog_schema_version);

class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& catalog) : db_(db), catalog_(catalog) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& text) {
    check(sqlite3_bind_text(statement_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
  }
  void bind(int i, std::int64_t value) { check(sqlite3_bind_int64(statement_, i, value)); }
  void bind_null(int i) { check(sqlite3_bind_null(statement_, i)); }
  void bind(int i, const catalog_rows::Value& value) {
    if (const auto* text = std::get_if<std::string>(&value)) return bind(i, *text);
    if (const auto* number = std::get_if<std::int64_t>(&value)) return bind(i, *number);
    bind_null(i);
  }
  /// true while there is a row.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail("step");
    return false;
  }
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(statement_, column);
    return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p));
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
  }
  [[noreturn]] void fail(const char* what) {
    throw InputError(catalog_ + ": SQLite " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  std::string catalog_;
  sqlite3_stmt* statement_ = nullptr;
};


// One connection; closed with it.
struct Connection {
  sqlite3* db = nullptr;
  Connection() = default;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection() { sqlite3_close(db); }
};

std::unique_ptr<Connection> connect(const std::string& name, bool read_only) {
  auto connection = std::make_unique<Connection>();
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(name.c_str(), &connection->db, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = connection->db ? sqlite3_errmsg(connection->db) : "out of memory";
    throw InputError(name + ": cannot open the catalog: " + why);
  }
  sqlite3_busy_timeout(connection->db, 5000);
  return connection;
}

void exec(sqlite3* db, const std::string& name, const std::string& sql, const char* what = "SQLite") {
  char* error = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw InputError(name + ": " + what + ": " + why);
  }
}

// The schema version check, and the migration of a catalog opened for writing.
void check_schema(sqlite3* db, const std::string& name, bool read_only) {
  int version = 0;
  {
    Statement query(db, "PRAGMA user_version", name);
    if (query.step()) version = static_cast<int>(query.integer(0));
  }
  if (version > catalog_schema_version) {
    throw InputError(name + ": catalog schema version " + std::to_string(version) + " is newer than this vakhum's (" +
                     std::to_string(catalog_schema_version) + ")");
  }
  if (version == catalog_schema_version) return;
  if (read_only) {
    throw InputError(name + ": " + (version == 0 ? "not a vakhum catalog (run `vakhum db index` first)"
                                                 : "catalog schema version " + std::to_string(version) +
                                                       " is older: run `vakhum db index` to migrate it"));
  }
  std::string sql = "BEGIN IMMEDIATE;";
  for (int v = version; v < catalog_schema_version; ++v) sql += migrations[v];
  sql += "PRAGMA user_version = " + std::to_string(catalog_schema_version) + "; COMMIT;";
  exec(db, name, sql, "cannot create or migrate the catalog");
}

// The upsert of one entry: every written column, keeping the id of an existing path.
std::string upsert_sql() {
  const auto& columns = catalog_rows::written_columns();
  std::string names, values, updates;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    names += (i ? ", " : "") + std::string(columns[i].name);
    values += (i ? ", ?" : "?") + n;
    if (i > 0) updates += (i > 1 ? ", " : "") + std::string(columns[i].name) + " = ?" + n;
  }
  return "INSERT INTO entries(" + names + ") VALUES (" + values + ") ON CONFLICT(path) DO UPDATE SET " + updates +
         " RETURNING id";
}

class SqliteCatalog final : public Catalog {
 public:
  SqliteCatalog(const std::filesystem::path& file, bool read_only)
      : file_(file), name_(file.string()), read_only_(read_only),
        pool_([this] { return connect(name_, read_only_); }) {
    if (!read_only) {
      std::error_code error;
      std::filesystem::create_directories(file.parent_path(), error);
    }
    const auto lease = pool_.acquire();
    check_schema(lease->db, name_, read_only);
  }

  const std::string& location() const override { return name_; }
  std::filesystem::path file() const override { return file_; }

  std::vector<CatalogEntry> entries(const EntryFilter& filter) const override {
    std::string sql = std::string("SELECT ") + catalog_rows::entry_columns + " FROM entries WHERE 1";
    const std::vector<catalog_rows::Condition> conditions = catalog_rows::filter_conditions(filter);
    for (const auto& c : conditions) sql += std::string(" AND ") + c.column + " = ?";
    if (!filter.text.empty()) sql += " AND id IN (SELECT rowid FROM entries_text WHERE entries_text MATCH ?)";
    sql += " ORDER BY path";
    const auto lease = pool_.acquire();
    Statement query(lease->db, sql.c_str(), name_);
    int i = 1;
    for (const auto& c : conditions) query.bind(i++, c.value);
    if (!filter.text.empty()) query.bind(i++, filter.text);
    std::vector<CatalogEntry> out;
    while (query.step()) out.push_back(catalog_rows::entry_from_row(query));
    return out;
  }

  std::optional<CatalogEntry> entry(const std::string& path) const override { return one_entry("path = ?", path); }
  std::optional<CatalogEntry> entry(std::int64_t id) const override { return one_entry("id = ?", id); }

  std::map<std::string, std::size_t> subjects() const override {
    const auto lease = pool_.acquire();
    Statement query(lease->db, "SELECT subject, count(*) FROM entries WHERE subject IS NOT NULL GROUP BY subject",
                    name_);
    std::map<std::string, std::size_t> out;
    while (query.step()) out[query.text(0)] = static_cast<std::size_t>(query.integer(1));
    return out;
  }

  std::map<std::string, FileStamp> file_stamps() const override {
    const auto lease = pool_.acquire();
    Statement query(lease->db, "SELECT path, bytes, mtime_ns FROM files", name_);
    std::map<std::string, FileStamp> out;
    while (query.step()) out[query.text(0)] = {static_cast<std::uint64_t>(query.integer(1)), query.integer(2)};
    return out;
  }

  std::map<std::string, CatalogEntry> member_stamps(const std::string& archive) const override {
    const auto lease = pool_.acquire();
    Statement query(lease->db, "SELECT path, bytes, mtime_ns, crc FROM entries WHERE archive = ?", name_);
    query.bind(1, archive);
    std::map<std::string, CatalogEntry> out;
    while (query.step()) {
      CatalogEntry e;
      e.path = query.text(0);
      e.archive = archive;
      e.bytes = static_cast<std::uint64_t>(query.integer(1));
      e.mtime_ns = query.integer(2);
      e.crc = static_cast<std::uint32_t>(query.integer(3));
      out.emplace(e.path, std::move(e));
    }
    return out;
  }

  std::vector<KindCount> kind_counts() const override {
    const auto lease = pool_.acquire();
    Statement query(lease->db,
                    "SELECT coalesce(section, ''), kind, count(*), sum(problem != '') FROM entries "
                    "GROUP BY 1, 2 ORDER BY 1, 2",
                    name_);
    std::vector<KindCount> out;
    while (query.step()) {
      out.push_back({query.text(0), query.text(1), static_cast<std::size_t>(query.integer(2)),
                     static_cast<std::size_t>(query.integer(3))});
    }
    return out;
  }

  std::vector<std::string> problems() const override {
    const auto lease = pool_.acquire();
    Statement query(lease->db, "SELECT path, problem FROM entries WHERE problem != '' ORDER BY path", name_);
    std::vector<std::string> out;
    while (query.step()) out.push_back(query.text(0) + ": " + query.text(1));
    return out;
  }

  std::size_t apply(const Update& update) override {
    if (read_only_) throw InputError(name_ + ": the catalog was opened read-only");
    const auto lease = pool_.acquire();
    sqlite3* db = lease->db;
    exec(db, name_, "BEGIN IMMEDIATE");
    try {
      exec(db, name_,
           "CREATE TEMP TABLE IF NOT EXISTS keep_path(path TEXT PRIMARY KEY); DELETE FROM keep_path;"
           "CREATE TEMP TABLE IF NOT EXISTS keep_archive(archive TEXT PRIMARY KEY); DELETE FROM keep_archive;");
      {
        Statement keep(db, "INSERT OR IGNORE INTO keep_path VALUES (?)", name_);
        for (const std::string& p : update.keep_paths) keep.bind(1, p), keep.step(), keep.reset();
        for (const CatalogEntry& e : update.changed) keep.bind(1, e.path), keep.step(), keep.reset();
        Statement archive(db, "INSERT OR IGNORE INTO keep_archive VALUES (?)", name_);
        for (const std::string& a : update.keep_archives) archive.bind(1, a), archive.step(), archive.reset();
      }
      exec(db, name_,
           "DELETE FROM entries_text WHERE rowid IN (SELECT id FROM entries WHERE path NOT IN keep_path AND "
           "coalesce(archive, '') NOT IN keep_archive);"
           "DELETE FROM entries WHERE path NOT IN keep_path AND coalesce(archive, '') NOT IN keep_archive;");
      const auto removed = static_cast<std::size_t>(sqlite3_changes(db));
      Statement upsert(db, upsert_sql().c_str(), name_);
      Statement unindex(db, "DELETE FROM entries_text WHERE rowid = ?", name_);
      Statement index(db, "INSERT INTO entries_text(rowid, path, facts) VALUES (?, ?, ?)", name_);
      for (const CatalogEntry& e : update.changed) {
        const std::vector<catalog_rows::Value> values = catalog_rows::entry_values(e);
        for (std::size_t i = 0; i < values.size(); ++i) upsert.bind(static_cast<int>(i + 1), values[i]);
        if (!upsert.step()) throw InputError(name_ + ": SQLite: no id returned for " + e.path);
        const std::int64_t id = upsert.integer(0);
        while (upsert.step()) {
        }
        upsert.reset();
        unindex.bind(1, id), unindex.step(), unindex.reset();
        index.bind(1, id), index.bind(2, e.path), index.bind(3, catalog_rows::search_words(e)), index.step();
        index.reset();
      }
      exec(db, name_, "DELETE FROM files");
      Statement file(db, "INSERT INTO files(path, bytes, mtime_ns) VALUES (?, ?, ?)", name_);
      for (const auto& [p, stamp] : update.files) {
        file.bind(1, p), file.bind(2, static_cast<std::int64_t>(stamp.bytes)), file.bind(3, stamp.mtime_ns);
        file.step(), file.reset();
      }
      Statement meta(db, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)", name_);
      const auto now = std::chrono::duration_cast<std::chrono::seconds>(
                           std::chrono::system_clock::now().time_since_epoch()).count();
      meta.bind(1, std::string("root")), meta.bind(2, update.root), meta.step(), meta.reset();
      meta.bind(1, std::string("indexed_at")), meta.bind(2, std::to_string(now)), meta.step(), meta.reset();
      exec(db, name_, "COMMIT");
      return removed;
    } catch (...) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }

 private:
  template <typename T>
  std::optional<CatalogEntry> one_entry(const char* condition, const T& value) const {
    const auto lease = pool_.acquire();
    const std::string sql = std::string("SELECT ") + catalog_rows::entry_columns + " FROM entries WHERE " + condition;
    Statement query(lease->db, sql.c_str(), name_);
    query.bind(1, value);
    if (!query.step()) return std::nullopt;
    return catalog_rows::entry_from_row(query);
  }

  std::filesystem::path file_;
  std::string name_;
  bool read_only_;
  mutable catalog_rows::ConnectionPool<Connection> pool_;
};

}  // namespace

namespace catalog_rows {

std::unique_ptr<Catalog> open_sqlite_catalog(const std::filesystem::path& file, bool read_only) {
  return std::make_unique<SqliteCatalog>(file, read_only);
}

}  // namespace catalog_rows
}  // namespace vakhum
