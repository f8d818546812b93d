// The SQLite catalog of a repository tree (see catalog.h).
#include "vakhum/database/catalog.h"

#include <sqlite3.h>

#include <chrono>
#include <stdexcept>

#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/bone_names.h"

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
  template <typename T>
  void bind(int i, const std::optional<T>& value) {
    if (!value) return bind_null(i);
    if constexpr (std::is_same_v<T, std::string>) {
      bind(i, *value);
    } else {
      bind(i, static_cast<std::int64_t>(*value));
    }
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

nlohmann::json facts_json(const NameFacts& f) {
  nlohmann::json out = nlohmann::json::object();
  const auto put = [&](const char* key, const auto& value) {
    if (value) out[key] = *value;
  };
  put("section", f.section), put("subject", f.subject), put("registered_to", f.registered_to);
  put("task", f.task), put("direction", f.direction), put("trial", f.trial), put("bone", f.bone);
  put("table2_bone", f.table2_bone), put("side", f.side), put("resolution", f.resolution), put("level", f.level);
  put("dataset", f.dataset), put("sequence", f.sequence), put("smoothed", f.smoothed);
  put("simulation", f.simulation), put("role", f.role), put("document", f.document);
  if (!f.unknown_words.empty()) out["unknown_words"] = f.unknown_words;
  return out;
}

NameFacts facts_from_json(const nlohmann::json& in) {
  NameFacts f;
  const auto get = [&](const char* key, auto& value) {
    if (in.contains(key)) value = in[key].get<typename std::decay_t<decltype(value)>::value_type>();
  };
  get("section", f.section), get("subject", f.subject), get("registered_to", f.registered_to);
  get("task", f.task), get("direction", f.direction), get("trial", f.trial), get("bone", f.bone);
  get("table2_bone", f.table2_bone), get("side", f.side), get("resolution", f.resolution), get("level", f.level);
  get("dataset", f.dataset), get("sequence", f.sequence), get("smoothed", f.smoothed);
  get("simulation", f.simulation), get("role", f.role), get("document", f.document);
  if (in.contains("unknown_words")) f.unknown_words = in["unknown_words"].get<std::vector<std::string>>();
  return f;
}

// The words the full-text index holds for an entry besides its path.
std::string search_words(const CatalogEntry& e) {
  std::string words = e.kind + " " + e.format;
  const nlohmann::json facts = facts_json(e.facts);
  for (const auto& [key, value] : facts.items()) {
    if (value.is_string()) words += " " + value.get<std::string>();
    if (key == "task" && value == "stair_climbing") words += " stair stairs climbing";
    if (key == "task" && value == "sit_to_stand") words += " sit stand";
  }
  return words;
}

constexpr const char* entry_columns =
    "id, path, archive, kind, format, facts, bytes, sha256, mtime_ns, crc, figures, problem";

CatalogEntry entry_from_row(const Statement& row) {
  CatalogEntry e;
  e.id = row.integer(0);
  e.path = row.text(1);
  e.archive = row.text(2);
  e.kind = row.text(3);
  e.format = row.text(4);
  e.facts = facts_from_json(nlohmann::json::parse(row.text(5)));
  e.bytes = static_cast<std::uint64_t>(row.integer(6));
  e.sha256 = row.text(7);
  e.mtime_ns = row.integer(8);
  e.crc = static_cast<std::uint32_t>(row.integer(9));
  e.figures = nlohmann::json::parse(row.text(10));
  e.problem = row.text(11);
  return e;
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::filesystem::path default_catalog_path(const std::filesystem::path& root) {
  return root / ".vakhum" / "catalog.sqlite";
}

nlohmann::json entry_json(const CatalogEntry& e) {
  nlohmann::json out = {{"id", e.id}, {"path", e.path}, {"archive", nullptr}, {"kind", e.kind}, {"format", nullptr}};
  if (!e.archive.empty()) out["archive"] = e.archive;
  if (!e.format.empty()) out["format"] = e.format;
  for (const char* key : {"section", "subject", "registered_to", "bone", "side", "resolution", "level", "dataset",
                          "sequence", "task", "direction", "trial", "smoothed", "simulation", "role"}) {
    out[key] = nullptr;
  }
  const nlohmann::json facts = facts_json(e.facts);
  for (const auto& [key, value] : facts.items()) out[key] = value;
  out["bytes"] = e.bytes;
  out["sha256"] = e.sha256;
  out["figures"] = e.figures;
  out["problem"] = e.problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(e.problem);
  return out;
}

EntryFilter normalised_filter(EntryFilter filter) {
  const auto fact = [](const std::optional<std::string>& value, auto member, const char* what) {
    if (!value) return value;
    const NameFacts facts = name_facts(*value);
    const auto& found = facts.*member;
    if (!found) throw InputError("--" + std::string(what) + " '" + *value + "' names no " + what);
    return found;
  };
  filter.subject = fact(filter.subject, &NameFacts::subject, "subject");
  filter.registered_to = fact(filter.registered_to, &NameFacts::subject, "subject");
  if (filter.bone) {
    const auto bone = find_bone(*filter.bone);
    if (!bone) throw InputError("--bone '" + *filter.bone + "' names no bone (" + accepted_bone_names() + ")");
    filter.bone = bone->bone;
  }
  if (filter.side) {
    const std::string side = lowercase(*filter.side);
    if (side == "r" || side == "right") filter.side = "right";
    else if (side == "l" || side == "left") filter.side = "left";
    else throw InputError("--side '" + *filter.side + "': expected right, left, r or l");
  }
  if (filter.task) {
    const NameFacts facts = name_facts(*filter.task, "pgd");
    if (facts.task) filter.task = facts.task;
  }
  for (std::optional<std::string>* word : {&filter.section, &filter.kind, &filter.format, &filter.resolution,
                                           &filter.simulation}) {
    if (*word) **word = lowercase(**word);
  }
  return filter;
}

Catalog::Catalog(const std::filesystem::path& path, bool read_only) : path_(path) {
  const std::string name = path.string();
  if (!read_only) {
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
  }
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(name + ": cannot open the catalog: " + why);
  }
  sqlite3_busy_timeout(db_, 5000);
  int version = 0;
  {
    Statement query(db_, "PRAGMA user_version", name);
    if (query.step()) version = static_cast<int>(query.integer(0));
  }
  if (version > catalog_schema_version) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(name + ": catalog schema version " + std::to_string(version) + " is newer than this vakhum's (" +
                     std::to_string(catalog_schema_version) + ")");
  }
  if (version < catalog_schema_version) {
    if (read_only) {
      sqlite3_close(db_);
      db_ = nullptr;
      throw InputError(name + ": " + (version == 0 ? "not a vakhum catalog (run `vakhum db index` first)"
                                                   : "catalog schema version " + std::to_string(version) +
                                                         " is older: run `vakhum db index` to migrate it"));
    }
    char* error = nullptr;
    std::string sql = "BEGIN IMMEDIATE;";
    for (int v = version; v < catalog_schema_version; ++v) sql += migrations[v];
    sql += "PRAGMA user_version = " + std::to_string(catalog_schema_version) + "; COMMIT;";
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string why = error ? error : "unknown error";
      sqlite3_free(error);
      sqlite3_close(db_);
      db_ = nullptr;
      throw InputError(name + ": cannot create or migrate the catalog: " + why);
    }
  }
}

