// What only the SQLite store does, on real files in a temporary directory: schema migrations in
// the file header, the columns an operator's sqlite3 shell sees, several connections on one file,
// in-memory stores. What every backend does is in store_contract_test.cpp.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/store/store.hpp"
#include "argus/testing/temp_dir.hpp"
#include "store_test_records.hpp"

namespace argus::store {
namespace {

namespace fs = std::filesystem;

using argus::testing::TempDir;

std::string url_of(const fs::path& file) {
  return "sqlite://" + file.string();
}  // abs: ///

// A second, raw connection to inspect the file the way an operator's sqlite3 shell would.
class RawDb {
 public:
  explicit RawDb(const fs::path& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
      throw std::runtime_error("raw open failed: " + file.string());
    }
  }
  ~RawDb() { sqlite3_close_v2(db_); }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;

  std::int64_t integer(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK)
        << sql << ": " << sqlite3_errmsg(db_);
    EXPECT_EQ(sqlite3_step(stmt), SQLITE_ROW) << sql;
    const std::int64_t value = sqlite3_column_int64(stmt, 0);
    sqlite3_finalize(stmt);
    return value;
  }
  std::vector<std::string> texts(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK)
        << sql << ": " << sqlite3_errmsg(db_);
    std::vector<std::string> out;
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      out.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)));
    }
    sqlite3_finalize(stmt);
    return out;
  }
  void exec(const std::string& sql) {
    ASSERT_EQ(sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
        << sql << ": " << sqlite3_errmsg(db_);
  }

 private:
  sqlite3* db_ = nullptr;
};

using namespace testing_records;  // NOLINT(google-build-using-namespace): test-local samples

TEST(SqliteStoreMigrations, FreshDatabaseReachesLatestVersionWithWalAndSchema) {
  TempDir dir;
  const fs::path file = dir.file("fresh.db");
  {
    auto store = open_store(url_of(file));
    EXPECT_GE(latest_sqlite_schema_version(), 1);
    EXPECT_EQ(store->schema_version(), latest_sqlite_schema_version());
  }
  ASSERT_TRUE(fs::exists(file));
  RawDb raw(file);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), latest_sqlite_schema_version());
  // WAL is persistent in the file header: a raw connection sees it too.
  EXPECT_EQ(raw.texts("PRAGMA journal_mode"), std::vector<std::string>{"wal"});
  const auto tables = raw.texts(
      "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
      "ORDER BY name");
  EXPECT_EQ(tables, (std::vector<std::string>{"events", "reports", "residuals", "tracks"}));
  const auto indexes = raw.texts(
      "SELECT name FROM sqlite_master WHERE type = 'index' AND sql IS NOT NULL ORDER BY name");
  // The residuals' primary key is their index (an automatic one, without SQL text).
  EXPECT_EQ(indexes, (std::vector<std::string>{"events_by_object", "reports_by_detected_after",
                                               "reports_by_object"}));
  EXPECT_EQ(latest_sqlite_schema_version(), 3);
}

TEST(SqliteStoreMigrations, ReopeningKeepsVersionSchemaAndData) {
  TempDir dir;
  const fs::path file = dir.file("reopen.db");
  open_store(url_of(file))->commit({{make_report("r1", "90001", 1, "impulsive-1", 0.5)}, {}, {}});
  std::int64_t schema_objects = 0;
  {
    RawDb raw(file);
    schema_objects = raw.integer("SELECT count(*) FROM sqlite_master");
  }
  // Migration 1 is plain CREATE TABLE: re-running it would fail, so opening twice more proves
  // it is skipped, and the data written before stays.
  for (int i = 0; i < 2; ++i) {
    auto store = open_store(url_of(file));
    EXPECT_EQ(store->schema_version(), latest_sqlite_schema_version());
    EXPECT_EQ(ids_of(store->query_reports({})), std::vector<std::string>{"r1"});
  }
  RawDb raw(file);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sqlite_master"), schema_objects);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), latest_sqlite_schema_version());
}

