#pragma once
// A PostgreSQL database of its own for a test of the PostgreSQL catalog, in
// the cluster that VAKHUM_TEST_POSTGRES names (a URL or libpq connection
// string with the rights to create databases; scripts/test.sh starts a
// throwaway cluster with scripts/postgres_cluster.sh and exports it). The
// database is dropped when the test ends. Without VAKHUM_TEST_POSTGRES a
// test skips, and fails when CI=true (skip.h):
//   if (!test::postgres_available()) VAKHUM_SKIP_OR_FAIL(test::postgres_missing);
//   test::PostgresDatabase db;  // db.location(): the catalog's location

#include <algorithm>
#include <cstdlib>
#include <pqxx/pqxx>
#include <random>
#include <string>

namespace vakhum::test {

inline constexpr const char* postgres_missing =
    "VAKHUM_TEST_POSTGRES is not set (scripts/test.sh starts a PostgreSQL cluster and sets it)";

/// The cluster's location, or empty.
inline std::string postgres_cluster() {
  const char* url = std::getenv("VAKHUM_TEST_POSTGRES");
  return url == nullptr ? std::string() : std::string(url);
}

inline bool postgres_available() { return !postgres_cluster().empty(); }

/// `cluster` with its database replaced by `database`: the URL's path, or a
/// dbname= appended to a key=value string (the last one counts).
inline std::string with_database(const std::string& cluster, const std::string& database) {
  const std::size_t scheme = cluster.find("://");
  if (scheme == std::string::npos) return cluster + " dbname=" + database;
  const std::size_t query = cluster.find('?', scheme + 3);
  const std::size_t path = cluster.find('/', scheme + 3);
  const std::size_t authority_end = std::min(path, query);
  return cluster.substr(0, authority_end) + "/" + database +
         (query == std::string::npos ? std::string() : cluster.substr(query));
}

class PostgresDatabase {
 public:
  PostgresDatabase() {
    std::random_device random;
    name_ = "vakhum_test_" + std::to_string(random()) + "_" + std::to_string(random());
    pqxx::connection admin(postgres_cluster());
    pqxx::nontransaction(admin).exec("CREATE DATABASE " + name_);
    location_ = with_database(postgres_cluster(), name_);
  }
  ~PostgresDatabase() {
    try {
      pqxx::connection admin(postgres_cluster());
      pqxx::nontransaction(admin).exec("DROP DATABASE IF EXISTS " + name_ + " WITH (FORCE)");
    } catch (const std::exception&) {
      // the cluster is gone already: nothing left to drop
    }
  }
  PostgresDatabase(const PostgresDatabase&) = delete;
  PostgresDatabase& operator=(const PostgresDatabase&) = delete;

  /// The database's location, as open_catalog and --catalog take it.
  const std::string& location() const { return location_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_, location_;
};

}  // namespace vakhum::test
