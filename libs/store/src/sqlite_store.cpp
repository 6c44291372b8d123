#include "sqlite_store.hpp"

#include <algorithm>
#include <limits>
#include <mutex>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "residual_checks.hpp"
#include "sqlite_handle.hpp"
#include "sqlite_migrations.hpp"

namespace argus::store::detail {

namespace {

// Compact JSON text for a column. Invalid UTF-8 (a mangled `source` or `detail` from an input
// file) is replaced by U+FFFD rather than failing the whole batch: the record itself is sound.
std::string to_column_json(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::int64_t to_sql_count(std::uint64_t count, const std::string& what) {
  if (count > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    throw StoreError(what + ": count " + std::to_string(count) + " exceeds a SQLite integer");
  }
  return static_cast<std::int64_t>(count);
}

std::int64_t to_sql_limit(std::size_t limit) {
  return static_cast<std::int64_t>(
      std::min<std::uint64_t>(limit, std::numeric_limits<std::int64_t>::max()));
}

constexpr std::string_view kUpsertReport = R"sql(
INSERT INTO reports (report_id, object_id, detected_before_tai_ns, detected_after_tai_ns, model,
                     dv_total_mps, confirmed, report_json)
VALUES (:report_id, :object_id, :detected_before_tai_ns, :detected_after_tai_ns, :model,
        :dv_total_mps, :confirmed, :report_json)
ON CONFLICT (report_id) DO UPDATE SET
  object_id = excluded.object_id,
  detected_before_tai_ns = excluded.detected_before_tai_ns,
  detected_after_tai_ns = excluded.detected_after_tai_ns,
  model = excluded.model,
  dv_total_mps = excluded.dv_total_mps,
  confirmed = excluded.confirmed,
  report_json = excluded.report_json
)sql";

// updated_at is the wall-clock (UTC) time of the write, for operators; nothing computes on it.
constexpr std::string_view kUpsertTrack = R"sql(
INSERT INTO tracks (object_id, last_od_json, accepted_count, pipeline_state_json, updated_at,
                    pipeline_state_version, pending_epoch_tai_ns)
VALUES (:object_id, :last_od_json, :accepted_count, :pipeline_state_json,
        strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), :pipeline_state_version, :pending_epoch_tai_ns)
ON CONFLICT (object_id) DO UPDATE SET
  last_od_json = excluded.last_od_json,
  accepted_count = excluded.accepted_count,
  pipeline_state_json = excluded.pipeline_state_json,
  updated_at = excluded.updated_at,
  pipeline_state_version = excluded.pipeline_state_version,
  pending_epoch_tai_ns = excluded.pending_epoch_tai_ns
)sql";

constexpr std::string_view kInsertEvent = R"sql(
INSERT INTO events (object_id, epoch_tai_ns, kind, reason, detail, source, json)
VALUES (:object_id, :epoch_tai_ns, :kind, :reason, :detail, :source, :json)
)sql";

constexpr std::string_view kUpsertResidual = R"sql(
INSERT INTO residuals (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test,
                       distance_sigma, threshold_sigma, position_residual_m,
                       velocity_residual_mps, verdict)
VALUES (:object_id, :epoch_tai_ns, :previous_epoch_tai_ns, :comparison, :test, :distance_sigma,
        :threshold_sigma, :position_residual_m, :velocity_residual_mps, :verdict)
ON CONFLICT (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison) DO UPDATE SET
  test = excluded.test,
  distance_sigma = excluded.distance_sigma,
  threshold_sigma = excluded.threshold_sigma,
  position_residual_m = excluded.position_residual_m,
  velocity_residual_mps = excluded.velocity_residual_mps,
  verdict = excluded.verdict
)sql";