Catalog::~Catalog() { sqlite3_close(db_); }

std::vector<CatalogEntry> Catalog::entries(const EntryFilter& filter) const {
  std::string sql = std::string("SELECT ") + entry_columns + " FROM entries WHERE 1";
  std::vector<std::pair<std::string, std::optional<std::string>>> texts;
  std::vector<std::pair<std::string, std::optional<std::int64_t>>> numbers;
  texts = {{"section", filter.section}, {"subject", filter.subject}, {"registered_to", filter.registered_to},
           {"kind", filter.kind},       {"format", filter.format},   {"bone", filter.bone},
           {"side", filter.side},       {"resolution", filter.resolution}, {"task", filter.task},
           {"simulation", filter.simulation}};
  const auto number = [](const auto& value) {
    return value ? std::optional<std::int64_t>(static_cast<std::int64_t>(*value)) : std::nullopt;
  };
  numbers = {{"level", number(filter.level)},
             {"dataset", number(filter.dataset)},
             {"sequence", number(filter.sequence)},
             {"smoothed", number(filter.smoothed)}};
  for (const auto& [column, value] : texts) {
    if (value) sql += " AND " + column + " = ?";
  }
  for (const auto& [column, value] : numbers) {
    if (value) sql += " AND " + column + " = ?";
  }
  if (!filter.text.empty()) sql += " AND id IN (SELECT rowid FROM entries_text WHERE entries_text MATCH ?)";
  sql += " ORDER BY path";
  Statement query(db_, sql.c_str(), path_.string());
  int i = 1;
  for (const auto& [column, value] : texts) {
    if (value) query.bind(i++, *value);
  }
  for (const auto& [column, value] : numbers) {
    if (value) query.bind(i++, *value);
  }
  if (!filter.text.empty()) query.bind(i++, filter.text);
  std::vector<CatalogEntry> out;
  while (query.step()) out.push_back(entry_from_row(query));
  return out;
}

