#pragma once
// argusd's HTTP endpoints (cpp-httplib, on a configured loopback address):
//   GET /healthz     200 while the process runs
//   GET /readyz      200 once the DDS endpoints exist and tracks are resumed, 503 before
//   GET /v1/reports  JSON array of reports; query parameters object, since, until (UTC ISO),
//                    model, min_dv (m/s), limit
//   GET /v1/objects/{id}/track
//                    the object's track as the store holds it: last accepted OD (the state
//                    JSON of DESIGN.md), accepted count, pipeline state (pending jump, history);
//                    404 for an object without a track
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
