// The SQLite store on real files in a temporary directory: schema migrations, report / track /
// event round trips, upserts, every query filter, atomic batches, durability across reopen, and
// concurrent readers.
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

// 2026-03-01T12:00:00 UTC as TAI ns since J2000: 9556 days after 2000-01-01T12:00 plus the 5
// leap seconds added since (TAI-UTC 32 s -> 37 s). Only needs to be a plausible epoch here.
constexpr std::int64_t kBaseTaiNs = (9556LL * 86400 + 5) * 1'000'000'000LL;
constexpr std::int64_t kHourNs = 3600LL * 1'000'000'000LL;

astro::Epoch at_hours(double hours) {
  // Whole microseconds: the JSON epochs are written to the microsecond.
  return astro::Epoch::from_tai_ns(kBaseTaiNs +
                                   static_cast<std::int64_t>(std::llround(hours * 3600e6)) * 1000);
}

io::StateRecord make_state(const std::string& object_id, astro::Epoch epoch) {
  io::StateRecord s;
  s.object_id = object_id;
  s.frame = astro::Frame::GCRF;
  s.state.epoch = epoch;
  s.state.position_m = Eigen::Vector3d(6778137.0, -1250.5, 3000.25);
  s.state.velocity_mps = Eigen::Vector3d(-1.5, 7668.5, 12.125);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  for (int i = 0; i < 6; ++i) {
    covariance(i, i) = i < 3 ? 100.0 : 0.25;
  }
  covariance(1, 0) = covariance(0, 1) = 4.0;
  s.covariance = covariance;
  s.drag_m2kg = 0.0125;
  s.srp_m2kg = 0.015625;
  s.source = "unit-test";
  return s;
}

io::ManeuverReport make_report(const std::string& report_id, const std::string& object_id,
                               double after_hours, const std::string& model, double dv_mps) {
  io::ManeuverReport r;
  r.report_id = report_id;
  r.object_id = object_id;
  r.detected_before = at_hours(after_hours - 1.5);
  r.detected_after = at_hours(after_hours);
  r.model = model;
  io::Burn burn;
  burn.start = at_hours(after_hours - 0.75);
  burn.duration_s = model.starts_with("lowthrust") ? 600.0 : 0.0;
  burn.dv_rtn_mps = Eigen::Vector3d(0.0, dv_mps, 0.0);
  if (burn.duration_s > 0) {
    burn.accel_mps2 = dv_mps / burn.duration_s;
  }
  burn.sigma.dv_rtn_mps = Eigen::Vector3d(0.01, 0.02, 0.03);
  burn.sigma.start_s = 2.5;
  r.burns.push_back(burn);
  r.dv_total_mps = dv_mps;
  r.fit.chi2_before = 1234.5;
  r.fit.chi2_after = 5.75;
  r.fit.iterations = 7;
  r.fit.method = "velocity-difference-at-epoch";
  r.alternatives.push_back({"impulsive-2", dv_mps * 1.25, 6.5});
  r.post_state.frame = astro::Frame::GCRF;
  r.post_state.state = make_state(object_id, r.detected_after).state;
  r.post_state.covariance = make_state(object_id, r.detected_after).covariance;
  r.confirmed = true;
  r.extensions = {{"detection", {{"mahalanobis", 42.5}, {"threshold", 25.0}}}};
  return r;
}

std::vector<std::string> ids_of(const std::vector<io::ManeuverReport>& reports) {
  std::vector<std::string> ids;
  ids.reserve(reports.size());
  for (const auto& r : reports) {
    ids.push_back(r.report_id);
  }
  return ids;
}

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
  EXPECT_EQ(tables, (std::vector<std::string>{"events", "reports", "tracks"}));
  const auto indexes = raw.texts(
      "SELECT name FROM sqlite_master WHERE type = 'index' AND sql IS NOT NULL ORDER BY name");
  EXPECT_EQ(indexes, (std::vector<std::string>{"events_by_object", "reports_by_detected_after",
                                               "reports_by_object"}));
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

