#pragma once
// The argusd main loop: one waitset thread (the caller of run()) takes OrbitState and ElementSet
// samples from DDS and hands each to the pipeline worker that owns its object
// (pipeline::PipelineWorkers: per-object order, objects in parallel, bounded queues). Each
// worker runs its batch through its pipeline and hands the batch's reports, tracks, residuals and
// events to the committer thread (store::GroupCommitter), which commits whatever the workers
// handed it meanwhile in one transaction, and only then publishes reports and events and counts
// the ODs accepted (what is published or counted is durable). When the queues are full the
// reader thread waits, DDS holds the samples (KEEP_ALL readers) and reliable producers are held
// back: nothing is dropped.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "argus/pipeline/pipeline_workers.hpp"
#include "argus/store/group_commit.hpp"
#include "argus/store/store.hpp"
#include "daemon_config.hpp"
#include "daemon_metrics.hpp"

namespace argus::argusd {

// Called while the reader thread waits (for DDS or for room in a queue): systemd's watchdog.
using ServiceKeepAlive = std::function<void()>;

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
  // Takes what DDS holds (up to max_batch per reader) and hands it to the workers, waiting
  // while their queues are full. Returns the number of samples taken.
  std::size_t take_and_submit(const ServiceKeepAlive& keep_alive);
  void submit(pipeline::PipelineInput input, const ServiceKeepAlive& keep_alive);
  // A worker's batch (on that worker's thread): into one store batch, handed to the committer.
  void store_worker_output(pipeline::WorkerOutput&& output);
  // Commits one batch on the calling thread, then note_committed (before the workers start).
  void commit_and_publish(const store::StoreBatch& batch);
  // After a batch's transaction is durable (the committer's thread, or the caller of
  // commit_and_publish): commit metrics, then logs and publishes its events and reports.
  void note_committed(const store::StoreBatch& batch, double commit_seconds);
  void count_rejection(const std::string& reason);
  // DDS loss and hold-back counts of the OD readers into the metrics; warns of new losses.
  void update_reader_metrics();
  void update_queue_metrics();

  DaemonConfig config_;
  std::unique_ptr<store::Store> store_;
  bus::Participant participant_;
  bus::OrbitStateReader states_;
  bus::ElementSetReader element_sets_;  // TLEs / SGP4 OMMs: the pipeline's TLE path
  // What one take_and_submit() took (kept between calls for their capacity; see take()).
  std::vector<bus::OrbitStateReader::Result> state_batch_;
  std::vector<bus::ElementSetReader::Result> element_set_batch_;
  bus::ManeuverReportWriter reports_;
  bus::TrackEventWriter events_;
  bus::GuardCondition stop_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> ready_{false};
  DaemonCounters counters_;
  DaemonMetrics metrics_;
  // Commits the workers' batches (and then publishes them) on a thread of its own, merging what
  // waits into one transaction; after the members its callbacks use, before the workers that
  // submit to it.
  store::GroupCommitter committer_;
  // Last: its threads call back into the members above, so it stops (is destroyed) first.
  pipeline::PipelineWorkers workers_;
};

}  // namespace argus::argusd