class SqliteStore final : public Store {
 public:
  explicit SqliteStore(const std::string& path) : db_(path) {
    sqlite3_busy_timeout(db_.handle(), kBusyTimeoutMs);
    // Foreign keys are off by default in SQLite, per connection; later migrations may add them.
    db_.exec("PRAGMA foreign_keys = ON", "enable foreign keys");
    if (db_.query_int64("PRAGMA foreign_keys", "read foreign_keys") != 1) {
      throw StoreError("sqlite store " + db_.path() + ": foreign keys could not be enabled");
    }
    // WAL: readers (the HTTP thread of another process, `argus query`) never block the writer.
    // An in-memory database has no WAL and answers "memory"; a file must get WAL.
    const auto mode = db_.query_text("PRAGMA journal_mode = WAL", "set journal_mode=WAL");
    if (path != ":memory:" && mode != "wal") {
      throw StoreError("sqlite store " + db_.path() + ": journal_mode=WAL refused (got '" +
                       mode.value_or("") +
                       "'); is the file on a filesystem without shared "
                       "memory (e.g. NFS)?");
    }
    // FULL: in WAL mode the WAL is fsync'ed at every commit, so a commit() that returned
    // survives a power loss (NORMAL would only guarantee consistency, not durability).
    // https://sqlite.org/pragma.html#pragma_synchronous
    db_.exec("PRAGMA synchronous = FULL", "set synchronous=FULL");
    if (db_.query_int64("PRAGMA synchronous", "read synchronous") != 2) {
      throw StoreError("sqlite store " + db_.path() + ": synchronous=FULL refused");
    }
    migrate(db_, sqlite_migrations());
  }

  void commit(const StoreBatch& batch) override {
    if (batch.empty()) {
      return;
    }
    const std::lock_guard lock(mutex_);
    try {
      Transaction transaction(db_, "commit");
      write_reports(batch.reports);
      write_tracks(batch.tracks);
      write_events(batch.events);
      write_residuals(batch.residuals);
      transaction.commit();
    } catch (const StoreError&) {
      throw;
    } catch (const std::exception& e) {  // a codec failure: the transaction is already gone
      throw StoreError("sqlite store " + db_.path() + ": commit: " + e.what());
    }
  }

  std::vector<io::ManeuverReport> query_reports(const ReportQuery& query) override {
    // Every filter is a bound parameter; only the fixed clause texts below enter the SQL.
    std::string sql = "SELECT report_id, report_json FROM reports WHERE 1 = 1";
    if (query.object_id) {
      sql += " AND object_id = :object_id";
    }
    if (query.since) {
      sql += " AND detected_after_tai_ns >= :since_tai_ns";
    }
    if (query.until) {
      sql += " AND detected_after_tai_ns <= :until_tai_ns";
    }
    if (query.model) {
      sql += " AND model = :model";
    }
    if (query.min_dv_mps) {
      sql += " AND dv_total_mps >= :min_dv_mps";
    }
    sql += " ORDER BY detected_after_tai_ns, report_id";
    if (query.limit > 0) {
      sql += " LIMIT :limit";
    }

    const std::lock_guard lock(mutex_);
    Statement select(db_, sql, "query reports");
    if (query.object_id) {
      select.bind(":object_id", *query.object_id);
    }
    if (query.since) {
      select.bind(":since_tai_ns", query.since->tai_ns());
    }
    if (query.until) {
      select.bind(":until_tai_ns", query.until->tai_ns());
    }
    if (query.model) {
      select.bind(":model", *query.model);
    }
    if (query.min_dv_mps) {
      select.bind(":min_dv_mps", *query.min_dv_mps);
    }
    if (query.limit > 0) {
      select.bind(":limit", to_sql_limit(query.limit));
    }
    std::vector<io::ManeuverReport> reports;
    while (select.step()) {
      reports.push_back(decode_report(select.column_text(0), select.column_text(1)));
    }
    return reports;
  }

  std::optional<io::ManeuverReport> report(const std::string& report_id) override {
    const std::lock_guard lock(mutex_);
    Statement select(db_, "SELECT report_json FROM reports WHERE report_id = :report_id",
                     "read report");
    select.bind(":report_id", report_id);
    if (!select.step()) {
      return std::nullopt;
    }
    return decode_report(report_id, select.column_text(0));
  }

