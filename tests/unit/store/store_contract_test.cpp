// The Store contract, run against every backend: SQLite on a file, and PostgreSQL on the test
// server (a private schema per test; skipped without a server, required in CI). Report / track /
// event round trips, upserts, every query filter, atomic batches, durability across reopen, and
// readers concurrent with a writer. Backend-specific behaviour is in sqlite_store_test.cpp and
// postgres_store_test.cpp.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/store/store.hpp"
#include "argus/testing/temp_dir.hpp"
#include "postgres_test_database.hpp"
#include "store_test_records.hpp"

namespace argus::store {
namespace {

using namespace testing_records;  // NOLINT(google-build-using-namespace): test-local samples

// The backend under test; each open() returns a new connection to the same database, so that
// "reopen" means what it means for a daemon restart.
class StoreContract : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "postgresql") {
      ARGUS_POSTGRES_OR_SKIP();
      schema_ = std::make_unique<testing_postgres::TestSchema>(testing_postgres::server_url());
    }
  }

  std::unique_ptr<Store> open() {
    if (schema_) {
      return open_store(schema_->url());
    }
    return open_store("sqlite://" + dir_.file("store.db").string());
  }

  // Turns the store's database back into what the previous release left (SQLite schema version
  // 2, PostgreSQL version 1): version 3 only added the residuals table, so dropping it and the
  // version records gives exactly the older schema, with its data.
  void downgrade_to_previous_release() {
    if (schema_) {
      pqxx::connection raw(schema_->url());
      pqxx::work tx(raw);
      tx.exec0("DROP TABLE residuals");
      tx.exec0("DELETE FROM schema_version WHERE version >= 2");
      tx.commit();
      return;
    }
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(dir_.file("store.db").c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, "DROP TABLE residuals; PRAGMA user_version = 2;", nullptr,
                                nullptr, &error);
    EXPECT_EQ(rc, SQLITE_OK) << (error ? error : "");
    sqlite3_free(error);
    sqlite3_close(db);
  }

  // How each database words a CHECK constraint violation.
  std::string check_violation() const {
    return schema_ ? "violates check constraint" : "CHECK constraint failed";
  }

 private:
  argus::testing::TempDir dir_;
  std::unique_ptr<testing_postgres::TestSchema> schema_;
};

TEST_P(StoreContract, CommitThenQueryRoundTripsExactly) {
  auto store = open();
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

TEST_P(StoreContract, UpsertByReportIdNeverDuplicates) {
  auto store = open();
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
}

class StoreQuery : public StoreContract {
 protected:
  void SetUp() override {
    StoreContract::SetUp();
    if (IsSkipped() || HasFatalFailure()) {
      return;
    }
    store_ = open();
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

  std::unique_ptr<Store> store_;
};

TEST_P(StoreQuery, NoFilterOrdersByDetectedAfterThenReportId) {
  EXPECT_EQ(ids({}), (std::vector<std::string>{"a1", "a2", "b1", "a3", "b2", "c1"}));
}

TEST_P(StoreQuery, ByObject) {
  ReportQuery q;
  q.object_id = "90002";
  EXPECT_EQ(ids(q), (std::vector<std::string>{"b1", "b2"}));
  q.object_id = "nobody";
  EXPECT_TRUE(ids(q).empty());
}

TEST_P(StoreQuery, SinceAndUntilAreInclusiveOnDetectedAfter) {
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

TEST_P(StoreQuery, ByModel) {
  ReportQuery q;
  q.model = "impulsive-1";
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "b1", "c1"}));
  q.model = "lowthrust-2";
  EXPECT_EQ(ids(q), std::vector<std::string>{"b2"});
}

TEST_P(StoreQuery, ByMinimumDeltaVInclusive) {
  ReportQuery q;
  q.min_dv_mps = 1.0;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a2", "b1", "a3", "c1"}));
  q.min_dv_mps = 5.0;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a3", "c1"}));
  q.min_dv_mps = 10.5;
  EXPECT_TRUE(ids(q).empty());
}

