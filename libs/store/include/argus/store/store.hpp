#pragma once
// The report and track store. SQLite is the embedded default; PostgreSQL (scale-out) implements
// the same interface for scale-out. A store is opened from a URL:
//   sqlite:///abs/path/argus.db, sqlite://relative/path.db, or a bare path  -> SQLite (WAL)
//   postgresql://...                                                        -> PostgreSQL
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/io/records.hpp"

namespace argus::store {

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the pipeline keeps per object, so that a restarted daemon resumes every track.
struct TrackRecord {
  std::string object_id;
  io::StateRecord last_od;           // the last accepted OD
  std::uint64_t accepted_count = 0;  // ODs accepted on this track so far
  // Pipeline-private state (pending jumps, history...) as JSON text, which the store keeps as it
  // is given (opaque to it: written and read back unparsed), and the version of its layout (0:
  // none, as every track stored before schema version 2).
  std::string pipeline_state_json = "{}";
  int pipeline_state_version = 0;
  // Epoch of the OD of a jump waiting for confirmation (schema version 2); nullopt: none.
  std::optional<astro::Epoch> pending_epoch;
};

struct ReportQuery {
  std::optional<std::string> object_id;
  std::optional<astro::Epoch> since;  // detected_after >= since
  std::optional<astro::Epoch> until;  // detected_after <= until
  std::optional<std::string> model;
  std::optional<double> min_dv_mps;
  std::size_t limit = 0;  // 0 = no limit; results ordered by detected_after, report_id
};

// One jump test of one OD pair (pipeline::Decision), kept so that operators can see how far each
// new OD fell from its prediction, against the threshold, over time (the dashboard's and `argus
// plot`'s residual history). Key: (object_id, epoch, previous_epoch, comparison); a replay of the
// same input upserts instead of duplicating (schema version 3).
struct ResidualRecord {
  std::string object_id;
  astro::Epoch epoch;           // the new OD's
  astro::Epoch previous_epoch;  // the OD the prediction was made from
  std::string comparison;       // pipeline::Decision::comparison: "track", "post-jump", ...
  std::string test;             // maneuver::JumpTestResult::test: "mahalanobis", "tle", ...
  // sqrt(chi2), in sigmas; +infinity when the residual covariance was singular.
  double distance_sigma = 0.0;
  double threshold_sigma = 0.0;  // sqrt(threshold_chi2); 0 when the test has no such threshold
  double position_residual_m = 0.0;
  double velocity_residual_mps = 0.0;
  std::string verdict;  // pipeline::Decision::verdict: "consistent", "jump-pending", ...
};

// Per object: how many reports it has and the latest detected_after among them.
struct ObjectReportSummary {
  std::string object_id;
  std::uint64_t report_count = 0;
  astro::Epoch last_detected_after;
};

// Everything one pipeline step produced, written in one transaction: it is durable when
// commit() returns, and only then may the input be acknowledged.
struct StoreBatch {
  std::vector<io::ManeuverReport> reports;  // upserted by report_id (a replay never duplicates)
  std::vector<TrackRecord> tracks;          // upserted by object_id
  std::vector<io::TrackEvent> events;       // appended
  // Upserted by (object_id, epoch, previous_epoch, comparison). The default initializer lets
  // callers write {reports, tracks, events} without naming it.
  std::vector<ResidualRecord> residuals = {};
  bool empty() const {
    return reports.empty() && tracks.empty() && events.empty() && residuals.empty();
  }
};

// Thread safety: every method may be called from any thread. A Store serialises its calls
// (the SQLite store holds one connection behind a mutex), so the daemon's HTTP thread may query
// while the pipeline commits; a query sees each batch whole or not at all. Several processes may
// open the same SQLite file (`argus query` beside `argusd`): in WAL mode readers never wait for
// the writer, and a second writer waits up to a busy timeout (5 s) for the first.
class Store {
 public:
  virtual ~Store() = default;
  // All or nothing, durable on return (SQLite: WAL, synchronous=FULL). Throws StoreError, and
  // writes nothing of the batch, when any record is refused: an empty report_id, object_id or
  // model, a negative or NaN dv_total_mps, detected_after before detected_before, a track whose
  // last_od names another object, an event without a kind, a residual with an empty object_id,
  // comparison or verdict or with a NaN or negative number; or when the database fails.
  virtual void commit(const StoreBatch& batch) = 0;
  virtual std::vector<io::ManeuverReport> query_reports(const ReportQuery& query) = 0;
  virtual std::optional<io::ManeuverReport> report(const std::string& report_id) = 0;
  virtual std::optional<TrackRecord> track(const std::string& object_id) = 0;
  // Tracks ordered by object_id.
  virtual std::vector<TrackRecord> tracks() = 0;
  // Events in the order they were appended, all objects when object_id is nullopt. With a
  // limit > 0, the `limit` most recent ones (still oldest first); 0 = all.
  virtual std::vector<io::TrackEvent> events(const std::optional<std::string>& object_id,
                                             std::size_t limit) = 0;
  // Residuals of one object ordered by epoch (then previous_epoch, comparison), with since <=
  // epoch <= until when given. With a limit > 0, the `limit` most recent ones (still oldest
  // first); 0 = all.
  virtual std::vector<ResidualRecord> residuals(const std::string& object_id,
                                                std::optional<astro::Epoch> since,
                                                std::optional<astro::Epoch> until,
                                                std::size_t limit) = 0;
  // One row per object that has reports, ordered by object_id (one query, for the catalog
  // view: no query per object).
  virtual std::vector<ObjectReportSummary> report_summaries() = 0;
  // Schema version after migrations (for diagnostics and tests).
  virtual int schema_version() = 0;
  // How often the store has re-established a lost connection and carried on (PostgreSQL:
  // server restarts, network cuts); SQLite has none to lose. For metrics and logs.
  virtual std::uint64_t reconnections() const { return 0; }
};

// Opens (creating and migrating as needed) the store a URL names. Throws StoreError with the
// URL and the reason.
//   sqlite:///abs/path.db   the file /abs/path.db
//   sqlite://rel/path.db    the file rel/path.db, relative to the working directory
//   path/to/file.db         a bare path is a SQLite file; "" means ./argus.db
//   :memory:                a private in-memory SQLite database (tests), also sqlite://:memory:
//   postgresql://...        (or postgres://) the PostgreSQL store: a libpq connection URI;
//                           reconnects by itself when the server restarts (60 s budget)
std::unique_ptr<Store> open_store(const std::string& url);

// How open_store reads a URL, without opening anything (for diagnostics: argusd logs where its
// store is). Throws StoreError for a URL open_store would refuse to parse.
struct StoreLocation {
  enum class Backend : std::uint8_t { SQLite, PostgreSQL };
  Backend backend = Backend::SQLite;
  std::string target;  // SQLite: the file path or ":memory:"; PostgreSQL: the URL as given
};
StoreLocation parse_store_url(const std::string& url);

// The schema version a SQLite store has once this build has migrated it.
int latest_sqlite_schema_version();

}  // namespace argus::store