std::optional<CatalogEntry> Catalog::entry(const std::string& path) const {
  Statement query(db_, (std::string("SELECT ") + entry_columns + " FROM entries WHERE path = ?").c_str(),
                  path_.string());
  query.bind(1, path);
  if (!query.step()) return std::nullopt;
  return entry_from_row(query);
}

std::optional<CatalogEntry> Catalog::entry(std::int64_t id) const {
  Statement query(db_, (std::string("SELECT ") + entry_columns + " FROM entries WHERE id = ?").c_str(),
                  path_.string());
  query.bind(1, id);
  if (!query.step()) return std::nullopt;
  return entry_from_row(query);
}

std::map<std::string, std::size_t> Catalog::subjects() const {
  Statement query(db_, "SELECT subject, count(*) FROM entries WHERE subject IS NOT NULL GROUP BY subject",
                  path_.string());
  std::map<std::string, std::size_t> out;
  while (query.step()) out[query.text(0)] = static_cast<std::size_t>(query.integer(1));
  return out;
}

std::map<std::string, FileStamp> Catalog::file_stamps() const {
  Statement query(db_, "SELECT path, bytes, mtime_ns FROM files", path_.string());
  std::map<std::string, FileStamp> out;
  while (query.step()) out[query.text(0)] = {static_cast<std::uint64_t>(query.integer(1)), query.integer(2)};
  return out;
}