TEST_P(StoreQuery, LimitKeepsTheFirstInOrder) {
  ReportQuery q;
  q.limit = 3;
  EXPECT_EQ(ids(q), (std::vector<std::string>{"a1", "a2", "b1"}));
  q.limit = 100;
  EXPECT_EQ(ids(q).size(), 6u);
  q.limit = std::numeric_limits<std::size_t>::max();  // clamped, not wrapped to a negative
  EXPECT_EQ(ids(q).size(), 6u);
}

TEST_P(StoreQuery, FiltersCombine) {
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

TEST_P(StoreQuery, FilterValuesAreBoundNotSpliced) {
  // A value that would break (or widen) a spliced SQL string matches nothing.
  ReportQuery q;
  q.object_id = "90001' OR '1'='1";
  EXPECT_TRUE(ids(q).empty());
  q = {};
  q.model = "impulsive-1\" OR 1=1 --";
  EXPECT_TRUE(ids(q).empty());
}

TEST_P(StoreContract, TracksUpsertAndReloadAcrossReopen) {
  TrackRecord first;
  first.object_id = "90001";
  first.last_od = make_state("90001", at_hours(1));
  first.accepted_count = 1;
  first.pipeline_state_json = R"({"pending_jump":null,"history":[1,2,3]})";
  TrackRecord other;
  other.object_id = "90000";
  other.last_od = make_state("90000", at_hours(1.5));
  other.last_od.covariance.reset();
  other.last_od.drag_m2kg.reset();
  other.accepted_count = 12;
  {
    auto store = open();
    store->commit({{}, {first, other}, {}});
  }
  TrackRecord second = first;
  second.last_od = make_state("90001", at_hours(2.25));
  second.accepted_count = 2;
  // Kept as given, byte for byte: the store does not parse or reformat it.
  second.pipeline_state_json = R"({"pending_jump": {"since":"x"}, "history":[1,2,3,4]})";
  second.pipeline_state_version = 1;
  second.pending_epoch = astro::Epoch::from_tai_ns(kBaseTaiNs + 987654321);
  {
    auto store = open();
    store->commit({{}, {second}, {}});
  }
  // A new connection on the closed file: what commit() returned is on disk.
  auto store = open();
  const auto loaded = store->track("90001");
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(loaded->object_id, "90001");
  EXPECT_EQ(loaded->accepted_count, 2u);
  EXPECT_EQ(loaded->pipeline_state_json, second.pipeline_state_json);
  EXPECT_EQ(loaded->pipeline_state_version, 1);
  EXPECT_EQ(loaded->pending_epoch, second.pending_epoch);
  EXPECT_EQ(io::state_to_json(loaded->last_od), io::state_to_json(second.last_od));
  EXPECT_EQ(loaded->last_od.state.epoch, second.last_od.state.epoch);

  const auto all = store->tracks();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].object_id, "90000");  // ordered by object_id
  EXPECT_EQ(all[0].accepted_count, 12u);
  EXPECT_FALSE(all[0].last_od.covariance.has_value());
  EXPECT_EQ(io::state_to_json(all[0].last_od), io::state_to_json(other.last_od));
  EXPECT_EQ(all[0].pipeline_state_json, "{}");
  EXPECT_EQ(all[0].pipeline_state_version, 0);
  EXPECT_FALSE(all[0].pending_epoch.has_value());
  EXPECT_EQ(all[1].object_id, "90001");
  EXPECT_FALSE(store->track("99999").has_value());
}

TEST_P(StoreContract, EventsAppendInOrderAndFilterByObject) {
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
    auto store = open();
    store->commit({{}, {}, first});
    store->commit({{}, {}, second});
    store->commit({{}, {}, first});  // events are appended, never merged
  }
  auto store = open();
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
}

// A residual of `object` at `hours`, predicted from the OD 6 h earlier.
ResidualRecord make_residual(const std::string& object, double hours, double distance_sigma,
                             std::string verdict = "consistent") {
  ResidualRecord r;
  r.object_id = object;
  r.epoch = at_hours(hours);
  r.previous_epoch = at_hours(hours - 6);
  r.comparison = "track";
  r.test = "mahalanobis";
  r.distance_sigma = distance_sigma;
  r.threshold_sigma = 4.5;
  r.position_residual_m = 125.5 * distance_sigma;
  r.velocity_residual_mps = 0.0625 * distance_sigma;
  r.verdict = std::move(verdict);
  return r;
}

