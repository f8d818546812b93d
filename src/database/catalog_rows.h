#pragma once
// What the two catalog backends share (internal; catalog.h): the entries
// table's columns as rows hold them, the facts as JSON, the words the
// full-text index holds, the filters as column conditions, a small pool of
// connections, and the backends' factories that open_catalog calls.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "vakhum/database/catalog.h"

namespace vakhum::catalog_rows {

/// The SQLite catalog at `file` (sqlite_catalog.cpp).
std::unique_ptr<Catalog> open_sqlite_catalog(const std::filesystem::path& file, bool read_only);
/// The PostgreSQL catalog at `location`, a URL or key=value string
/// (postgres_catalog.cpp, in the module vakhum_postgres.so: postgres_module.h).
std::unique_ptr<Catalog> open_postgres_catalog(const std::string& location, bool read_only);

nlohmann::json facts_json(const NameFacts& facts);
NameFacts facts_from_json(const nlohmann::json& facts);

/// The words the full-text index holds for an entry besides its path: its
/// kind, format and the string facts, with the tasks' common words.
std::string search_words(const CatalogEntry& entry);

/// The columns entry_from_row reads, in that order.
inline constexpr const char* entry_columns =
    "id, path, archive, kind, format, facts, bytes, sha256, mtime_ns, crc, figures, problem";

/// An entry from a row of entry_columns; Row has text(i) (empty for NULL)
/// and integer(i).
template <typename Row>
CatalogEntry entry_from_row(const Row& row) {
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

/// A column value: NULL, an integer or a text.
using Value = std::variant<std::monostate, std::int64_t, std::string>;

/// One column of the entries table that an index run writes.
struct Column {
  const char* name;
  bool integer;  ///< INTEGER (bigint) rather than TEXT
};
/// Every column an index run writes (all but id), in the order of entry_values.
const std::vector<Column>& written_columns();
/// An entry's values of written_columns().
std::vector<Value> entry_values(const CatalogEntry& entry);

/// A filter's column conditions (column = value), in a fixed order; the
/// full-text query is not among them.
struct Condition {
  const char* column;
  Value value;
};
std::vector<Condition> filter_conditions(const EntryFilter& filter);

/// Connections for the threads of one process: acquire() lends an idle
/// one, or opens one more; the lease gives it back when it ends, unless
/// discard() was called (a broken connection).
template <typename Connection>
class ConnectionPool {
 public:
  using Open = std::function<std::unique_ptr<Connection>()>;
  explicit ConnectionPool(Open open) : open_(std::move(open)) {}

  class Lease {
   public:
    Lease(ConnectionPool& pool, std::unique_ptr<Connection> connection, bool reused)
        : pool_(pool), connection_(std::move(connection)), reused_(reused) {}
    ~Lease() {
      if (connection_) pool_.give_back(std::move(connection_));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Connection& operator*() const { return *connection_; }
    Connection* operator->() const { return connection_.get(); }
    /// True if the connection had served an earlier lease.
    bool reused() const { return reused_; }
    void discard() { connection_.reset(); }

   private:
    ConnectionPool& pool_;
    std::unique_ptr<Connection> connection_;
    bool reused_;
  };

  Lease acquire() {
    {
      const std::lock_guard lock(mutex_);
      if (!idle_.empty()) {
        std::unique_ptr<Connection> connection = std::move(idle_.back());
        idle_.pop_back();
        return Lease(*this, std::move(connection), true);
      }
    }
    return Lease(*this, open_(), false);
  }

 private:
  void give_back(std::unique_ptr<Connection> connection) {
    const std::lock_guard lock(mutex_);
    idle_.push_back(std::move(connection));
  }
  Open open_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Connection>> idle_;
};

}  // namespace vakhum::catalog_rows