std::map<std::string, CatalogEntry> Catalog::member_stamps(const std::string& archive) const {
  Statement query(db_, "SELECT path, bytes, mtime_ns, crc FROM entries WHERE archive = ?", path_.string());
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

std::vector<Catalog::KindCount> Catalog::kind_counts() const {
  Statement query(db_,
                  "SELECT coalesce(section, ''), kind, count(*), sum(problem != '') FROM entries "
                  "GROUP BY 1, 2 ORDER BY 1, 2",
                  path_.string());
  std::vector<KindCount> out;
  while (query.step()) {
    out.push_back({query.text(0), query.text(1), static_cast<std::size_t>(query.integer(2)),
                   static_cast<std::size_t>(query.integer(3))});
  }
  return out;
}

std::vector<std::string> Catalog::problems() const {
  Statement query(db_, "SELECT path, problem FROM entries WHERE problem != '' ORDER BY path", path_.string());
  std::vector<std::string> out;
  while (query.step()) out.push_back(query.text(0) + ": " + query.text(1));
  return out;
}

std::size_t Catalog::apply(const Update& update) {
  const std::string name = path_.string();
  const auto exec = [&](const char* sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string why = error ? error : "unknown error";
      sqlite3_free(error);
      throw InputError(name + ": SQLite: " + why);
    }
  };
  exec("BEGIN IMMEDIATE");
  try {
    exec("CREATE TEMP TABLE IF NOT EXISTS keep_path(path TEXT PRIMARY KEY); DELETE FROM keep_path;"
         "CREATE TEMP TABLE IF NOT EXISTS keep_archive(archive TEXT PRIMARY KEY); DELETE FROM keep_archive;");
    {
      Statement keep(db_, "INSERT OR IGNORE INTO keep_path VALUES (?)", name);
      for (const std::string& p : update.keep_paths) keep.bind(1, p), keep.step(), keep.reset();
      for (const CatalogEntry& e : update.changed) keep.bind(1, e.path), keep.step(), keep.reset();
      Statement archive(db_, "INSERT OR IGNORE INTO keep_archive VALUES (?)", name);
      for (const std::string& a : update.keep_archives) archive.bind(1, a), archive.step(), archive.reset();
    }
    exec("DELETE FROM entries_text WHERE rowid IN (SELECT id FROM entries WHERE path NOT IN keep_path AND "
         "coalesce(archive, '') NOT IN keep_archive);"
         "DELETE FROM entries WHERE path NOT IN keep_path AND coalesce(archive, '') NOT IN keep_archive;");
    const auto removed = static_cast<std::size_t>(sqlite3_changes(db_));
    Statement upsert(db_,
                     "INSERT INTO entries(path, archive, section, kind, format, subject, registered_to, bone, side, "
                     "resolution, level, dataset, sequence, task, direction, trial, smoothed, simulation, role, facts, "
                     "bytes, sha256, mtime_ns, crc, figures, problem) VALUES "
                     "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, "
                     "?22, ?23, ?24, ?25, ?26) ON CONFLICT(path) DO UPDATE SET archive = ?2, section = ?3, kind = ?4, "
                     "format = ?5, subject = ?6, registered_to = ?7, bone = ?8, side = ?9, resolution = ?10, "
                     "level = ?11, dataset = ?12, sequence = ?13, task = ?14, direction = ?15, trial = ?16, "
                     "smoothed = ?17, simulation = ?18, role = ?19, facts = ?20, bytes = ?21, sha256 = ?22, "
                     "mtime_ns = ?23, crc = ?24, figures = ?25, problem = ?26 RETURNING id",
                     name);
    Statement unindex(db_, "DELETE FROM entries_text WHERE rowid = ?", name);
    Statement index(db_, "INSERT INTO entries_text(rowid, path, facts) VALUES (?, ?, ?)", name);
    for (const CatalogEntry& e : update.changed) {
      const NameFacts& f = e.facts;
      upsert.bind(1, e.path);
      if (e.archive.empty()) upsert.bind_null(2); else upsert.bind(2, e.archive);
      upsert.bind(3, f.section);
      upsert.bind(4, e.kind);
      if (e.format.empty()) upsert.bind_null(5); else upsert.bind(5, e.format);
      upsert.bind(6, f.subject), upsert.bind(7, f.registered_to), upsert.bind(8, f.bone), upsert.bind(9, f.side);
      upsert.bind(10, f.resolution), upsert.bind(11, f.level), upsert.bind(12, f.dataset);
      upsert.bind(13, f.sequence), upsert.bind(14, f.task), upsert.bind(15, f.direction), upsert.bind(16, f.trial);
      upsert.bind(17, f.smoothed), upsert.bind(18, f.simulation), upsert.bind(19, f.role);
      upsert.bind(20, facts_json(f).dump());
      upsert.bind(21, static_cast<std::int64_t>(e.bytes));
      upsert.bind(22, e.sha256);
      upsert.bind(23, e.mtime_ns);
      upsert.bind(24, static_cast<std::int64_t>(e.crc));
      upsert.bind(25, e.figures.dump());
      upsert.bind(26, e.problem);
      if (!upsert.step()) throw InputError(name + ": SQLite: no id returned for " + e.path);
      const std::int64_t id = upsert.integer(0);
      while (upsert.step()) {
      }
      upsert.reset();
      unindex.bind(1, id), unindex.step(), unindex.reset();
      index.bind(1, id), index.bind(2, e.path), index.bind(3, search_words(e)), index.step(), index.reset();
    }
    exec("DELETE FROM files");
    Statement file(db_, "INSERT INTO files(path, bytes, mtime_ns) VALUES (?, ?, ?)", name);
    for (const auto& [p, stamp] : update.files) {
      file.bind(1, p), file.bind(2, static_cast<std::int64_t>(stamp.bytes)), file.bind(3, stamp.mtime_ns);
      file.step(), file.reset();
    }
    Statement meta(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)", name);
    const auto now = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch()).count();
    meta.bind(1, std::string("root")), meta.bind(2, update.root), meta.step(), meta.reset();
    meta.bind(1, std::string("indexed_at")), meta.bind(2, std::to_string(now)), meta.step(), meta.reset();
    exec("COMMIT");
    return removed;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace vakhum
