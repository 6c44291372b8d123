#pragma once
// Per-object parallelism for the catalog pipeline (issue 6): N worker threads, each with its own
// CatalogPipeline holding the tracks of the objects whose id hashes to it (FNV-1a 64 modulo N,
// as shards split a catalog between processes), each fed through a bounded queue.
//
// Order: one object's inputs always go to the same worker and are processed in the order they
// were submitted, so every object sees exactly what one sequential pipeline would make of it;
// different objects run in parallel. The one thing the workers share is the catalog's clock (the
// newest OD epoch any of them has seen), which decides when a pending jump times out, as the
// single pipeline's clock did.
//
// Back-pressure: a full queue makes submit() wait, so the thread that feeds the workers (argusd's
// DDS reader thread) stops taking samples; DDS then holds them, and reliable writers slow down.
// Nothing is dropped: every input submitted is processed and handed to the sink, or the workers
// fail and say why (failure()).
//
// The sink runs on the worker threads (one call per processed batch): it must be thread-safe.
// argusd's commits to the store and writes to DDS are. A sink that throws stops its worker; the
// error is kept, every queue is closed, and submit() rethrows it, so that the daemon stops
// instead of acknowledging what it could not store.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"

namespace argus::pipeline {

// One input of the catalog: an OD, an element set, or a sample that was refused before it became
// either (its TrackEvent goes through the worker of its object, so the store sees an object's
// events in arrival order).
struct PipelineInput {
  std::variant<io::StateRecord, io::Tle, io::TrackEvent> item;
  std::string origin;  // for events and reports: "dds", "file.jsonl:12", ...
  std::string object_id() const;
};

// What a worker made of one batch of inputs.
struct WorkerOutput {
  std::size_t worker = 0;
  std::size_t inputs = 0;  // inputs processed in this batch
  // One per input (a refused input: a step with its event only), then one per pending jump the
  // catalog's clock expired; in processing order.
  std::vector<StepResult> steps;
  double pipeline_seconds = 0.0;  // time spent in the pipeline (not in the sink)
};

// A bounded multi-producer, single-consumer FIFO; push waits while it is full.
template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  // Waits up to `timeout` for room. True: `item` was moved in. False: the queue stayed full, or
  // it is closed (item left as it was).
  bool push_for(T& item, std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!not_full_.wait_for(lock, timeout, [&] { return closed_ || items_.size() < capacity_; }) ||
        closed_) {
      return false;
    }
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }
  // Waits for at least one item (or close); takes up to `max_items`. Empty: closed and drained.
  std::vector<T> pop_batch(std::size_t max_items) {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    std::vector<T> batch;
    while (!items_.empty() && batch.size() < max_items) {
      batch.push_back(std::move(items_.front()));
      items_.pop_front();
    }
    not_full_.notify_all();
    return batch;
  }
  // No more pushes; pop_batch returns what is left, then empty batches.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
};

struct WorkerSettings {
  std::size_t workers = 1;            // threads (each with its own pipeline); >= 1
  std::size_t queue_capacity = 4096;  // inputs waiting per worker before submit() waits
  std::size_t max_batch = 256;        // inputs per sink call (one store transaction)
};

class PipelineWorkers {
 public:
  using Sink = std::function<void(WorkerOutput&&)>;

  PipelineWorkers(const PipelineConfig& config, WorkerSettings settings, Sink sink);
  ~PipelineWorkers();  // close(), then join
  PipelineWorkers(const PipelineWorkers&) = delete;
  PipelineWorkers& operator=(const PipelineWorkers&) = delete;

  // The worker (0..workers-1) that owns `object_id`.
  std::size_t worker_of(const std::string& object_id) const;

  // Before start(): resume a track (into its owner's pipeline), and report as unconfirmed every
  // resumed pending jump the catalog's clock has already passed (one result per track changed).
  void restore_track(Track track);
  std::vector<StepResult> flush_expired_before_start();

  void start();
  // Hands `input` to its object's worker, waiting up to `timeout` for room in its queue. True:
  // taken (input moved from). False: still full (input left as it was; call again). Throws
  // the workers' failure, or std::logic_error after close().
  bool submit_for(PipelineInput& input, std::chrono::nanoseconds timeout);
  // No more input; the workers finish what they hold. join() waits for them and rethrows a
  // failure.
  void close();
  void join();

  // Totals for logs and metrics (updated after every batch; safe from any thread).
  std::size_t workers() const { return workers_.size(); }
  std::size_t queue_depth(std::size_t worker) const;
  std::size_t track_count() const;
  std::size_t pending_count() const;
  // How many submit_for calls found their queue full (back-pressure engaged).
  std::uint64_t full_queue_waits() const { return full_queue_waits_.load(); }
  std::optional<astro::Epoch> latest_epoch() const;
  // The first error a worker's pipeline or sink threw; null while all is well.
  std::exception_ptr failure() const;

 private:
  struct Worker {
    Worker(const PipelineConfig& config, std::size_t queue_capacity)
        : pipeline(config), queue(queue_capacity) {}
    CatalogPipeline pipeline;
    BoundedQueue<PipelineInput> queue;
    std::atomic<std::size_t> tracks{0};
    std::atomic<std::size_t> pending{0};
    std::thread thread;
  };

  void run_worker(Worker& worker, std::size_t index);
  WorkerOutput process_batch(Worker& worker, std::size_t index, std::vector<PipelineInput> inputs);
  void advance_clock(std::optional<astro::Epoch> epoch);
  void fail(std::exception_ptr error);

  WorkerSettings settings_;
  Sink sink_;
  std::vector<std::unique_ptr<Worker>> workers_;
  // The catalog's clock: the newest OD epoch (TAI ns) any worker has seen; kNoEpoch before any.
  static constexpr std::int64_t kNoEpoch = std::numeric_limits<std::int64_t>::min();
  std::atomic<std::int64_t> latest_tai_ns_{kNoEpoch};
  std::atomic<std::uint64_t> full_queue_waits_{0};
  mutable std::mutex failure_mutex_;
  std::exception_ptr failure_;
  bool started_ = false;
  std::atomic<bool> closed_{false};
};

}  // namespace argus::pipeline