  std::optional<TrackRecord> track(const std::string& object_id) override {
    const std::lock_guard lock(mutex_);
    Statement select(
        db_,
        "SELECT object_id, last_od_json, accepted_count, pipeline_state_json, "
        "pipeline_state_version, pending_epoch_tai_ns FROM tracks WHERE object_id = :object_id",
        "read track");
    select.bind(":object_id", object_id);
    if (!select.step()) {
      return std::nullopt;
    }
    return decode_track(select);
  }

  std::vector<TrackRecord> tracks() override {
    const std::lock_guard lock(mutex_);
    Statement select(db_,
                     "SELECT object_id, last_od_json, accepted_count, pipeline_state_json, "
                     "pipeline_state_version, pending_epoch_tai_ns FROM tracks ORDER BY object_id",
                     "read tracks");
    std::vector<TrackRecord> result;
    while (select.step()) {
      result.push_back(decode_track(select));
    }
    return result;
  }

  std::vector<io::TrackEvent> events(const std::optional<std::string>& object_id,
                                     std::size_t limit) override {
    // The newest `limit` (id DESC), then put back in append order.
    std::string inner =
        "SELECT id, object_id, epoch_tai_ns, kind, reason, detail, source FROM events";
    if (object_id) {
      inner += " WHERE object_id = :object_id";
    }
    inner += " ORDER BY id DESC";
    if (limit > 0) {
      inner += " LIMIT :limit";
    }
    const std::string sql = "SELECT * FROM (" + inner + ") ORDER BY id ASC";

    const std::lock_guard lock(mutex_);
    Statement select(db_, sql, "read events");
    if (object_id) {
      select.bind(":object_id", *object_id);
    }
    if (limit > 0) {
      select.bind(":limit", to_sql_limit(limit));
    }
    std::vector<io::TrackEvent> result;
    while (select.step()) {
      // Read from the columns, not the JSON: they hold the epoch to the nanosecond.
      io::TrackEvent event;
      event.object_id = select.column_text(1);
      if (!select.column_is_null(2)) {
        event.epoch = astro::Epoch::from_tai_ns(select.column_int64(2));
      }
      event.kind = select.column_text(3);
      event.reason = select.column_text(4);
      event.detail = select.column_text(5);
      event.source = select.column_text(6);
      result.push_back(std::move(event));
    }
    return result;
  }

  std::vector<ResidualRecord> residuals(const std::string& object_id,
                                        std::optional<astro::Epoch> since,
                                        std::optional<astro::Epoch> until,
                                        std::size_t limit) override {
    // The newest `limit` (by key, descending), then put back in epoch order.
    std::string inner =
        "SELECT object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test, "
        "distance_sigma, threshold_sigma, position_residual_m, velocity_residual_mps, verdict "
        "FROM residuals WHERE object_id = :object_id";
    if (since) {
      inner += " AND epoch_tai_ns >= :since_tai_ns";
    }
    if (until) {
      inner += " AND epoch_tai_ns <= :until_tai_ns";
    }
    inner += " ORDER BY epoch_tai_ns DESC, previous_epoch_tai_ns DESC, comparison DESC";
    if (limit > 0) {
      inner += " LIMIT :limit";
    }
    const std::string sql =
        "SELECT * FROM (" + inner + ") ORDER BY epoch_tai_ns, previous_epoch_tai_ns, comparison";

    const std::lock_guard lock(mutex_);
    Statement select(db_, sql, "read residuals");
    select.bind(":object_id", object_id);
    if (since) {
      select.bind(":since_tai_ns", since->tai_ns());
    }
    if (until) {
      select.bind(":until_tai_ns", until->tai_ns());
    }
    if (limit > 0) {
      select.bind(":limit", to_sql_limit(limit));
    }
    std::vector<ResidualRecord> result;
    while (select.step()) {
      ResidualRecord r;
      r.object_id = select.column_text(0);
      r.epoch = astro::Epoch::from_tai_ns(select.column_int64(1));
      r.previous_epoch = astro::Epoch::from_tai_ns(select.column_int64(2));
      r.comparison = select.column_text(3);
      r.test = select.column_text(4);
      r.distance_sigma = select.column_double(5);
      r.threshold_sigma = select.column_double(6);
      r.position_residual_m = select.column_double(7);
      r.velocity_residual_mps = select.column_double(8);
      r.verdict = select.column_text(9);
      result.push_back(std::move(r));
    }
    return result;
  }

