#pragma once
// The SQLite schema, as an ordered list of migration steps (migration.hpp). The schema version
// lives in the database header (PRAGMA user_version,
// https://sqlite.org/pragma.html#pragma_user_version), so it is written in the same transaction
// as the step it records: a crash mid-step leaves the previous version and the previous schema.
#include <span>
#include <string_view>

#include "migration.hpp"
#include "sqlite_handle.hpp"

namespace argus::store::detail {

std::span<const Migration> sqlite_migrations();

// Brings `db` up to the last step of `steps`, one transaction per step. Throws StoreError when
// a step fails (that step is rolled back; earlier ones stay) or when the database is newer than
// `steps` knows (written by a later Argus: refuse rather than corrupt it). Returns the version.
int migrate(Database& db, std::span<const Migration> steps);

// PRAGMA user_version of `db`.
int read_schema_version(Database& db);

}  // namespace argus::store::detail
