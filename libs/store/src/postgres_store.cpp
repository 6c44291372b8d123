#include "postgres_store.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <mutex>
#include <pqxx/pqxx>
#include <random>
#include <thread>
#include <tuple>
#include <unordered_set>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "migration.hpp"
#include "residual_checks.hpp"

namespace argus::store::detail {

namespace {

// Version 1: the same three tables as the SQLite schema (sqlite_migrations.cpp), in PostgreSQL
// types, plus the commit log that makes a retried commit exactly-once (see commit()).
//
// The JSON columns hold the contract text exactly as the line codecs wrote it (TEXT, not JSONB:
// JSONB would re-order members and re-print numbers, and the report must read back bit-exact).
// Unlike SQLite, PostgreSQL's double precision holds NaN and infinities and orders NaN above
// every number, so the dv check names them.
constexpr std::string_view kSchemaV1 = R"sql(
CREATE TABLE reports (
  report_id              text             NOT NULL PRIMARY KEY CHECK (length(report_id) > 0),
  object_id              text             NOT NULL CHECK (length(object_id) > 0),
  detected_before_tai_ns bigint           NOT NULL,
  detected_after_tai_ns  bigint           NOT NULL
                         CHECK (detected_after_tai_ns >= detected_before_tai_ns),
  model                  text             NOT NULL CHECK (length(model) > 0),
  dv_total_mps           double precision NOT NULL
                         CHECK (dv_total_mps >= 0 AND dv_total_mps < 'Infinity'),
  confirmed              boolean          NOT NULL,
  report_json            text             NOT NULL
);
CREATE INDEX reports_by_object ON reports (object_id, detected_after_tai_ns);
CREATE INDEX reports_by_detected_after ON reports (detected_after_tai_ns, report_id);

CREATE TABLE tracks (
  object_id           text        NOT NULL PRIMARY KEY CHECK (length(object_id) > 0),
  last_od_json        text        NOT NULL,
  accepted_count      bigint      NOT NULL CHECK (accepted_count >= 0),
  pipeline_state_json text        NOT NULL,
  updated_at          timestamptz NOT NULL DEFAULT now(),
  -- The layout of pipeline_state_json, and the epoch of a jump waiting for confirmation (NULL:
  -- none), as in SQLite schema version 2.
  pipeline_state_version integer  NOT NULL DEFAULT 0 CHECK (pipeline_state_version >= 0),
  pending_epoch_tai_ns   bigint
);

CREATE TABLE events (
  id           bigserial PRIMARY KEY,
  object_id    text   NOT NULL,
  epoch_tai_ns bigint,
  kind         text   NOT NULL CHECK (length(kind) > 0),
  reason       text   NOT NULL,
  detail       text   NOT NULL,
  source       text   NOT NULL,
  json         text   NOT NULL
);
CREATE INDEX events_by_object ON events (object_id, id);

CREATE TABLE commit_log (
  token        text        NOT NULL PRIMARY KEY,
  committed_at timestamptz NOT NULL DEFAULT now()
);
CREATE INDEX commit_log_by_time ON commit_log (committed_at);
)sql";

// Version 2: nothing to change (version 1 already has the track columns SQLite added in its
// version 2); a recorded no-op step so that both backends count versions alike from here on.
constexpr std::string_view kSchemaV2 = R"sql(
COMMENT ON TABLE tracks IS 'pipeline_state_version and pending_epoch_tai_ns: since version 1'
)sql";

// Version 3 (issue 7): the residual history, as SQLite schema version 3. double precision holds
// NaN (ordered above every number, so ">= 0" would pass it): the checks name it; +infinity (a
// singular covariance) is kept.
constexpr std::string_view kSchemaV3 = R"sql(
CREATE TABLE residuals (
  object_id             text             NOT NULL CHECK (length(object_id) > 0),
  epoch_tai_ns          bigint           NOT NULL,
  previous_epoch_tai_ns bigint           NOT NULL,
  comparison            text             NOT NULL CHECK (length(comparison) > 0),
  test                  text             NOT NULL,
  distance_sigma        double precision NOT NULL
                        CHECK (distance_sigma >= 0 AND distance_sigma <> 'NaN'),
  threshold_sigma       double precision NOT NULL
                        CHECK (threshold_sigma >= 0 AND threshold_sigma <> 'NaN'),
  position_residual_m   double precision NOT NULL
                        CHECK (position_residual_m >= 0 AND position_residual_m <> 'NaN'),
  velocity_residual_mps double precision NOT NULL
                        CHECK (velocity_residual_mps >= 0 AND velocity_residual_mps <> 'NaN'),
  verdict               text             NOT NULL CHECK (length(verdict) > 0),
  PRIMARY KEY (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison)
);
)sql";

