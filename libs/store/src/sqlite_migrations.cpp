#include "sqlite_migrations.hpp"

#include <array>
#include <string>

namespace argus::store::detail {

namespace {

// Version 1: reports, tracks, events.
//
// The JSON column of each table is the record itself, in the contract format of DESIGN.md (what
// `argus query --format json` prints); the other columns are copies of the fields that queries
// filter and sort on, so that every ReportQuery filter runs in SQL on an index. STRICT tables
// (SQLite >= 3.37) refuse a value of the wrong type instead of silently storing it; the CHECKs
// refuse records that could never be found again (an empty key) or that say nothing.
constexpr std::string_view kSchemaV1 = R"sql(
CREATE TABLE reports (
  report_id              TEXT    NOT NULL PRIMARY KEY CHECK (length(report_id) > 0),
  object_id              TEXT    NOT NULL CHECK (length(object_id) > 0),
  detected_before_tai_ns INTEGER NOT NULL,
  detected_after_tai_ns  INTEGER NOT NULL CHECK (detected_after_tai_ns >= detected_before_tai_ns),
  model                  TEXT    NOT NULL CHECK (length(model) > 0),
  dv_total_mps           REAL    NOT NULL CHECK (dv_total_mps >= 0),
  confirmed              INTEGER NOT NULL CHECK (confirmed IN (0, 1)),
  report_json            TEXT    NOT NULL
) STRICT;
CREATE INDEX reports_by_object ON reports (object_id, detected_after_tai_ns);
CREATE INDEX reports_by_detected_after ON reports (detected_after_tai_ns, report_id);

CREATE TABLE tracks (
  object_id           TEXT    NOT NULL PRIMARY KEY CHECK (length(object_id) > 0),
  last_od_json        TEXT    NOT NULL,
  accepted_count      INTEGER NOT NULL CHECK (accepted_count >= 0),
  pipeline_state_json TEXT    NOT NULL,
  updated_at          TEXT    NOT NULL
) STRICT;

CREATE TABLE events (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  object_id    TEXT    NOT NULL,
  epoch_tai_ns INTEGER,
  kind         TEXT    NOT NULL CHECK (length(kind) > 0),
  reason       TEXT    NOT NULL,
  detail       TEXT    NOT NULL,
  source       TEXT    NOT NULL,
  json         TEXT    NOT NULL
) STRICT;
CREATE INDEX events_by_object ON events (object_id, id);
)sql";

// Version 2 (issue 4): tracks carry the statistical detector's state. pipeline_state_json keeps
// the history and the pending jump (opaque to the store); pipeline_state_version says which
// layout it holds (0: the skeleton's empty object, which every row of version 1 has, so old
// tracks stay readable); pending_epoch_tai_ns, the epoch of the pending jump's OD (NULL: none),
// lets operators list what waits for confirmation without parsing JSON.
constexpr std::string_view kSchemaV2 = R"sql(
ALTER TABLE tracks ADD COLUMN pipeline_state_version INTEGER NOT NULL DEFAULT 0
  CHECK (pipeline_state_version >= 0);
ALTER TABLE tracks ADD COLUMN pending_epoch_tai_ns INTEGER;
)sql";

// Version 3 (issue 7): the residual history, one row per jump test of an OD pair (what the
// dashboard and `argus plot` draw). The natural key makes a replay upsert, not duplicate. NaN
// cannot reach a REAL column of SQLite (it binds as NULL, refused by NOT NULL); +infinity (a
// singular covariance) is kept.
constexpr std::string_view kSchemaV3 = R"sql(
CREATE TABLE residuals (
  object_id             TEXT    NOT NULL CHECK (length(object_id) > 0),
  epoch_tai_ns          INTEGER NOT NULL,
  previous_epoch_tai_ns INTEGER NOT NULL,
  comparison            TEXT    NOT NULL CHECK (length(comparison) > 0),
  test                  TEXT    NOT NULL,
  distance_sigma        REAL    NOT NULL CHECK (distance_sigma >= 0),
  threshold_sigma       REAL    NOT NULL CHECK (threshold_sigma >= 0),
  position_residual_m   REAL    NOT NULL CHECK (position_residual_m >= 0),
  velocity_residual_mps REAL    NOT NULL CHECK (velocity_residual_mps >= 0),
  verdict               TEXT    NOT NULL CHECK (length(verdict) > 0),
  PRIMARY KEY (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison)
) STRICT;
)sql";

constexpr std::array kMigrations = {
    Migration{1, "create reports, tracks and events", kSchemaV1},
    Migration{2, "track pipeline state version and pending jump epoch", kSchemaV2},
    Migration{3, "residual history", kSchemaV3},
};

static_assert(versions_are_consecutive(kMigrations),
              "migration versions must be 1, 2, 3... in order");

}  // namespace

std::span<const Migration> sqlite_migrations() {
  return kMigrations;
}

int read_schema_version(Database& db) {
  const auto version = db.query_int64("PRAGMA user_version", "read schema version");
  return version ? static_cast<int>(*version) : 0;
}

namespace {

void refuse_if_newer(const Database& db, int version, int latest) {
  if (version > latest) {
    throw StoreError("sqlite store " + db.path() + ": schema version " + std::to_string(version) +
                     " is newer than this build of Argus knows (" + std::to_string(latest) +
                     "); upgrade Argus to open it");
  }
}

}  // namespace

int migrate(Database& db, std::span<const Migration> steps) {
  const int latest = steps.empty() ? 0 : steps.back().version;
  // An up-to-date database (every open but the first) is only read: no write lock is taken, so
  // `argus query` opening the daemon's file never waits for the daemon.
  int current = read_schema_version(db);
  refuse_if_newer(db, current, latest);
  for (const Migration& step : steps) {
    if (step.version <= current) {
      continue;
    }
    const std::string operation = "migrate to schema version " + std::to_string(step.version) +
                                  " (" + std::string(step.description) + ")";
    Transaction transaction(db, operation);
    // Re-read inside the write transaction: another process may have migrated the same file
    // between our first read and our BEGIN IMMEDIATE.
    current = read_schema_version(db);
    refuse_if_newer(db, current, latest);
    if (current >= step.version) {
      continue;  // the destructor rolls back an empty transaction
    }
    db.exec(step.sql, operation);
    // PRAGMA takes no bound parameters; the version is our own integer.
    db.exec("PRAGMA user_version = " + std::to_string(step.version), operation + ": set version");
    transaction.commit();
    current = step.version;
  }
  return current;
}

}  // namespace argus::store::detail