std::vector<double> distances_of(const std::vector<ResidualRecord>& residuals) {
  std::vector<double> out;
  out.reserve(residuals.size());
  for (const auto& r : residuals) {
    out.push_back(r.distance_sigma);
  }
  return out;
}

TEST_P(StoreContract, ResidualsRoundTripExactlyAcrossReopen) {
  ResidualRecord odd = make_residual("90001", 12, 3.141592653589793, "jump-pending");
  odd.epoch = astro::Epoch::from_tai_ns(kBaseTaiNs + 987654321);  // odd nanoseconds
  odd.previous_epoch = astro::Epoch::from_tai_ns(kBaseTaiNs - 123456789);
  odd.comparison = "post-jump";
  odd.test = "tle";
  odd.threshold_sigma = 0.0;  // a test without a chi-square threshold
  odd.position_residual_m = 1.0 / 3.0;
  odd.velocity_residual_mps = 2.0e-7;
  // A singular residual covariance makes the distance infinite (maneuver/jump_test.cpp): kept.
  ResidualRecord singular = make_residual("90001", 24, std::numeric_limits<double>::infinity());
  {
    auto store = open();
    store->commit({{}, {}, {}, {odd, singular, make_residual("90002", 18, 1.5)}});
  }
  auto store = open();
  const auto loaded = store->residuals("90001", std::nullopt, std::nullopt, 0);
  ASSERT_EQ(loaded.size(), 2u);
  const auto& a = loaded[0];
  EXPECT_EQ(a.object_id, odd.object_id);
  EXPECT_EQ(a.epoch, odd.epoch);
  EXPECT_EQ(a.previous_epoch, odd.previous_epoch);
  EXPECT_EQ(a.comparison, "post-jump");
  EXPECT_EQ(a.test, "tle");
  EXPECT_EQ(a.distance_sigma, odd.distance_sigma);  // bit for bit
  EXPECT_EQ(a.threshold_sigma, 0.0);
  EXPECT_EQ(a.position_residual_m, odd.position_residual_m);
  EXPECT_EQ(a.velocity_residual_mps, odd.velocity_residual_mps);
  EXPECT_EQ(a.verdict, "jump-pending");
  EXPECT_TRUE(std::isinf(loaded[1].distance_sigma));
  EXPECT_GT(loaded[1].distance_sigma, 0.0);
  EXPECT_EQ(store->residuals("90002", std::nullopt, std::nullopt, 0).size(), 1u);
  EXPECT_TRUE(store->residuals("nobody", std::nullopt, std::nullopt, 0).empty());
}

TEST_P(StoreContract, ResidualsOrderByEpochAndLimitKeepsTheNewest) {
  auto store = open();
  // Committed out of order, over two batches; two comparisons at one epoch (a confirming OD is
  // tested against the jump and against the old track).
  store->commit({{}, {}, {}, {make_residual("90001", 30, 3.0), make_residual("90001", 6, 1.0)}});
  ResidualRecord old_track = make_residual("90001", 18, 2.5, "maneuver-confirmed");
  old_track.comparison = "old-track";
  old_track.previous_epoch = at_hours(6);
  store->commit(
      {{}, {}, {}, {make_residual("90001", 18, 2.0), old_track, make_residual("90001", 12, 1.5)}});
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, std::nullopt, 0)),
            (std::vector<double>{1.0, 1.5, 2.5, 2.0, 3.0}));  // epoch, then previous_epoch
  // limit: the most recent ones, still oldest first.
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, std::nullopt, 2)),
            (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, std::nullopt, 100)).size(), 5u);
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, std::nullopt,
                                          std::numeric_limits<std::size_t>::max()))
                .size(),
            5u);
}