constexpr std::array kMigrations = {
    Migration{1, "create reports, tracks, events and the commit log", kSchemaV1},
    Migration{2, "align version numbers with the SQLite schema", kSchemaV2},
    Migration{3, "residual history", kSchemaV3},
};
static_assert(versions_are_consecutive(kMigrations), "migration versions must be 1, 2, 3...");

// The version table itself is created outside the numbered steps, idempotently.
constexpr std::string_view kCreateVersionTable = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (
  version     integer     NOT NULL PRIMARY KEY,
  description text        NOT NULL,
  applied_at  timestamptz NOT NULL DEFAULT now()
)
)sql";

// Key of the transaction-scoped advisory lock that serialises migrations of one database across
// processes (any constant works; this one spells "argus" in ASCII).
constexpr std::int64_t kMigrationLockKey = 0x6172677573;

// A commit token is kept this long: far longer than any reconnection can take, short enough that
// the log stays small. Pruned every kPruneEveryCommits commits.
constexpr std::string_view kCommitLogRetention = "1 day";
constexpr std::uint64_t kPruneEveryCommits = 10'000;

constexpr const char* kUpsertReport = "upsert_report";
constexpr const char* kUpsertTrack = "upsert_track";
constexpr const char* kInsertEvent = "insert_event";
constexpr const char* kLogCommit = "log_commit";
constexpr const char* kQueryReports = "query_reports";
constexpr const char* kUpsertResidual = "upsert_residual";
constexpr const char* kQueryResiduals = "query_residuals";

// PostgreSQL text is UTF-8 without NUL. Event texts come from hostile inputs (a file line, a
// DDS sample): invalid UTF-8 and NUL bytes are replaced by U+FFFD rather than failing the whole
// batch, as the SQLite store does for its JSON columns.
std::string storable_text(const std::string& text) {
  const std::string json_text =
      nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string valid = nlohmann::json::parse(json_text).get<std::string>();
  std::string out;
  out.reserve(valid.size());
  for (const char c : valid) {
    if (c == '\0') {
      out += "\xEF\xBF\xBD";
    } else {
      out += c;
    }
  }
  return out;
}

// Keys must be stored as they are, or they could not be found again.
void refuse_unstorable_key(const std::string& key, const std::string& what) {
  if (key.find('\0') != std::string::npos || storable_text(key) != key) {
    throw StoreError(what + " contains a NUL byte or invalid UTF-8, which PostgreSQL cannot store");
  }
}

