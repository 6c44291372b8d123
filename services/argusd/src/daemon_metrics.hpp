#pragma once
// argusd's metrics, served as Prometheus text on /metrics (prometheus-cpp core; the daemon's own
// cpp-httplib server serves them, so there is one HTTP port, not two).
//
// Every loss or refusal path of the daemon counts here, with its reason: nothing is dropped
// without a counter moving (issue 6). Label values are bounded sets (rejection reasons, event
// kinds, report models, stage names), never object ids, so the series count stays small for a
// catalog of any size.
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace argus::argusd {

// The stages of one OD through the daemon, timed by argus_stage_seconds{stage=...}.
enum class Stage { Pipeline, Commit, Publish };

class DaemonMetrics {
 public:
  DaemonMetrics();
  DaemonMetrics(const DaemonMetrics&) = delete;
  DaemonMetrics& operator=(const DaemonMetrics&) = delete;

  void state_received() { states_received_.Increment(); }
  void states_accepted(std::uint64_t count) {
    states_accepted_.Increment(static_cast<double>(count));
  }
  // An input refused before or by the pipeline; `reason` is the TrackEvent reason code.
  void state_rejected(const std::string& reason);
  void jump_detected() { jumps_.Increment(); }
  void report_published(const std::string& model);
  void event_published(const std::string& kind);
  // A store commit that failed (the batch is not acknowledged and is retried or logged).
  void commit_failed() { commit_failures_.Increment(); }
  // The store's cumulative reconnection count (Store::reconnections); returns how many are new.
  // Any thread (the pipeline workers commit in parallel).
  std::uint64_t update_store_reconnections(std::uint64_t total);
  // A DDS reader's cumulative status counts (bus::ReaderStatus) for `topic`: samples lost
  // upstream (never received: a writer dropped them, or a best-effort gap) and samples refused
  // at the reader's KEEP_ALL bound (held back: the writer sends them again). Returns how many
  // losses are new. Reader thread only.
  std::uint64_t update_dds_reader(const std::string& topic, std::uint64_t lost_total,
                                  std::uint64_t rejected_total);
  // The DDS reader thread found a worker queue full and waited (back-pressure).
  void queue_full_wait() { queue_full_waits_.Increment(); }
  void observe_stage(Stage stage, double seconds);
  void set_queue_depth(const std::string& queue, double depth);
  void set_tracks(double count) { tracks_.Set(count); }

  // Totals, for the daemon's own log lines and for tests.
  double states_received() const { return states_received_.Value(); }
  double states_accepted() const { return states_accepted_.Value(); }

  // The whole registry in the Prometheus text exposition format (version 0.0.4).
  std::string prometheus_text() const;

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Counter& states_received_;
  prometheus::Counter& states_accepted_;
  prometheus::Family<prometheus::Counter>& states_rejected_;
  prometheus::Counter& jumps_;
  prometheus::Family<prometheus::Counter>& reports_;
  prometheus::Family<prometheus::Counter>& events_;
  prometheus::Counter& commit_failures_;
  prometheus::Counter& store_reconnections_;
  std::mutex store_reconnections_mutex_;
  std::uint64_t store_reconnections_seen_ = 0;
  prometheus::Family<prometheus::Histogram>& stage_seconds_;
  prometheus::Family<prometheus::Counter>& dds_samples_lost_;
  prometheus::Family<prometheus::Counter>& dds_samples_rejected_;
  prometheus::Counter& queue_full_waits_;
  prometheus::Family<prometheus::Gauge>& queue_depth_;
  prometheus::Gauge& tracks_;
};

}  // namespace argus::argusd