TEST(SqliteStoreReports, CommitThenQueryRoundTripsExactly) {
  TempDir dir;
  auto store = open_store(url_of(dir.file("reports.db")));
  StoreBatch batch;
  batch.reports = {make_report("r-a", "90001", 2, "impulsive-1", 0.75),
                   make_report("r-b", "90002", 1, "lowthrust-1", 3.5),
                   make_report("r-c", "90001", 3, "impulsive-2", 1.25)};
  batch.reports[1].confirmed = false;
  store->commit(batch);

  const auto all = store->query_reports({});
  ASSERT_EQ(ids_of(all), (std::vector<std::string>{"r-b", "r-a", "r-c"}));  // by detected_after
  for (const auto& original : batch.reports) {
    const auto loaded = store->report(original.report_id);
    ASSERT_TRUE(loaded.has_value()) << original.report_id;
    EXPECT_EQ(io::report_to_json(*loaded), io::report_to_json(original)) << original.report_id;
    EXPECT_EQ(loaded->detected_after, original.detected_after);
    EXPECT_EQ(loaded->detected_before, original.detected_before);
    EXPECT_EQ(loaded->confirmed, original.confirmed);
    EXPECT_EQ(loaded->extensions, original.extensions);
  }
  EXPECT_EQ(io::report_to_json(all[0]), io::report_to_json(batch.reports[1]));
  EXPECT_FALSE(store->report("no-such-report").has_value());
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

TEST(SqliteStoreReports, UpsertByReportIdNeverDuplicates) {
  TempDir dir;
  const fs::path file = dir.file("upsert.db");
  auto store = open_store(url_of(file));
  StoreBatch batch;
  batch.reports = {make_report("r1", "90001", 1, "impulsive-1", 0.5),
                   make_report("r2", "90001", 2, "impulsive-1", 0.6)};
  store->commit(batch);
  store->commit(batch);  // a replay of the same input

  auto revised = make_report("r1", "90001", 1, "impulsive-2", 0.9);  // refined later
  revised.confirmed = false;
  store->commit({{revised}, {}, {}});

  const auto all = store->query_reports({});
  ASSERT_EQ(ids_of(all), (std::vector<std::string>{"r1", "r2"}));
  EXPECT_EQ(io::report_to_json(all[0]), io::report_to_json(revised));
  // The indexed columns follow the update too.
  ReportQuery by_model;
  by_model.model = "impulsive-1";
  EXPECT_EQ(ids_of(store->query_reports(by_model)), std::vector<std::string>{"r2"});
  RawDb raw(file);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM reports"), 2);
  EXPECT_EQ(raw.integer("SELECT confirmed FROM reports WHERE report_id = 'r1'"), 0);
}

class SqliteStoreQuery : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = open_store(url_of(dir_.file("query.db")));
    StoreBatch batch;
    batch.reports = {
        make_report("a1", "90001", 1, "impulsive-1", 0.10),
        make_report("a2", "90001", 2, "impulsive-2", 2.00),
        make_report("a3", "90001", 3, "lowthrust-1", 5.00),
        make_report("b1", "90002", 2, "impulsive-1", 1.00),  // same detected_after as a2
        make_report("b2", "90002", 4, "lowthrust-2", 0.50),
        make_report("c1", "90003", 5, "impulsive-1", 10.0),
    };
    store_->commit(batch);
  }
  std::vector<std::string> ids(const ReportQuery& q) { return ids_of(store_->query_reports(q)); }

  TempDir dir_;
  std::unique_ptr<Store> store_;
};

TEST_F(SqliteStoreQuery, NoFilterOrdersByDetectedAfterThenReportId) {
  EXPECT_EQ(ids({}), (std::vector<std::string>{"a1", "a2", "b1", "a3", "b2", "c1"}));
}

TEST_F(SqliteStoreQuery, ByObject) {
  ReportQuery q;
  q.object_id = "90002";
  EXPECT_EQ(ids(q), (std::vector<std::string>{"b1", "b2"}));
  q.object_id = "nobody";
  EXPECT_TRUE(ids(q).empty());
}

TEST_F(SqliteStoreQuery, SinceAndUntilAreInclusiveOnDetectedAfter) {
  ReportQuery q;
  q.since = at_hours(2);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a2", "b1", "a3", "b2", "c1"}));
  q.since = astro::Epoch::from_tai_ns(at_hours(2).tai_ns() + 1);  // one ns later
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a3", "b2", "c1"}));
  q = {};
  q.until = at_hours(3);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "a2", "b1", "a3"}));
  q.until = astro::Epoch::from_tai_ns(at_hours(3).tai_ns() - 1);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "a2", "b1"}));
  q.since = at_hours(2);
  q.until = at_hours(4);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a2", "b1", "a3", "b2"}));
}

TEST_F(SqliteStoreQuery, ByModel) {
  ReportQuery q;
  q.model = "impulsive-1";
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "b1", "c1"}));
  q.model = "lowthrust-2";
  EXPECT_EQ(ids(q), std::vector<std::string>{"b2"});
}

