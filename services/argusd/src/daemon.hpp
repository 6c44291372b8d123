#pragma once
// The argusd main loop: one waitset thread takes OrbitState and ElementSet samples, runs them
// through the catalog pipeline, commits the step's reports, tracks and events to the store in one
// transaction, and only then publishes reports and events (what is published is durable).
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/store/store.hpp"
#include "daemon_config.hpp"
#include "daemon_metrics.hpp"

namespace argus::argusd {

// Totals for the daemon's stop log line; /metrics has the same and more (DaemonMetrics).
struct DaemonCounters {
  std::atomic<std::uint64_t> states_in{0};
  std::atomic<std::uint64_t> states_accepted{0};
  std::atomic<std::uint64_t> reports{0};
  std::atomic<std::uint64_t> events{0};
  std::mutex rejected_mutex;
  std::map<std::string, std::uint64_t> rejected_by_reason;
};

class Daemon {
 public:
  Daemon(DaemonConfig config, std::unique_ptr<store::Store> store);
  // Runs until request_stop(); then drains what DDS already delivered and returns.
  void run();
  // Async-signal-unsafe: call it from a normal thread (main's signal thread does).
  void request_stop();
  bool ready() const { return ready_.load(); }
  const DaemonCounters& counters() const { return counters_; }
  const DaemonMetrics& metrics() const { return metrics_; }

 private:
  std::size_t process_available();
  // Commits one batch, then logs and publishes its events and reports.
  void commit_and_publish(const store::StoreBatch& batch);
  void count_rejection(const std::string& reason);

  DaemonConfig config_;
  std::unique_ptr<store::Store> store_;
  pipeline::CatalogPipeline pipeline_;
  bus::Participant participant_;
  bus::OrbitStateReader states_;
  bus::ElementSetReader element_sets_;  // TLEs / SGP4 OMMs: the pipeline's TLE path
  bus::ManeuverReportWriter reports_;
  bus::TrackEventWriter events_;
  bus::GuardCondition stop_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> ready_{false};
  DaemonCounters counters_;
  DaemonMetrics metrics_;
};

}  // namespace argus::argusd