std::string column_json(const nlohmann::json& j) {
  return storable_text(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::int64_t to_sql_count(std::uint64_t count, const std::string& what) {
  if (count > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    throw StoreError(what + ": count " + std::to_string(count) + " exceeds a bigint");
  }
  return static_cast<std::int64_t>(count);
}

// A random 128-bit token, hex: names one commit() call in the commit log.
std::string new_commit_token() {
  thread_local std::mt19937_64 generator{std::random_device{}()};
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int word = 0; word < 2; ++word) {
    std::uint64_t bits = generator();
    for (int i = 0; i < 16; ++i) {
      token += kHex[bits & 0xF];
      bits >>= 4;
    }
  }
  return token;
}

// A nullable text parameter: libpqxx sends a null `const char*` as SQL NULL.
const char* nullable(const std::optional<std::string>& text) {
  return text ? text->c_str() : nullptr;
}

// One column of a multi-row statement: a PostgreSQL array literal (array value input, PostgreSQL
// docs section 8.15.2), every element double-quoted with backslash escapes, NULL unquoted. The
// server casts it to the column's array type ($n::bigint[], ...) and unnest() makes rows of it.
class ArrayParameter {
 public:
  void add(std::string_view text) {
    separate();
    literal_ += '"';
    for (const char c : text) {
      if (c == '"' || c == '\\') {
        literal_ += '\\';
      }
      literal_ += c;
    }
    literal_ += '"';
  }
  void add(std::int64_t value) {
    separate();
    literal_ += std::to_string(value);
  }
  // Shortest text that reads back to the same double (std::to_chars), and PostgreSQL's names
  // for the non-finite values.
  void add(double value) {
    separate();
    if (std::isnan(value)) {
      literal_ += "NaN";
    } else if (std::isinf(value)) {
      literal_ += value > 0 ? "Infinity" : "-Infinity";
    } else {
      std::array<char, 32> buffer{};
      const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
      literal_.append(buffer.data(), result.ptr);
    }
  }
  void add(bool value) {
    separate();
    literal_ += value ? 't' : 'f';
  }
  void add_null() {
    separate();
    literal_ += "NULL";
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::string text() const { return "{" + literal_ + "}"; }

 private:
  void separate() {
    if (size_++ > 0) {
      literal_ += ',';
    }
  }
  std::string literal_;
  std::size_t size_ = 0;
};

// The indices of `records` to upsert, in order: for each key only its last record, which is what
// upserting them one by one would leave (and ON CONFLICT DO UPDATE may not touch a row twice in
// one statement).
template <typename Record, typename Key>
std::vector<std::size_t> last_of_each_key(const std::vector<Record>& records, Key&& key_of) {
  std::vector<std::size_t> kept;
  kept.reserve(records.size());
  std::unordered_set<std::string> seen;
  seen.reserve(records.size());
  for (std::size_t i = records.size(); i-- > 0;) {
    if (seen.insert(key_of(records[i])).second) {
      kept.push_back(i);
    }
  }
  std::reverse(kept.begin(), kept.end());
  return kept;
}

class PostgresStore final : public Store {
 public:
  PostgresStore(std::string url, const PostgresOptions& options)
      : url_(std::move(url)), redacted_url_(redact_store_url(url_)), options_(options) {
    const std::lock_guard lock(mutex_);
    connect();
    migrate();
  }

  void commit(const StoreBatch& batch) override {
    if (batch.empty()) {
      return;
    }
    // Everything that can be refused is checked before the first round trip, so that a refusal
    // is the same StoreError whether or not the server is reachable.
    for (const TrackRecord& t : batch.tracks) {
      if (t.last_od.object_id != t.object_id) {
        fail("commit: track '" + t.object_id + "' holds an OD of object '" + t.last_od.object_id +
             "'");
      }
    }
    for (const ResidualRecord& r : batch.residuals) {
      if (const auto why = residual_refusal(r)) {
        fail("commit: " + *why + " [residual of object '" + r.object_id + "' at " +
             r.epoch.to_utc_iso() + "]");
      }
    }
    // Exactly once across reconnections: the transaction also writes a fresh token to the
    // commit log. If the connection breaks while COMMIT is in flight (libpqxx: in_doubt_error),
    // the outcome is unknown; after reconnecting, the token's presence says whether it landed,
    // and only if it did not is the batch written again. Reports and tracks are upserts anyway;
    // the log keeps events from being appended twice.
    const std::string token = new_commit_token();
    const std::lock_guard lock(mutex_);
    with_reconnect("commit", [&](bool retrying) {
      if (retrying && token_committed(token)) {
        return;
      }
      pqxx::work tx(*connection_);
      write_reports(tx, batch.reports);
      write_tracks(tx, batch.tracks);
      write_events(tx, batch.events);
      write_residuals(tx, batch.residuals);
      tx.exec_prepared0(kLogCommit, token);
      tx.commit();
    });
    if (++commits_since_prune_ >= kPruneEveryCommits) {
      commits_since_prune_ = 0;
      with_reconnect("prune commit log", [&](bool) {
        pqxx::work tx(*connection_);
        tx.exec0("DELETE FROM commit_log WHERE committed_at < now() - interval '" +
                 std::string(kCommitLogRetention) + "'");
        tx.commit();
      });
    }
  }

  std::vector<io::ManeuverReport> query_reports(const ReportQuery& query) override {
    // One prepared statement for every combination of filters: a NULL parameter disables its
    // filter. Every value is bound, nothing is spliced into the SQL.
    const auto text_of = [](const auto& value) {
      return value ? std::optional<std::string>(pqxx::to_string(*value)) : std::nullopt;
    };
    const std::optional<std::string> since =
        query.since ? std::optional<std::string>(std::to_string(query.since->tai_ns()))
                    : std::nullopt;
    const std::optional<std::string> until =
        query.until ? std::optional<std::string>(std::to_string(query.until->tai_ns()))
                    : std::nullopt;
    const std::optional<std::string> min_dv = text_of(query.min_dv_mps);
    const std::optional<std::string> limit =
        query.limit > 0
            ? std::optional<std::string>(std::to_string(std::min<std::uint64_t>(
                  query.limit,
                  static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))))
            : std::nullopt;
    if (query.object_id) {
      refuse_unstorable_key(*query.object_id, "query: object id");
    }
    if (query.model) {
      refuse_unstorable_key(*query.model, "query: model");
    }

    const std::lock_guard lock(mutex_);
    std::vector<io::ManeuverReport> reports;
    with_reconnect("query reports", [&](bool) {
      reports.clear();
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows = tx.exec_prepared(
          kQueryReports, nullable(query.object_id), nullable(since), nullable(until),
          nullable(query.model), nullable(min_dv), nullable(limit));
      for (const auto& row : rows) {
        reports.push_back(decode_report(row[0].c_str(), row[1].c_str()));
      }
    });
    return reports;
  }

  std::optional<io::ManeuverReport> report(const std::string& report_id) override {
    refuse_unstorable_key(report_id, "report id");
    const std::lock_guard lock(mutex_);
    std::optional<io::ManeuverReport> found;
    with_reconnect("read report", [&](bool) {
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows =
          tx.exec_params("SELECT report_json FROM reports WHERE report_id = $1", report_id);
      found =
          rows.empty() ? std::nullopt : std::optional(decode_report(report_id, rows[0][0].c_str()));
    });
    return found;
  }

  std::optional<TrackRecord> track(const std::string& object_id) override {
    refuse_unstorable_key(object_id, "object id");
    const std::lock_guard lock(mutex_);
    std::optional<TrackRecord> found;
    with_reconnect("read track", [&](bool) {
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows = tx.exec_params(
          "SELECT object_id, last_od_json, accepted_count, pipeline_state_json, "
          "pipeline_state_version, pending_epoch_tai_ns FROM tracks "
          "WHERE object_id = $1",
          object_id);
      found = rows.empty() ? std::nullopt : std::optional(decode_track(rows[0]));
    });
    return found;
  }

  std::vector<TrackRecord> tracks() override {
    const std::lock_guard lock(mutex_);
    std::vector<TrackRecord> result;
    with_reconnect("read tracks", [&](bool) {
      result.clear();
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows = tx.exec(
          "SELECT object_id, last_od_json, accepted_count, pipeline_state_json, "
          "pipeline_state_version, pending_epoch_tai_ns FROM tracks "
          "ORDER BY object_id COLLATE \"C\"");
      for (const auto& row : rows) {
        result.push_back(decode_track(row));
      }
    });
    return result;
  }

  std::vector<io::TrackEvent> events(const std::optional<std::string>& object_id,
                                     std::size_t limit) override {
    if (object_id) {
      refuse_unstorable_key(*object_id, "object id");
    }
    const std::optional<std::string> limit_text =
        limit > 0 ? std::optional<std::string>(std::to_string(limit)) : std::nullopt;
    const std::lock_guard lock(mutex_);
    std::vector<io::TrackEvent> result;
    with_reconnect("read events", [&](bool) {
      result.clear();
      pqxx::read_transaction tx(*connection_);
      // The newest `limit` (id DESC), then put back in append order.
      const pqxx::result rows = tx.exec_params(
          "SELECT * FROM (SELECT id, object_id, epoch_tai_ns, kind, reason, detail, source "
          "FROM events WHERE ($1::text IS NULL OR object_id = $1) ORDER BY id DESC "
          "LIMIT $2::bigint) newest ORDER BY id ASC",
          nullable(object_id), nullable(limit_text));
      for (const auto& row : rows) {
        io::TrackEvent event;
        event.object_id = row[1].c_str();
        if (!row[2].is_null()) {
          event.epoch = astro::Epoch::from_tai_ns(row[2].as<std::int64_t>());
        }
        event.kind = row[3].c_str();
        event.reason = row[4].c_str();
        event.detail = row[5].c_str();
        event.source = row[6].c_str();
        result.push_back(std::move(event));
      }
    });
    return result;
  }

  std::vector<ResidualRecord> residuals(const std::string& object_id,
                                        std::optional<astro::Epoch> since,
                                        std::optional<astro::Epoch> until,
                                        std::size_t limit) override {
    refuse_unstorable_key(object_id, "object id");
    const auto epoch_text = [](const std::optional<astro::Epoch>& epoch) {
      return epoch ? std::optional<std::string>(std::to_string(epoch->tai_ns())) : std::nullopt;
    };
    const std::optional<std::string> since_text = epoch_text(since);
    const std::optional<std::string> until_text = epoch_text(until);
    const std::optional<std::string> limit_text =
        limit > 0
            ? std::optional<std::string>(std::to_string(std::min<std::uint64_t>(
                  limit, static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))))
            : std::nullopt;
    const std::lock_guard lock(mutex_);
    std::vector<ResidualRecord> result;
    with_reconnect("read residuals", [&](bool) {
      result.clear();
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows = tx.exec_prepared(kQueryResiduals, object_id, nullable(since_text),
                                                 nullable(until_text), nullable(limit_text));
      for (const auto& row : rows) {
        ResidualRecord r;
        r.object_id = row[0].c_str();
        r.epoch = astro::Epoch::from_tai_ns(row[1].as<std::int64_t>());
        r.previous_epoch = astro::Epoch::from_tai_ns(row[2].as<std::int64_t>());
        r.comparison = row[3].c_str();
        r.test = row[4].c_str();
        r.distance_sigma = row[5].as<double>();
        r.threshold_sigma = row[6].as<double>();
        r.position_residual_m = row[7].as<double>();
        r.velocity_residual_mps = row[8].as<double>();
        r.verdict = row[9].c_str();
        result.push_back(std::move(r));
      }
    });
    return result;
  }

  std::vector<ObjectReportSummary> report_summaries() override {
    const std::lock_guard lock(mutex_);
    std::vector<ObjectReportSummary> result;
    with_reconnect("summarise reports", [&](bool) {
      result.clear();
      pqxx::read_transaction tx(*connection_);
      const pqxx::result rows = tx.exec(
          "SELECT object_id, count(*), max(detected_after_tai_ns) FROM reports "
          "GROUP BY object_id ORDER BY object_id COLLATE \"C\"");
      for (const auto& row : rows) {
        ObjectReportSummary summary;
        summary.object_id = row[0].c_str();
        summary.report_count = row[1].as<std::uint64_t>();
        summary.last_detected_after = astro::Epoch::from_tai_ns(row[2].as<std::int64_t>());
        result.push_back(std::move(summary));
      }
    });
    return result;
  }

  std::uint64_t reconnections() const override { return reconnections_.load(); }

  int schema_version() override {
    const std::lock_guard lock(mutex_);
    int version = 0;
    with_reconnect("read schema version", [&](bool) {
      pqxx::read_transaction tx(*connection_);
      version = read_version(tx);
    });
    return version;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw StoreError("postgresql store " + redacted_url_ + ": " + what);
  }

  void connect() {
    try {
      connection_ = std::make_unique<pqxx::connection>(url_);
      prepare_statements();
    } catch (const pqxx::broken_connection&) {
      connection_.reset();
      throw;
    } catch (const std::exception& e) {
      connection_.reset();
      fail(std::string("connect: ") + e.what());
    }
  }

  void prepare_statements() {
    // One statement per table and commit: each column travels as one array parameter, unnested
    // into rows on the server (ArrayParameter), instead of a round trip per row. Rows keep the
    // batch's order (WITH ORDINALITY), which is the order the events' ids are assigned in; the
    // upserts get each key once (deduplicated, last wins, as row-by-row upserts would leave it).
    connection_->prepare(kUpsertReport, R"sql(
INSERT INTO reports (report_id, object_id, detected_before_tai_ns, detected_after_tai_ns, model,
                     dv_total_mps, confirmed, report_json)
SELECT report_id, object_id, detected_before, detected_after, model, dv, confirmed, report_json
FROM unnest($1::text[], $2::text[], $3::bigint[], $4::bigint[], $5::text[],
            $6::double precision[], $7::boolean[], $8::text[]) WITH ORDINALITY
     AS row (report_id, object_id, detected_before, detected_after, model, dv, confirmed,
             report_json, n)
ORDER BY n
ON CONFLICT (report_id) DO UPDATE SET
  object_id = excluded.object_id,
  detected_before_tai_ns = excluded.detected_before_tai_ns,
  detected_after_tai_ns = excluded.detected_after_tai_ns,
  model = excluded.model,
  dv_total_mps = excluded.dv_total_mps,
  confirmed = excluded.confirmed,
  report_json = excluded.report_json
)sql");
    connection_->prepare(kUpsertTrack, R"sql(
INSERT INTO tracks (object_id, last_od_json, accepted_count, pipeline_state_json, updated_at,
                    pipeline_state_version, pending_epoch_tai_ns)
SELECT object_id, last_od_json, accepted_count, pipeline_state_json, now(),
       pipeline_state_version, pending_epoch_tai_ns
FROM unnest($1::text[], $2::text[], $3::bigint[], $4::text[], $5::integer[], $6::bigint[])
     WITH ORDINALITY
     AS row (object_id, last_od_json, accepted_count, pipeline_state_json,
             pipeline_state_version, pending_epoch_tai_ns, n)
ORDER BY n
ON CONFLICT (object_id) DO UPDATE SET
  last_od_json = excluded.last_od_json,
  accepted_count = excluded.accepted_count,
  pipeline_state_json = excluded.pipeline_state_json,
  updated_at = excluded.updated_at,
  pipeline_state_version = excluded.pipeline_state_version,
  pending_epoch_tai_ns = excluded.pending_epoch_tai_ns
)sql");
    connection_->prepare(kInsertEvent, R"sql(
INSERT INTO events (object_id, epoch_tai_ns, kind, reason, detail, source, json)
SELECT object_id, epoch_tai_ns, kind, reason, detail, source, json
FROM unnest($1::text[], $2::bigint[], $3::text[], $4::text[], $5::text[], $6::text[],
            $7::text[]) WITH ORDINALITY
     AS row (object_id, epoch_tai_ns, kind, reason, detail, source, json, n)
ORDER BY n
)sql");
    connection_->prepare(kUpsertResidual, R"sql(
INSERT INTO residuals (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test,
                       distance_sigma, threshold_sigma, position_residual_m,
                       velocity_residual_mps, verdict)
SELECT object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test, distance_sigma,
       threshold_sigma, position_residual_m, velocity_residual_mps, verdict
FROM unnest($1::text[], $2::bigint[], $3::bigint[], $4::text[], $5::text[],
            $6::double precision[], $7::double precision[], $8::double precision[],
            $9::double precision[], $10::text[]) WITH ORDINALITY
     AS row (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test, distance_sigma,
             threshold_sigma, position_residual_m, velocity_residual_mps, verdict, n)
ORDER BY n
ON CONFLICT (object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison) DO UPDATE SET
  test = excluded.test,
  distance_sigma = excluded.distance_sigma,
  threshold_sigma = excluded.threshold_sigma,
  position_residual_m = excluded.position_residual_m,
  velocity_residual_mps = excluded.velocity_residual_mps,
  verdict = excluded.verdict
)sql");
    // The newest $4 (all when NULL), then back in epoch order; comparisons order byte-wise as in
    // the SQLite store.
    connection_->prepare(kQueryResiduals, R"sql(
SELECT * FROM (
  SELECT object_id, epoch_tai_ns, previous_epoch_tai_ns, comparison, test, distance_sigma,
         threshold_sigma, position_residual_m, velocity_residual_mps, verdict
  FROM residuals
  WHERE object_id = $1
    AND ($2::bigint IS NULL OR epoch_tai_ns >= $2::bigint)
    AND ($3::bigint IS NULL OR epoch_tai_ns <= $3::bigint)
  ORDER BY epoch_tai_ns DESC, previous_epoch_tai_ns DESC, comparison COLLATE "C" DESC
  LIMIT $4::bigint) newest
ORDER BY epoch_tai_ns, previous_epoch_tai_ns, comparison COLLATE "C"
)sql");
    connection_->prepare(kLogCommit, "INSERT INTO commit_log (token) VALUES ($1)");
    // COLLATE "C": report ids order byte-wise, as in the SQLite store.
    connection_->prepare(kQueryReports, R"sql(
SELECT report_id, report_json FROM reports
WHERE ($1::text IS NULL OR object_id = $1)
  AND ($2::bigint IS NULL OR detected_after_tai_ns >= $2::bigint)
  AND ($3::bigint IS NULL OR detected_after_tai_ns <= $3::bigint)
  AND ($4::text IS NULL OR model = $4)
  AND ($5::double precision IS NULL OR dv_total_mps >= $5::double precision)
ORDER BY detected_after_tai_ns, report_id COLLATE "C"
LIMIT $6::bigint
)sql");
  }

  // Runs `operation(retrying)` on the connection; when the connection is broken (server
  // restarted, network gone) reconnects with back-off and runs it again, until
  // options_.reconnect_timeout has passed. Other database errors fail at once: a refused record
  // stays refused however often it is sent.
  template <typename Operation>
  void with_reconnect(const std::string& what, Operation&& operation) {
    const auto deadline = std::chrono::steady_clock::now() + options_.reconnect_timeout;
    auto backoff = std::chrono::milliseconds(50);
    bool retrying = false;
    std::string last_error;
    while (true) {
      try {
        if (!connection_ || !connection_->is_open()) {
          connect();
        }
        operation(retrying);
        if (retrying) {
          ++reconnections_;
        }
        return;
      } catch (const pqxx::broken_connection& e) {
        last_error = e.what();
      } catch (const pqxx::in_doubt_error& e) {
        last_error = e.what();
      } catch (const StoreError&) {
        throw;
      } catch (const pqxx::sql_error& e) {
        fail(what + ": " + e.what() + " (SQLSTATE " + e.sqlstate() + ")");
      } catch (const std::exception& e) {
        fail(what + ": " + e.what());
      }
      connection_.reset();
      retrying = true;
      if (std::chrono::steady_clock::now() + backoff > deadline) {
        std::string message = what;
        message += ": connection lost and not re-established within ";
        message += std::to_string(options_.reconnect_timeout.count());
        message += " ms: ";
        message += last_error;
        fail(message);
      }
      std::this_thread::sleep_for(backoff);
      backoff = std::min(backoff * 2, std::chrono::milliseconds(2000));
    }
  }

  bool token_committed(const std::string& token) {
    pqxx::read_transaction tx(*connection_);
    return !tx.exec_params("SELECT 1 FROM commit_log WHERE token = $1", token).empty();
  }

  int read_version(pqxx::transaction_base& tx) {
    const pqxx::result exists = tx.exec("SELECT to_regclass('schema_version') IS NOT NULL");
    if (!exists[0][0].as<bool>()) {
      return 0;
    }
    const pqxx::result rows = tx.exec("SELECT coalesce(max(version), 0) FROM schema_version");
    return rows[0][0].as<int>();
  }

  void migrate() {
    const int latest = kMigrations.back().version;
    with_reconnect("migrate", [&](bool) {
      pqxx::work tx(*connection_);
      // Serialise with any other instance migrating the same database right now; the lock ends
      // with the transaction.
      tx.exec_params("SELECT pg_advisory_xact_lock($1)", kMigrationLockKey);
      tx.exec0(std::string(kCreateVersionTable));
      const int current = read_version(tx);
      if (current > latest) {
        fail("schema version " + std::to_string(current) +
             " is newer than this build of Argus knows (" + std::to_string(latest) +
             "); upgrade Argus to open it");
      }
      for (const Migration& step : kMigrations) {
        if (step.version <= current) {
          continue;
        }
        try {
          tx.exec0(std::string(step.sql));
        } catch (const pqxx::sql_error& e) {
          throw StoreError("postgresql store " + redacted_url_ + ": migrate to schema version " +
                           std::to_string(step.version) + " (" + std::string(step.description) +
                           "): " + e.what());
        }
        tx.exec_params0("INSERT INTO schema_version (version, description) VALUES ($1, $2)",
                        step.version, std::string(step.description));
      }
      tx.commit();
    });
  }

  void write_reports(pqxx::work& tx, const std::vector<io::ManeuverReport>& reports) {
    std::array<ArrayParameter, 8> columns;
    for (const std::size_t i :
         last_of_each_key(reports, [](const io::ManeuverReport& r) { return r.report_id; })) {
      const io::ManeuverReport& r = reports[i];
      write_record([&] { return "report_id '" + r.report_id + "'"; },
                   [&] {
                     refuse_unstorable_key(r.report_id, "report id");
                     refuse_unstorable_key(r.object_id, "object id");
                     std::string json = storable_text(io::format_report_line(r));
                     columns[0].add(r.report_id);
                     columns[1].add(r.object_id);
                     columns[2].add(r.detected_before.tai_ns());
                     columns[3].add(r.detected_after.tai_ns());
                     columns[4].add(r.model);
                     columns[5].add(r.dv_total_mps);
                     columns[6].add(r.confirmed);
                     columns[7].add(json);
                   });
    }
    execute_rows(tx, kUpsertReport, "reports", columns);
  }

  void write_tracks(pqxx::work& tx, const std::vector<TrackRecord>& tracks) {
    std::array<ArrayParameter, 6> columns;
    for (const std::size_t i :
         last_of_each_key(tracks, [](const TrackRecord& t) { return t.object_id; })) {
      const TrackRecord& t = tracks[i];
      write_record([&] { return "object_id '" + t.object_id + "'"; },
                   [&] {
                     refuse_unstorable_key(t.object_id, "object id");
                     if (t.pipeline_state_version < 0) {
                       throw StoreError("negative pipeline_state_version");
                     }
                     const std::int64_t count =
                         to_sql_count(t.accepted_count, "track '" + t.object_id + "'");
                     std::string last_od = storable_text(io::format_state_line(t.last_od));
                     std::string state = storable_text(t.pipeline_state_json);
                     columns[0].add(t.object_id);
                     columns[1].add(last_od);
                     columns[2].add(count);
                     columns[3].add(state);
                     columns[4].add(static_cast<std::int64_t>(t.pipeline_state_version));
                     if (t.pending_epoch) {
                       columns[5].add(t.pending_epoch->tai_ns());
                     } else {
                       columns[5].add_null();
                     }
                   });
    }
    execute_rows(tx, kUpsertTrack, "tracks", columns);
  }

  void write_events(pqxx::work& tx, const std::vector<io::TrackEvent>& events) {
    std::array<ArrayParameter, 7> columns;
    for (const io::TrackEvent& e : events) {
      write_record([&] { return "event '" + e.kind + "' of object '" + e.object_id + "'"; },
                   [&] {
                     std::string json = column_json(io::event_to_json(e));
                     columns[0].add(storable_text(e.object_id));
                     if (e.epoch) {
                       columns[1].add(e.epoch->tai_ns());
                     } else {
                       columns[1].add_null();
                     }
                     columns[2].add(storable_text(e.kind));
                     columns[3].add(storable_text(e.reason));
                     columns[4].add(storable_text(e.detail));
                     columns[5].add(storable_text(e.source));
                     columns[6].add(json);
                   });
    }
    execute_rows(tx, kInsertEvent, "events", columns);
  }

  void write_residuals(pqxx::work& tx, const std::vector<ResidualRecord>& residuals) {
    std::array<ArrayParameter, 10> columns;
    for (const std::size_t i : last_of_each_key(residuals, [](const ResidualRecord& r) {
           return r.object_id + '\n' + std::to_string(r.epoch.tai_ns()) + '\n' +
                  std::to_string(r.previous_epoch.tai_ns()) + '\n' + r.comparison;
         })) {
      const ResidualRecord& r = residuals[i];
      write_record(
          [&] { return "residual of object '" + r.object_id + "' at " + r.epoch.to_utc_iso(); },
          [&] {
            refuse_unstorable_key(r.object_id, "object id");
            refuse_unstorable_key(r.comparison, "comparison");
            columns[0].add(r.object_id);
            columns[1].add(r.epoch.tai_ns());
            columns[2].add(r.previous_epoch.tai_ns());
            columns[3].add(r.comparison);
            columns[4].add(storable_text(r.test));
            columns[5].add(r.distance_sigma);
            columns[6].add(r.threshold_sigma);
            columns[7].add(r.position_residual_m);
            columns[8].add(r.velocity_residual_mps);
            columns[9].add(storable_text(r.verdict));
          });
    }
    execute_rows(tx, kUpsertResidual, "residuals", columns);
  }

  // One prepared statement for all rows of a table; an SQL refusal names the table (the
  // records' own checks have run in write_record, with their names).
  template <std::size_t N>
  void execute_rows(pqxx::work& tx, const char* statement, const char* table,
                    const std::array<ArrayParameter, N>& columns) {
    if (columns[0].empty()) {
      return;
    }
    try {
      std::apply([&](const auto&... column) { tx.exec_prepared0(statement, column.text()...); },
                 columns);
    } catch (const pqxx::broken_connection&) {
      throw;
    } catch (const pqxx::in_doubt_error&) {
      throw;
    } catch (const pqxx::sql_error& e) {
      fail("commit: " + std::string(e.what()) + " (SQLSTATE " + e.sqlstate() + ") [" +
           std::to_string(columns[0].size()) + " rows of " + table + "]");
    }
  }

  // Runs `write` (the checks and encoding of one record, into the column arrays), adding which
  // record it was (`record()`, built only then) to a refusal.
  template <typename Name, typename Write>
  void write_record(Name&& record, Write&& write) {
    try {
      write();
    } catch (const StoreError& e) {
      fail("commit: " + std::string(e.what()) + " [" + record() + "]");
    } catch (const std::exception& e) {  // from a codec
      fail("commit: encode: " + std::string(e.what()) + " [" + record() + "]");
    }
  }

  io::ManeuverReport decode_report(const std::string& report_id, const std::string& text) const {
    try {
      return io::parse_report_line(text);
    } catch (const std::exception& e) {
      fail("report '" + report_id + "': stored JSON unreadable: " + e.what());
    }
  }

  TrackRecord decode_track(const pqxx::row& row) const {
    TrackRecord track;
    track.object_id = row[0].c_str();
    try {
      track.last_od = io::parse_state_line(row[1].c_str());
      track.pipeline_state_json = row[3].c_str();
    } catch (const std::exception& e) {
      fail("track '" + track.object_id + "': stored JSON unreadable: " + e.what());
    }
    track.accepted_count = row[2].as<std::uint64_t>();
    track.pipeline_state_version = row[4].as<int>();
    if (!row[5].is_null()) {
      track.pending_epoch = astro::Epoch::from_tai_ns(row[5].as<std::int64_t>());
    }
    return track;
  }

  std::string url_;
  std::string redacted_url_;
  PostgresOptions options_;
  std::mutex mutex_;  // guards connection_: one connection, used by one thread at a time
  std::unique_ptr<pqxx::connection> connection_;
  std::atomic<std::uint64_t> reconnections_{0};
  std::uint64_t commits_since_prune_ = 0;
};

}  // namespace

std::unique_ptr<Store> open_postgres_store(const std::string& url, const PostgresOptions& options) {
  try {
    return std::make_unique<PostgresStore>(url, options);
  } catch (const StoreError&) {
    throw;
  } catch (const std::exception& e) {
    throw StoreError("postgresql store " + redact_store_url(url) + ": " + e.what());
  }
}

}  // namespace argus::store::detail