  std::vector<ObjectReportSummary> report_summaries() override {
    const std::lock_guard lock(mutex_);
    // One pass over the reports_by_object index.
    Statement select(db_,
                     "SELECT object_id, count(*), max(detected_after_tai_ns) FROM reports "
                     "GROUP BY object_id ORDER BY object_id",
                     "summarise reports");
    std::vector<ObjectReportSummary> result;
    while (select.step()) {
      ObjectReportSummary summary;
      summary.object_id = select.column_text(0);
      summary.report_count = static_cast<std::uint64_t>(select.column_int64(1));
      summary.last_detected_after = astro::Epoch::from_tai_ns(select.column_int64(2));
      result.push_back(std::move(summary));
    }
    return result;
  }

  int schema_version() override {
    const std::lock_guard lock(mutex_);
    return read_schema_version(db_);
  }

 private:
  void write_reports(const std::vector<io::ManeuverReport>& reports) {
    if (reports.empty()) {
      return;
    }
    Statement upsert(db_, kUpsertReport, "commit: upsert report");
    for (const io::ManeuverReport& r : reports) {
      write_record("report_id '" + r.report_id + "'", [&] {
        upsert.bind(":report_id", r.report_id);
        upsert.bind(":object_id", r.object_id);
        upsert.bind(":detected_before_tai_ns", r.detected_before.tai_ns());
        upsert.bind(":detected_after_tai_ns", r.detected_after.tai_ns());
        upsert.bind(":model", r.model);
        upsert.bind(":dv_total_mps", r.dv_total_mps);
        upsert.bind(":confirmed", std::int64_t{r.confirmed ? 1 : 0});
        // The line codec, not the DOM: it writes the exact decimal of every double (bit-exact
        // round trip, libs/io/report_jsonl.hpp).
        upsert.bind(":report_json", io::format_report_line(r));
        upsert.run();
      });
    }
  }

  void write_tracks(const std::vector<TrackRecord>& tracks) {
    if (tracks.empty()) {
      return;
    }
    Statement upsert(db_, kUpsertTrack, "commit: upsert track");
    for (const TrackRecord& t : tracks) {
      write_record("object_id '" + t.object_id + "'", [&] {
        if (t.last_od.object_id != t.object_id) {
          throw StoreError("sqlite store " + db_.path() + ": commit: track '" + t.object_id +
                           "' holds an OD of object '" + t.last_od.object_id + "'");
        }
        upsert.bind(":object_id", t.object_id);
        upsert.bind(":last_od_json", io::format_state_line(t.last_od));
        upsert.bind(":accepted_count",
                    to_sql_count(t.accepted_count, "sqlite store " + db_.path() +
                                                       ": commit: track '" + t.object_id + "'"));
        upsert.bind(":pipeline_state_json", t.pipeline_state_json);
        if (t.pipeline_state_version < 0) {
          throw StoreError("sqlite store " + db_.path() + ": commit: track '" + t.object_id +
                           "': negative pipeline_state_version");
        }
        upsert.bind(":pipeline_state_version", std::int64_t{t.pipeline_state_version});
        if (t.pending_epoch) {
          upsert.bind(":pending_epoch_tai_ns", t.pending_epoch->tai_ns());
        } else {
          upsert.bind_null(":pending_epoch_tai_ns");
        }
        upsert.run();
      });
    }
  }

