#pragma once
// The SQLite schema, as an ordered list of migration steps. The schema version lives in the
// database header (PRAGMA user_version, https://sqlite.org/pragma.html#pragma_user_version), so
// it is written in the same transaction as the step it records: a crash mid-step leaves the
// previous version and the previous schema, never a mix.
//
// To change the schema, APPEND a step (never edit a released one): the next version number, a
// sentence saying what it does, and the SQL. Existing databases then migrate on their next open.
#include <span>
#include <string_view>

#include "sqlite_handle.hpp"

namespace argus::store::detail {

struct Migration {
  int version;                   // 1, 2, 3... in order, no gaps
  std::string_view description;  // for the error message when a step fails
  std::string_view sql;          // one or more statements
};

std::span<const Migration> sqlite_migrations();

// Brings `db` up to the last step of `steps`, one transaction per step. Throws StoreError when
// a step fails (that step is rolled back; earlier ones stay) or when the database is newer than
// `steps` knows (written by a later Argus: refuse rather than corrupt it). Returns the version.
int migrate(Database& db, std::span<const Migration> steps);

// PRAGMA user_version of `db`.
int read_schema_version(Database& db);

}  // namespace argus::store::detail