TEST_F(SqliteStoreQuery, ByMinimumDeltaVInclusive) {
  ReportQuery q;
  q.min_dv_mps = 1.0;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a2", "b1", "a3", "c1"}));
  q.min_dv_mps = 5.0;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a3", "c1"}));
  q.min_dv_mps = 10.5;
  EXPECT_TRUE(ids(q).empty());
}

TEST_F(SqliteStoreQuery, LimitKeepsTheFirstInOrder) {
  ReportQuery q;
  q.limit = 3;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "a2", "b1"}));
  q.limit = 100;
  EXPECT_EQ(ids(q).size(), 6u);
  q.limit = std::numeric_limits<std::size_t>::max();  // clamped, not wrapped to a negative
  EXPECT_EQ(ids(q).size(), 6u);
}

TEST_F(SqliteStoreQuery, FiltersCombine) {
  ReportQuery q;
  q.object_id = "90001";
  q.since = at_hours(2);
  q.min_dv_mps = 1.0;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a2", "a3"}));
  q.model = "lowthrust-1";
  EXPECT_EQ(ids(q), std::vector<std::string>{"a3"});
  q.model.reset();
  q.limit = 1;
  EXPECT_EQ(ids(q), std::vector<std::string>{"a2"});
}

TEST_F(SqliteStoreQuery, FilterValuesAreBoundNotSpliced) {
  // A value that would break (or widen) a spliced SQL string matches nothing.
  ReportQuery q;
  q.object_id = "90001' OR '1'='1";
  EXPECT_TRUE(ids(q).empty());
  q = {};
  q.model = "impulsive-1\" OR 1=1 --";
  EXPECT_TRUE(ids(q).empty());
}

TEST(SqliteStoreTracks, UpsertAndReloadAcrossReopen) {
  TempDir dir;
  const fs::path file = dir.file("tracks.db");
  TrackRecord first;
  first.object_id = "90001";
  first.last_od = make_state("90001", at_hours(1));
  first.accepted_count = 1;
  first.pipeline_state = {{"pending_jump", nullptr}, {"history", {1, 2, 3}}};
  TrackRecord other;
  other.object_id = "90000";
  other.last_od = make_state("90000", at_hours(1.5));
  other.last_od.covariance.reset();
  other.last_od.drag_m2kg.reset();
  other.accepted_count = 12;
  {
    auto store = open_store(url_of(file));
    store->commit({{}, {first, other}, {}});
  }
  TrackRecord second = first;
  second.last_od = make_state("90001", at_hours(2.25));
  second.accepted_count = 2;
  second.pipeline_state = {{"pending_jump", {{"since", "x"}}}, {"history", {1, 2, 3, 4}}};
  {
    auto store = open_store(url_of(file));
    store->commit({{}, {second}, {}});
  }
  // A new connection on the closed file: what commit() returned is on disk.
  auto store = open_store(url_of(file));
  const auto loaded = store->track("90001");
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(loaded->object_id, "90001");
  EXPECT_EQ(loaded->accepted_count, 2u);
  EXPECT_EQ(loaded->pipeline_state, second.pipeline_state);
  EXPECT_EQ(io::state_to_json(loaded->last_od), io::state_to_json(second.last_od));
  EXPECT_EQ(loaded->last_od.state.epoch, second.last_od.state.epoch);

  const auto all = store->tracks();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].object_id, "90000");  // ordered by object_id
  EXPECT_EQ(all[0].accepted_count, 12u);
  EXPECT_FALSE(all[0].last_od.covariance.has_value());
  EXPECT_EQ(io::state_to_json(all[0].last_od), io::state_to_json(other.last_od));
  EXPECT_EQ(all[0].pipeline_state, nlohmann::json::object());
  EXPECT_EQ(all[1].object_id, "90001");
  EXPECT_FALSE(store->track("99999").has_value());

  RawDb raw(file);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM tracks"), 2);
  // updated_at is an ISO-8601 UTC timestamp: 2026-03-01T12:00:00.000Z is 24 characters.
  EXPECT_EQ(raw.integer("SELECT min(length(updated_at)) FROM tracks"), 24);
}