TEST_P(StoreContract, ResidualsSinceAndUntilAreInclusiveOnEpoch) {
  auto store = open();
  StoreBatch batch;
  for (int i = 1; i <= 5; ++i) {
    batch.residuals.push_back(make_residual("90001", 6.0 * i, i));
  }
  store->commit(batch);
  EXPECT_EQ(distances_of(store->residuals("90001", at_hours(12), std::nullopt, 0)),
            (std::vector<double>{2, 3, 4, 5}));
  EXPECT_EQ(distances_of(store->residuals(
                "90001", astro::Epoch::from_tai_ns(at_hours(12).tai_ns() + 1), std::nullopt, 0)),
            (std::vector<double>{3, 4, 5}));
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, at_hours(18), 0)),
            (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(distances_of(store->residuals("90001", at_hours(12), at_hours(24), 0)),
            (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(distances_of(store->residuals("90001", at_hours(12), at_hours(24), 1)),
            (std::vector<double>{4}));
  EXPECT_TRUE(store->residuals("90001", at_hours(31), std::nullopt, 0).empty());
}

TEST_P(StoreContract, ReplayedResidualsUpsertByTheirKey) {
  auto store = open();
  const StoreBatch batch{
      {},
      {},
      {},
      {make_residual("90001", 6, 1.0), make_residual("90001", 12, 9.0, "jump-pending")}};
  store->commit(batch);
  store->commit(batch);  // a replay of the same input
  // The same pair decided again later (a restarted daemon re-reading its last input): one row,
  // the latest values.
  store->commit({{}, {}, {}, {make_residual("90001", 12, 9.5, "maneuver-confirmed")}});
  const auto loaded = store->residuals("90001", std::nullopt, std::nullopt, 0);
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[1].distance_sigma, 9.5);
  EXPECT_EQ(loaded[1].verdict, "maneuver-confirmed");
  EXPECT_EQ(loaded[1].position_residual_m, 125.5 * 9.5);
}

TEST_P(StoreContract, ReportSummariesCountPerObjectInOneQuery) {
  auto store = open();
  store->commit({{make_report("a1", "90001", 1, "impulsive-1", 0.1),
                  make_report("a2", "90001", 5, "impulsive-1", 0.2),
                  make_report("b1", "90002", 3, "impulsive-1", 0.3)},
                 {},
                 {}});
  const auto summaries = store->report_summaries();
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0].object_id, "90001");
  EXPECT_EQ(summaries[0].report_count, 2u);
  EXPECT_EQ(summaries[0].last_detected_after, at_hours(5));
  EXPECT_EQ(summaries[1].object_id, "90002");
  EXPECT_EQ(summaries[1].report_count, 1u);
  EXPECT_EQ(summaries[1].last_detected_after, at_hours(3));
}

TEST_P(StoreContract, ADatabaseOfThePreviousReleaseMigratesAndKeepsItsData) {
  {
    auto store = open();
    store->commit({{make_report("old", "90001", 1, "impulsive-1", 0.5)}, {}, {}});
  }
  downgrade_to_previous_release();
  if (HasFatalFailure()) {
    return;
  }
  auto store = open();
  EXPECT_EQ(store->schema_version(), 3);
  EXPECT_EQ(ids_of(store->query_reports({})), std::vector<std::string>{"old"});
  store->commit({{}, {}, {}, {make_residual("90001", 6, 1.25)}});
  EXPECT_EQ(distances_of(store->residuals("90001", std::nullopt, std::nullopt, 0)),
            std::vector<double>{1.25});
}

// A batch that fails anywhere writes nothing; what was there before stays.
class StoreRollback : public StoreContract {
 protected:
  void SetUp() override {
    StoreContract::SetUp();
    if (IsSkipped() || HasFatalFailure()) {
      return;
    }
    store_ = open();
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
    batch.residuals = {make_residual("90002", 2, 0.5)};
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
    EXPECT_TRUE(store_->residuals("90002", std::nullopt, std::nullopt, 0).empty());
    // The store is still usable: a good batch then goes through whole.
    store_->commit(good_batch());
    EXPECT_EQ(ids_of(store_->query_reports({})), (std::vector<std::string>{"kept", "new"}));
    EXPECT_EQ(store_->track("90001")->accepted_count, 6u);
    EXPECT_EQ(store_->events(std::nullopt, 0).size(), 3u);
    EXPECT_EQ(store_->residuals("90002", std::nullopt, std::nullopt, 0).size(), 1u);
  }

  std::unique_ptr<Store> store_;
  StoreBatch before_;
};

