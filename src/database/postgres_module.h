#pragma once
// The PostgreSQL catalog, which needs libpqxx, as the module
// vakhum_postgres.so holds it (internal; io/loadable_module.h): open_catalog
// (catalog.cpp) calls it through this table, postgres_catalog.cpp fills it.

#include "../io/loadable_module.h"
#include "catalog_rows.h"

namespace vakhum::catalog_rows {

struct PostgresModule {
  ModuleStamp stamp;
  std::unique_ptr<Catalog> (*open_postgres_catalog)(const std::string& location, bool read_only);
};

inline constexpr const char* postgres_module_file = "vakhum_postgres.so";
inline constexpr const char* postgres_module_entry = "vakhum_postgres_module";

}  // namespace vakhum::catalog_rows