TEST(SqliteStoreEvents, AppendInOrderAndFilterByObject) {
  TempDir dir;
  const fs::path file = dir.file("events.db");
  auto make_event = [](std::string object, std::optional<astro::Epoch> epoch, std::string kind,
                       std::string reason) {
    io::TrackEvent e;
    e.object_id = std::move(object);
    e.epoch = epoch;
    e.kind = std::move(kind);
    e.reason = std::move(reason);
    e.detail = "value " + e.reason;
    e.source = "states.jsonl:" + std::to_string(e.reason.size());
    return e;
  };
  // An epoch with odd nanoseconds: the columns keep it exactly.
  const auto odd_epoch = astro::Epoch::from_tai_ns(kBaseTaiNs + 123456789);
  const std::vector<io::TrackEvent> first = {
      make_event("90001", odd_epoch, "rejected", "non-finite"),
      make_event("", std::nullopt, "rejected", "bad-json"),
      make_event("90002", at_hours(1), "outlier", "mahalanobis"),
  };
  const std::vector<io::TrackEvent> second = {
      make_event("90001", at_hours(2), "duplicate", "same-epoch"),
      make_event("90001", at_hours(3), "lost", "no-od"),
  };
  {
    auto store = open_store(url_of(file));
    store->commit({{}, {}, first});
    store->commit({{}, {}, second});
    store->commit({{}, {}, first});  // events are appended, never merged
  }
  auto store = open_store(url_of(file));
  auto kinds_and_reasons = [](const std::vector<io::TrackEvent>& events) {
    std::vector<std::string> out;
    out.reserve(events.size());
    for (const auto& e : events) {
      out.push_back(e.object_id + "/" + e.kind + "/" + e.reason);
    }
    return out;
  };
  const auto all = store->events(std::nullopt, 0);
  EXPECT_EQ(kinds_and_reasons(all),
            (std::vector<std::string>{"90001/rejected/non-finite", "/rejected/bad-json",
                                      "90002/outlier/mahalanobis", "90001/duplicate/same-epoch",
                                      "90001/lost/no-od", "90001/rejected/non-finite",
                                      "/rejected/bad-json", "90002/outlier/mahalanobis"}));
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[0].epoch, odd_epoch);
  EXPECT_FALSE(all[1].epoch.has_value());
  EXPECT_EQ(all[0].detail, first[0].detail);
  EXPECT_EQ(all[0].source, first[0].source);

  EXPECT_EQ(kinds_and_reasons(store->events("90001", 0)),
            (std::vector<std::string>{"90001/rejected/non-finite", "90001/duplicate/same-epoch",
                                      "90001/lost/no-od", "90001/rejected/non-finite"}));
  // limit: the most recent ones, oldest first.
  EXPECT_EQ(kinds_and_reasons(store->events("90001", 2)),
            (std::vector<std::string>{"90001/lost/no-od", "90001/rejected/non-finite"}));
  EXPECT_EQ(kinds_and_reasons(store->events(std::nullopt, 1)),
            std::vector<std::string>{"90002/outlier/mahalanobis"});
  EXPECT_EQ(kinds_and_reasons(store->events(std::string(""), 0)),
            (std::vector<std::string>{"/rejected/bad-json", "/rejected/bad-json"}));
  EXPECT_TRUE(store->events("nobody", 0).empty());

  RawDb raw(file);
  const auto json_text = raw.texts("SELECT json FROM events ORDER BY id LIMIT 1");
  ASSERT_EQ(json_text.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(json_text[0]), io::event_to_json(first[0]));
}

// A batch that fails anywhere writes nothing; what was there before stays.
class SqliteStoreRollback : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = open_store(url_of(dir_.file("rollback.db")));
    TrackRecord track;
    track.object_id = "90001";
    track.last_od = make_state("90001", at_hours(1));
    track.accepted_count = 5;
    io::TrackEvent event;
    event.object_id = "90001";
    event.kind = "outlier";
    before_ = {{make_report("kept", "90001", 1, "impulsive-1", 1.0)}, {track}, {event}};
    store_->commit(before_);
  }

  // A batch whose every part is valid: a new report, a revised report, a track update, events.
  StoreBatch good_batch() const {
    StoreBatch batch;
    batch.reports = {make_report("new", "90002", 2, "impulsive-2", 2.0),
                     make_report("kept", "90001", 1, "lowthrust-1", 9.0)};
    TrackRecord track = before_.tracks[0];
    track.last_od = make_state("90001", at_hours(3));
    track.accepted_count = 6;
    batch.tracks = {track};
    io::TrackEvent event;
    event.object_id = "90002";
    event.kind = "rejected";
    event.reason = "bad-epoch";
    batch.events = {event, event};
    return batch;
  }

  // Commits `bad`, expects a StoreError mentioning `expected`, then checks nothing changed.
  void expect_rolled_back(const StoreBatch& bad, const std::string& expected) {
    try {
      store_->commit(bad);
      ADD_FAILURE() << "expected StoreError";
    } catch (const StoreError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("commit"), std::string::npos) << e.what();
    }
    const auto reports = store_->query_reports({});
    ASSERT_EQ(ids_of(reports), std::vector<std::string>{"kept"});
    EXPECT_EQ(io::report_to_json(reports[0]), io::report_to_json(before_.reports[0]));
    const auto tracks = store_->tracks();
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].accepted_count, 5u);
    EXPECT_EQ(tracks[0].last_od.state.epoch, at_hours(1));
    EXPECT_EQ(store_->events(std::nullopt, 0).size(), 1u);
    // The store is still usable: a good batch then goes through whole.
    store_->commit(good_batch());
    EXPECT_EQ(ids_of(store_->query_reports({})), (std::vector<std::string>{"kept", "new"}));
    EXPECT_EQ(store_->track("90001")->accepted_count, 6u);
    EXPECT_EQ(store_->events(std::nullopt, 0).size(), 3u);
  }

  TempDir dir_;
  std::unique_ptr<Store> store_;
  StoreBatch before_;
};