TEST_P(StoreRollback, EventWithoutKindUndoesReportsAndTracksBeforeIt) {
  StoreBatch bad = good_batch();
  bad.events.back().kind.clear();  // the very last row of the batch violates a CHECK
  expect_rolled_back(bad, check_violation());
}

TEST_P(StoreRollback, ReportWithEmptyIdUndoesTheOthers) {
  StoreBatch bad = good_batch();
  bad.reports.push_back(make_report("", "90003", 4, "impulsive-1", 1.0));
  expect_rolled_back(bad, check_violation());
}

TEST_P(StoreRollback, NonFiniteDeltaVIsRefused) {
  StoreBatch bad = good_batch();
  bad.reports.push_back(
      make_report("nan", "90003", 4, "impulsive-1", std::numeric_limits<double>::quiet_NaN()));
  expect_rolled_back(bad, "report_id 'nan'");
}

TEST_P(StoreRollback, DetectedAfterBeforeDetectedBeforeIsRefused) {
  StoreBatch bad = good_batch();
  auto backwards = make_report("backwards", "90003", 4, "impulsive-1", 1.0);
  std::swap(backwards.detected_before, backwards.detected_after);
  bad.reports.push_back(backwards);
  expect_rolled_back(bad, check_violation());
}

TEST_P(StoreRollback, TrackHoldingAnotherObjectsOdIsRefused) {
  StoreBatch bad = good_batch();
  TrackRecord crossed;
  crossed.object_id = "90005";
  crossed.last_od = make_state("90006", at_hours(2));
  bad.tracks.push_back(crossed);
  expect_rolled_back(bad, "'90006'");
}

TEST_P(StoreRollback, ResidualWithoutObjectIdIsRefused) {
  StoreBatch bad = good_batch();
  bad.residuals.push_back(make_residual("", 3, 1.0));
  expect_rolled_back(bad, "empty object_id");
}

TEST_P(StoreRollback, ResidualWithNaNDistanceIsRefused) {
  StoreBatch bad = good_batch();
  bad.residuals.push_back(make_residual("90003", 3, std::numeric_limits<double>::quiet_NaN()));
  expect_rolled_back(bad, "distance_sigma is NaN");
}

TEST_P(StoreRollback, ResidualWithNegativeNormIsRefused) {
  StoreBatch bad = good_batch();
  auto negative = make_residual("90003", 3, 1.0);
  negative.position_residual_m = -1.0;
  bad.residuals.push_back(negative);
  expect_rolled_back(bad, "position_residual_m is negative");
}

// One batch may hold the same key more than once (argusd's committer merges the batches of
// consecutive pipeline steps): what stays is the last record of each key, as if they had been
// upserted one by one, and every event is appended.
TEST_P(StoreContract, ABatchWithAKeyTwiceKeepsItsLastRecord) {
  auto store = open();
  StoreBatch batch;
  batch.reports = {make_report("r1", "90001", 2, "impulsive-1", 0.5),
                   make_report("r2", "90002", 2, "impulsive-1", 0.7),
                   make_report("r1", "90001", 2, "impulsive-2", 0.9)};
  TrackRecord first;
  first.object_id = "90001";
  first.last_od = make_state("90001", at_hours(1));
  first.accepted_count = 1;
  TrackRecord second = first;
  second.last_od = make_state("90001", at_hours(7));
  second.accepted_count = 2;
  second.pending_epoch = at_hours(7);
  batch.tracks = {first, second};
  batch.residuals = {make_residual("90001", 12, 9.0, "jump-pending"),
                     make_residual("90001", 12, 9.5, "maneuver-confirmed")};
  store->commit(batch);
  const auto reports = store->query_reports({});
  ASSERT_EQ(ids_of(reports), (std::vector<std::string>{"r1", "r2"}));
  EXPECT_EQ(reports[0].model, "impulsive-2");
  EXPECT_EQ(reports[0].dv_total_mps, 0.9);
  const auto track = store->track("90001");
  ASSERT_TRUE(track);
  EXPECT_EQ(track->accepted_count, 2u);
  EXPECT_EQ(track->last_od.state.epoch, at_hours(7));
  EXPECT_EQ(track->pending_epoch, at_hours(7));
  const auto residuals = store->residuals("90001", std::nullopt, std::nullopt, 0);
  ASSERT_EQ(residuals.size(), 1u);
  EXPECT_EQ(residuals[0].verdict, "maneuver-confirmed");
  EXPECT_EQ(residuals[0].distance_sigma, 9.5);
}