TEST(SqliteStoreMigrations, RefusesADatabaseFromANewerArgus) {
  TempDir dir;
  const fs::path file = dir.file("newer.db");
  open_store(url_of(file));
  {
    RawDb raw(file);
    raw.exec("PRAGMA user_version = " + std::to_string(latest_sqlite_schema_version() + 1));
  }
  try {
    open_store(url_of(file));
    FAIL() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(SqliteStoreReports, StoredJsonIsTheContractRecordAndColumnsMatchIt) {
  TempDir dir;
  const fs::path file = dir.file("columns.db");
  const auto report = make_report("r-json", "90007", 4, "lowthrust-2", 2.25);
  open_store(url_of(file))->commit({{report}, {}, {}});
  RawDb raw(file);
  const auto json_text = raw.texts("SELECT report_json FROM reports");
  ASSERT_EQ(json_text.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(json_text[0]), io::report_to_json(report));
  EXPECT_EQ(raw.integer("SELECT detected_after_tai_ns FROM reports"),
            report.detected_after.tai_ns());
  EXPECT_EQ(raw.integer("SELECT detected_before_tai_ns FROM reports"),
            report.detected_before.tai_ns());
  EXPECT_EQ(raw.texts("SELECT model FROM reports"), std::vector<std::string>{"lowthrust-2"});
  EXPECT_EQ(raw.texts("SELECT object_id FROM reports"), std::vector<std::string>{"90007"});
  EXPECT_EQ(raw.integer("SELECT dv_total_mps = 2.25 FROM reports"), 1);
  EXPECT_EQ(raw.integer("SELECT confirmed FROM reports"), 1);
}

TEST(SqliteStoreReports, UpsertKeepsOneRowWithTheLatestColumns) {
  TempDir dir;
  const fs::path file = dir.file("upsert.db");
  auto store = open_store(url_of(file));
  store->commit({{make_report("r1", "90001", 1, "impulsive-1", 0.5)}, {}, {}});
  auto revised = make_report("r1", "90001", 1, "impulsive-2", 0.9);
  revised.confirmed = false;
  store->commit({{revised}, {}, {}});
  RawDb raw(file);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM reports"), 1);
  EXPECT_EQ(raw.integer("SELECT confirmed FROM reports WHERE report_id = 'r1'"), 0);
  EXPECT_EQ(raw.texts("SELECT model FROM reports"), std::vector<std::string>{"impulsive-2"});
}

TEST(SqliteStoreTracks, UpdatedAtIsAnIsoUtcTimestamp) {
  TempDir dir;
  const fs::path file = dir.file("tracks.db");
  TrackRecord track;
  track.object_id = "90001";
  track.last_od = make_state("90001", at_hours(1));
  open_store(url_of(file))->commit({{}, {track}, {}});
  RawDb raw(file);
  // 2026-03-01T12:00:00.000Z is 24 characters.
  EXPECT_EQ(raw.integer("SELECT min(length(updated_at)) FROM tracks"), 24);
}

TEST(SqliteStoreEvents, JsonColumnIsTheContractRecord) {
  TempDir dir;
  const fs::path file = dir.file("events.db");
  io::TrackEvent event;
  event.object_id = "90001";
  event.epoch = at_hours(2);
  event.kind = "rejected";
  event.reason = "non-finite";
  event.detail = "x = nan";
  event.source = "states.jsonl:3";
  open_store(url_of(file))->commit({{}, {}, {event}});
  RawDb raw(file);
  const auto json_text = raw.texts("SELECT json FROM events ORDER BY id LIMIT 1");
  ASSERT_EQ(json_text.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(json_text[0]), io::event_to_json(event));
}

TEST(SqliteStoreFiles, TwoConnectionsOnOneFileSeeEachOthersCommits) {
  TempDir dir;
  const std::string url = url_of(dir.file("shared.db"));
  auto daemon = open_store(url);
  auto cli = open_store(url);  // e.g. `argus query` while argusd runs
  daemon->commit({{make_report("d1", "90001", 1, "impulsive-1", 1.0)}, {}, {}});
  EXPECT_EQ(ids_of(cli->query_reports({})), std::vector<std::string>{"d1"});
  cli->commit({{make_report("c1", "90001", 2, "impulsive-1", 1.0)}, {}, {}});
  EXPECT_EQ(ids_of(daemon->query_reports({})), (std::vector<std::string>{"d1", "c1"}));
}

TEST(SqliteStoreFiles, MemoryStoresArePrivateAndWork) {
  auto a = open_store(":memory:");
  auto b = open_store("sqlite://:memory:");
  EXPECT_EQ(a->schema_version(), latest_sqlite_schema_version());
  a->commit({{make_report("m1", "90001", 1, "impulsive-1", 1.0)}, {}, {}});
  EXPECT_EQ(ids_of(a->query_reports({})), std::vector<std::string>{"m1"});
  EXPECT_TRUE(b->query_reports({}).empty());
}

}  // namespace
}  // namespace argus::store