  void write_events(const std::vector<io::TrackEvent>& events) {
    if (events.empty()) {
      return;
    }
    Statement insert(db_, kInsertEvent, "commit: append event");
    for (const io::TrackEvent& e : events) {
      write_record("event '" + e.kind + "' of object '" + e.object_id + "'", [&] {
        insert.bind(":object_id", e.object_id);
        if (e.epoch) {
          insert.bind(":epoch_tai_ns", e.epoch->tai_ns());
        } else {
          insert.bind_null(":epoch_tai_ns");
        }
        insert.bind(":kind", e.kind);
        insert.bind(":reason", e.reason);
        insert.bind(":detail", e.detail);
        insert.bind(":source", e.source);
        insert.bind(":json", to_column_json(io::event_to_json(e)));
        insert.run();
      });
    }
  }

  void write_residuals(const std::vector<ResidualRecord>& residuals) {
    if (residuals.empty()) {
      return;
    }
    Statement upsert(db_, kUpsertResidual, "commit: upsert residual");
    for (const ResidualRecord& r : residuals) {
      write_record("residual of object '" + r.object_id + "' at " + r.epoch.to_utc_iso(), [&] {
        if (const auto why = residual_refusal(r)) {
          throw StoreError("sqlite store " + db_.path() + ": commit: " + *why);
        }
        upsert.bind(":object_id", r.object_id);
        upsert.bind(":epoch_tai_ns", r.epoch.tai_ns());
        upsert.bind(":previous_epoch_tai_ns", r.previous_epoch.tai_ns());
        upsert.bind(":comparison", r.comparison);
        upsert.bind(":test", r.test);
        upsert.bind(":distance_sigma", r.distance_sigma);
        upsert.bind(":threshold_sigma", r.threshold_sigma);
        upsert.bind(":position_residual_m", r.position_residual_m);
        upsert.bind(":velocity_residual_mps", r.velocity_residual_mps);
        upsert.bind(":verdict", r.verdict);
        upsert.run();
      });
    }
  }

  // Runs `write` (bind one record, run the statement), adding which record it was to any error.
  template <typename Write>
  void write_record(const std::string& record, Write&& write) {
    try {
      write();
    } catch (const StoreError& e) {
      throw StoreError(std::string(e.what()) + " [" + record + "]");
    } catch (const std::exception& e) {  // from a codec
      throw StoreError("sqlite store " + db_.path() + ": commit: encode: " + e.what() + " [" +
                       record + "]");
    }
  }

  io::ManeuverReport decode_report(const std::string& report_id, const std::string& text) const {
    try {
      return io::parse_report_line(text);
    } catch (const std::exception& e) {
      throw StoreError("sqlite store " + db_.path() + ": report '" + report_id +
                       "': stored JSON unreadable: " + e.what());
    }
  }

  TrackRecord decode_track(const Statement& row) const {
    TrackRecord track;
    track.object_id = row.column_text(0);
    try {
      track.last_od = io::parse_state_line(row.column_text(1));
      track.pipeline_state_json = row.column_text(3);
    } catch (const std::exception& e) {
      throw StoreError("sqlite store " + db_.path() + ": track '" + track.object_id +
                       "': stored JSON unreadable: " + e.what());
    }
    track.accepted_count = static_cast<std::uint64_t>(row.column_int64(2));
    track.pipeline_state_version = static_cast<int>(row.column_int64(4));
    if (!row.column_is_null(5)) {
      track.pending_epoch = astro::Epoch::from_tai_ns(row.column_int64(5));
    }
    return track;
  }

  std::mutex mutex_;  // guards db_: one SQLite connection, used by one thread at a time
  Database db_;
};

}  // namespace

std::unique_ptr<Store> open_sqlite_store(const std::string& path) {
  return std::make_unique<SqliteStore>(path);
}

}  // namespace argus::store::detail

namespace argus::store {

int latest_sqlite_schema_version() {
  return detail::sqlite_migrations().back().version;
}

}  // namespace argus::store