// Texts that mean something to the encodings between Argus and the database (quotes,
// backslashes, braces, commas, the word NULL, non-ASCII, control characters) come back as they
// went in, and 500 events of one batch keep their order.
TEST_P(StoreContract, AwkwardTextsAndManyEventsRoundTrip) {
  const std::vector<std::string> texts = {"say \"NULL\"",
                                          "NULL",
                                          "{a,b}",
                                          "back\\slash\\",
                                          "",
                                          " ",
                                          "tab\there\nnewline",
                                          "\xCE\xB1\xCE\xB2 \xE2\x86\x92 \xF0\x9F\x9B\xB0",
                                          "comma, then \"quote\", then {brace}"};
  StoreBatch batch;
  for (std::size_t i = 0; i < 500; ++i) {
    io::TrackEvent e;
    e.object_id = "9000" + std::to_string(i % 3);
    e.kind = "rejected";
    e.reason = texts[i % texts.size()];
    e.detail = std::to_string(i) + " " + texts[(i + 1) % texts.size()];
    e.source = texts[(i + 2) % texts.size()];
    batch.events.push_back(e);
  }
  TrackRecord track;
  track.object_id = "obj \"quoted\" {1,2} \\";
  track.last_od = make_state(track.object_id, at_hours(1));
  track.last_od.source = texts[0] + texts[3];
  track.pipeline_state_json = R"({"note":"a \"b\" \\ {c,d}","n":[1,2]})";
  track.pipeline_state_version = 3;
  batch.tracks = {track};
  batch.reports = {
      make_report("id \"with\" {braces}, NULL", track.object_id, 2, "impulsive-1", 0.25)};
  {
    auto store = open();
    store->commit(batch);
  }
  auto store = open();
  const auto events = store->events(std::nullopt, 0);
  ASSERT_EQ(events.size(), 500u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].object_id, batch.events[i].object_id) << i;
    EXPECT_EQ(events[i].reason, batch.events[i].reason) << i;
    EXPECT_EQ(events[i].detail, batch.events[i].detail) << i;
    EXPECT_EQ(events[i].source, batch.events[i].source) << i;
  }
  const auto stored = store->track(track.object_id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->pipeline_state_json, track.pipeline_state_json);
  EXPECT_EQ(stored->pipeline_state_version, 3);
  EXPECT_EQ(stored->last_od.source, track.last_od.source);
  const auto report = store->report(batch.reports[0].report_id);
  ASSERT_TRUE(report);
  EXPECT_EQ(io::report_to_json(*report), io::report_to_json(batch.reports[0]));
}

TEST_P(StoreContract, EmptyBatchTouchesNothing) {
  auto store = open();
  store->commit({});
  EXPECT_TRUE(store->query_reports({}).empty());
  EXPECT_TRUE(store->tracks().empty());
  EXPECT_TRUE(store->events(std::nullopt, 0).empty());
  EXPECT_TRUE(store->report_summaries().empty());
}

TEST_P(StoreContract, QueriesWhileCommittingSeeWholeBatches) {
  // The daemon's HTTP thread reads while the pipeline writes through the same Store. Each batch
  // holds kPerBatch reports, so a reader that ever saw a partial batch would see a count that is
  // not a multiple of kPerBatch; and counts never go down.
  auto store = open();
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

const auto kBackends = ::testing::Values(std::string("sqlite"), std::string("postgresql"));
std::string backend_name(const ::testing::TestParamInfo<std::string>& info) {
  return info.param;
}
INSTANTIATE_TEST_SUITE_P(Backends, StoreContract, kBackends, backend_name);
INSTANTIATE_TEST_SUITE_P(Backends, StoreQuery, kBackends, backend_name);
INSTANTIATE_TEST_SUITE_P(Backends, StoreRollback, kBackends, backend_name);

}  // namespace
}  // namespace argus::store
