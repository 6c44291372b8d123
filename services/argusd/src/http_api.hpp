#pragma once
// argusd's HTTP endpoints (cpp-httplib, on a configured loopback address). The contract below is
// what the dashboard (services/argusd/web) and `argus query --api` / `argus plot --api` code
// against: change it only together with them.
//
// Every epoch is a UTC ISO 8601 text ("2026-03-02T07:00:00.000000Z"); every body is JSON; an
// error is {"error": "<reason>"} with 400 (a bad query parameter), 404 (nothing by that name) or
// 500 (the store failed). Unknown query parameters are ignored.
//
//   GET /healthz     200 while the process runs
//   GET /readyz      200 once the DDS endpoints exist and tracks are resumed, 503 before
//   GET /v1/objects?limit=N
//                    the catalog: a JSON array ordered by object_id (byte-wise), at most N
//                    entries (0 or absent: all), each
//                      {"object_id": "25544", "accepted_count": 12, "last_epoch": UTC,
//                       "pending": false, "report_count": 1, "last_report_epoch": UTC or null}
//                    last_epoch: the last accepted OD's epoch; pending: a jump waits for its
//                    confirming OD; report_count / last_report_epoch: the object's maneuver
//                    reports and the latest detected_after among them (null: none)
//   GET /v1/objects/{id}/residuals?since=UTC&until=UTC&limit=N
//                    the residual history, one entry per jump test of an OD pair, by epoch:
//                      {"object_id": "25544", "residuals": [
//                        {"epoch": UTC, "previous_epoch": UTC, "comparison": "track",
//                         "test": "mahalanobis", "distance_sigma": 1.7, "threshold_sigma": 4.7,
//                         "position_residual_m": 85.2, "velocity_residual_mps": 0.09,
//                         "verdict": "consistent"}, ...]}
//                    since/until: inclusive bounds on epoch; limit: the N most recent (still
//                    oldest first). comparison: "track" | "post-jump" | "old-track" | "history";
//                    verdict: pipeline::Decision::verdict ("consistent", "jump-pending",
//                    "maneuver-confirmed", "outlier", ...); threshold_sigma 0: the test has no
//                    sigma threshold (fixed thresholds); distance_sigma null: infinite (a
//                    singular residual covariance). 404 when the object has no track.
//   GET /v1/reports?object=ID&since=UTC&until=UTC&model=M&min_dv=MPS&limit=N
//                    JSON array of reports (the report JSON of DESIGN.md) ordered by
//                    detected_after then report_id; since/until bound detected_after
//                    (inclusive); min_dv bounds dv_total_mps (inclusive); limit: the first N
//   GET /v1/reports/{report_id}
//                    one report (the report JSON of DESIGN.md); 404 when there is none
//   GET /v1/objects/{id}/track
//                    the object's track as the store holds it: {"object_id", "accepted_count",
//                    "last_od" (the state JSON of DESIGN.md), "pipeline_state" (pending jump,
//                    history)}; 404 for an object without a track
//   GET /metrics     Prometheus text (once serve_metrics() was called; 404 before)
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "argus/store/store.hpp"
#include "daemon_config.hpp"

namespace httplib {
class Server;
}

namespace argus::argusd {

class HttpApi {
 public:
  HttpApi(store::Store& store, std::function<bool()> is_ready);
  // Serves /metrics with what `prometheus_text` returns (DaemonMetrics::prometheus_text).
  // Call before start().
  void serve_metrics(std::function<std::string()> prometheus_text);
  ~HttpApi();
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;

  // Binds (port 0: a free port) and serves on a thread of its own; returns the bound port.
  // Throws std::runtime_error when the address cannot be bound.
  int start(const HttpEndpoint& endpoint);
  void stop();

 private:
  store::Store& store_;
  std::function<bool()> is_ready_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace argus::argusd
