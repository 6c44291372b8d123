// Schema version 2 of the SQLite store: the track's pipeline state (history, pending jump) with
// its layout version and the pending jump's epoch; tracks stored by version 1 stay readable.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "argus/io/state_jsonl.hpp"
#include "argus/store/store.hpp"
#include "argus/testing/temp_dir.hpp"
#include "store_test_records.hpp"

namespace argus::store {
namespace {

using namespace testing_records;  // NOLINT(google-build-using-namespace): test-local samples

void exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << sql << ": " << (error ? error : "");
  sqlite3_free(error);
}

TEST(SqliteTrackState, TrackWrittenBySchemaVersionOneIsReadAfterTheMigration) {
  argus::testing::TempDir dir;
  const auto file = dir.file("v1.db");
  const auto od = make_state("40001", at_hours(3));
  {
    // A database as schema version 1 left it (its tracks table, verbatim from migration 1).
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    exec(db, R"sql(
CREATE TABLE tracks (
  object_id           TEXT    NOT NULL PRIMARY KEY CHECK (length(object_id) > 0),
  last_od_json        TEXT    NOT NULL,
  accepted_count      INTEGER NOT NULL CHECK (accepted_count >= 0),
  pipeline_state_json TEXT    NOT NULL,
  updated_at          TEXT    NOT NULL
) STRICT;
CREATE TABLE reports (report_id TEXT NOT NULL PRIMARY KEY CHECK (length(report_id) > 0),
  object_id TEXT NOT NULL CHECK (length(object_id) > 0), detected_before_tai_ns INTEGER NOT NULL,
  detected_after_tai_ns INTEGER NOT NULL, model TEXT NOT NULL, dv_total_mps REAL NOT NULL,
  confirmed INTEGER NOT NULL, report_json TEXT NOT NULL) STRICT;
CREATE INDEX reports_by_object ON reports (object_id, detected_after_tai_ns);
CREATE INDEX reports_by_detected_after ON reports (detected_after_tai_ns, report_id);
CREATE TABLE events (id INTEGER PRIMARY KEY AUTOINCREMENT, object_id TEXT NOT NULL,
  epoch_tai_ns INTEGER, kind TEXT NOT NULL CHECK (length(kind) > 0), reason TEXT NOT NULL,
  detail TEXT NOT NULL, source TEXT NOT NULL, json TEXT NOT NULL) STRICT;
CREATE INDEX events_by_object ON events (object_id, id);
PRAGMA user_version = 1;
)sql");
    exec(db, "INSERT INTO tracks VALUES ('40001', '" + io::format_state_line(od) +
                 "', 7, '{}', '2026-03-01T00:00:00Z')");
    sqlite3_close(db);
  }
  auto store = open_store("sqlite://" + file.string());
  EXPECT_EQ(store->schema_version(), latest_sqlite_schema_version());
  EXPECT_GE(latest_sqlite_schema_version(), 2);
  const auto track = store->track("40001");
  ASSERT_TRUE(track.has_value());
  EXPECT_EQ(track->accepted_count, 7u);
  EXPECT_EQ(track->last_od.state.position_m, od.state.position_m);
  EXPECT_EQ(track->pipeline_state_version, 0);
  EXPECT_FALSE(track->pending_epoch.has_value());
  EXPECT_EQ(nlohmann::json::parse(track->pipeline_state_json), nlohmann::json::object());
}

TEST(SqliteTrackState, PipelineStateVersionAndPendingEpochRoundTripAcrossReopen) {
  argus::testing::TempDir dir;
  const std::string url = "sqlite://" + dir.file("tracks.db").string();
  TrackRecord with_pending;
  with_pending.object_id = "40002";
  with_pending.last_od = make_state("40002", at_hours(1));
  with_pending.accepted_count = 3;
  with_pending.pipeline_state_json = R"({"version":1,"history":["x"]})";
  with_pending.pipeline_state_version = 1;
  with_pending.pending_epoch = at_hours(2);
  TrackRecord without = with_pending;
  without.object_id = "40003";
  without.last_od.object_id = "40003";
  without.pending_epoch.reset();
  open_store(url)->commit({{}, {with_pending, without}, {}});
  const auto store = open_store(url);
  const auto a = store->track("40002");
  const auto b = store->track("40003");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->pipeline_state_json, with_pending.pipeline_state_json);
  EXPECT_EQ(a->pipeline_state_version, 1);
  ASSERT_TRUE(a->pending_epoch.has_value());
  EXPECT_EQ(*a->pending_epoch, at_hours(2));
  EXPECT_FALSE(b->pending_epoch.has_value());
  // The pending jump clears on the next upsert.
  TrackRecord cleared = with_pending;
  cleared.pending_epoch.reset();
  store->commit({{}, {cleared}, {}});
  EXPECT_FALSE(store->track("40002")->pending_epoch.has_value());
  EXPECT_EQ(store->tracks().size(), 2u);
}

}  // namespace
}  // namespace argus::store