TEST_F(SqliteStoreRollback, EventWithoutKindUndoesReportsAndTracksBeforeIt) {
  StoreBatch bad = good_batch();
  bad.events.back().kind.clear();  // the very last row of the batch violates a CHECK
  expect_rolled_back(bad, "CHECK constraint failed");
}

TEST_F(SqliteStoreRollback, ReportWithEmptyIdUndoesTheOthers) {
  StoreBatch bad = good_batch();
  bad.reports.push_back(make_report("", "90003", 4, "impulsive-1", 1.0));
  expect_rolled_back(bad, "CHECK constraint failed");
}

TEST_F(SqliteStoreRollback, NonFiniteDeltaVIsRefused) {
  StoreBatch bad = good_batch();
  bad.reports.push_back(
      make_report("nan", "90003", 4, "impulsive-1", std::numeric_limits<double>::quiet_NaN()));
  expect_rolled_back(bad, "report_id 'nan'");
}

TEST_F(SqliteStoreRollback, DetectedAfterBeforeDetectedBeforeIsRefused) {
  StoreBatch bad = good_batch();
  auto backwards = make_report("backwards", "90003", 4, "impulsive-1", 1.0);
  std::swap(backwards.detected_before, backwards.detected_after);
  bad.reports.push_back(backwards);
  expect_rolled_back(bad, "CHECK constraint failed");
}

TEST_F(SqliteStoreRollback, TrackHoldingAnotherObjectsOdIsRefused) {
  StoreBatch bad = good_batch();
  TrackRecord crossed;
  crossed.object_id = "90005";
  crossed.last_od = make_state("90006", at_hours(2));
  bad.tracks.push_back(crossed);
  expect_rolled_back(bad, "'90006'");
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

TEST(SqliteStoreFiles, EmptyBatchTouchesNothing) {
  TempDir dir;
  auto store = open_store(url_of(dir.file("empty.db")));
  store->commit({});
  EXPECT_TRUE(store->query_reports({}).empty());
  EXPECT_TRUE(store->tracks().empty());
  EXPECT_TRUE(store->events(std::nullopt, 0).empty());
}

TEST(SqliteStoreThreads, QueriesWhileCommittingSeeWholeBatches) {
  // The daemon's HTTP thread reads while the pipeline writes through the same Store. Each batch
  // holds kPerBatch reports, so a reader that ever saw a partial batch would see a count that is
  // not a multiple of kPerBatch; and counts never go down.
  TempDir dir;
  auto store = open_store(url_of(dir.file("threads.db")));
  constexpr int kBatches = 40;
  constexpr std::size_t kPerBatch = 3;
  std::atomic<bool> done{false};
  std::size_t reads = 0;
  std::vector<std::string> problems;
  std::thread reader([&] {
    std::size_t last = 0;
    while (!done.load() || reads == 0) {
      const std::size_t n = store->query_reports({}).size();
      if (n % kPerBatch != 0) {
        problems.push_back("partial batch: " + std::to_string(n));
      }
      if (n < last) {
        problems.push_back("count went down: " + std::to_string(n));
      }
      last = n;
      ++reads;
    }
  });
  for (int b = 0; b < kBatches; ++b) {
    StoreBatch batch;
    for (std::size_t i = 0; i < kPerBatch; ++i) {
      const std::string id = "t" + std::to_string(b) + "-" + std::to_string(i);
      batch.reports.push_back(make_report(id, "9000" + std::to_string(i), b, "impulsive-1", 1.0));
    }
    store->commit(batch);
  }
  done = true;
  reader.join();
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_GT(reads, 0u);
  EXPECT_EQ(store->query_reports({}).size(), kBatches * kPerBatch);
}

}  // namespace
}  // namespace argus::store
