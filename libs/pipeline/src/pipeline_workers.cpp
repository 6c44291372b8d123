#include "argus/pipeline/pipeline_workers.hpp"

#include <stdexcept>

#include "argus/io/fnv1a.hpp"

namespace argus::pipeline {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string PipelineInput::object_id() const {
  struct IdOf {
    std::string operator()(const io::StateRecord& od) const { return od.object_id; }
    // The TLE path keys tracks by the catalog number in decimal (CatalogPipeline::ingest_tle).
    std::string operator()(const io::Tle& tle) const { return std::to_string(tle.catalog_number); }
    std::string operator()(const io::TrackEvent& event) const { return event.object_id; }
  };
  return std::visit(IdOf{}, item);
}

PipelineWorkers::PipelineWorkers(const PipelineConfig& config, WorkerSettings settings, Sink sink)
    : settings_(settings), sink_(std::move(sink)) {
  if (settings_.workers == 0) {
    throw std::invalid_argument("pipeline workers: at least one worker is needed");
  }
  if (settings_.max_batch == 0) {
    settings_.max_batch = 1;
  }
  workers_.reserve(settings_.workers);
  for (std::size_t i = 0; i < settings_.workers; ++i) {
    workers_.push_back(std::make_unique<Worker>(config, settings_.queue_capacity));
  }
}

PipelineWorkers::~PipelineWorkers() {
  close();
  for (auto& worker : workers_) {
    if (worker->thread.joinable()) {
      worker->thread.join();
    }
  }
}

std::size_t PipelineWorkers::worker_of(const std::string& object_id) const {
  // The shards' hash (bus/shard.hpp), so that objects spread over the workers of every shard
  // as evenly as over the shards. An empty id (a refused sample without one) goes to worker 0.
  return static_cast<std::size_t>(io::fnv1a_64(object_id) % workers_.size());
}

void PipelineWorkers::restore_track(Track track) {
  if (started_) {
    throw std::logic_error("pipeline workers: restore_track after start");
  }
  Worker& worker = *workers_[worker_of(track.object_id)];
  worker.pipeline.restore_track(std::move(track));
  worker.tracks = worker.pipeline.track_count();
  worker.pending = worker.pipeline.pending_count();
  advance_clock(worker.pipeline.latest_epoch());
}

std::vector<StepResult> PipelineWorkers::flush_expired_before_start() {
  if (started_) {
    throw std::logic_error("pipeline workers: flush_expired_before_start after start");
  }
  std::vector<StepResult> steps;
  const auto now = latest_epoch();
  if (!now) {
    return steps;
  }
  for (auto& worker : workers_) {
    for (auto& step : worker->pipeline.flush_expired(*now)) {
      steps.push_back(std::move(step));
    }
    worker->pending = worker->pipeline.pending_count();
  }
  return steps;
}

void PipelineWorkers::start() {
  if (started_) {
    return;
  }
  started_ = true;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    Worker& worker = *workers_[i];
    worker.thread = std::thread([this, &worker, i] { run_worker(worker, i); });
  }
}

bool PipelineWorkers::submit_for(PipelineInput& input, std::chrono::nanoseconds timeout) {
  if (const auto error = failure()) {
    std::rethrow_exception(error);
  }
  if (closed_) {
    throw std::logic_error("pipeline workers: submit after close");
  }
  auto& queue = workers_[worker_of(input.object_id())]->queue;
  if (queue.push_for(input, std::chrono::nanoseconds::zero())) {
    return true;
  }
  ++full_queue_waits_;
  if (queue.push_for(input, timeout)) {
    return true;
  }
  // Closed under us: a worker failed (fail() closes every queue).
  if (const auto error = failure()) {
    std::rethrow_exception(error);
  }
  return false;
}

void PipelineWorkers::close() {
  closed_ = true;
  for (auto& worker : workers_) {
    worker->queue.close();
  }
}

void PipelineWorkers::join() {
  close();
  for (auto& worker : workers_) {
    if (worker->thread.joinable()) {
      worker->thread.join();
    }
  }
  if (const auto error = failure()) {
    std::rethrow_exception(error);
  }
}

std::size_t PipelineWorkers::queue_depth(std::size_t worker) const {
  return workers_.at(worker)->queue.size();
}

std::size_t PipelineWorkers::track_count() const {
  std::size_t total = 0;
  for (const auto& worker : workers_) {
    total += worker->tracks.load();
  }
  return total;
}

std::size_t PipelineWorkers::pending_count() const {
  std::size_t total = 0;
  for (const auto& worker : workers_) {
    total += worker->pending.load();
  }
  return total;
}

std::optional<astro::Epoch> PipelineWorkers::latest_epoch() const {
  const std::int64_t tai_ns = latest_tai_ns_.load();
  if (tai_ns == kNoEpoch) {
    return std::nullopt;
  }
  return astro::Epoch::from_tai_ns(tai_ns);
}

std::exception_ptr PipelineWorkers::failure() const {
  std::lock_guard lock(failure_mutex_);
  return failure_;
}

void PipelineWorkers::advance_clock(std::optional<astro::Epoch> epoch) {
  if (!epoch) {
    return;
  }
  std::int64_t seen = latest_tai_ns_.load();
  while (epoch->tai_ns() > seen && !latest_tai_ns_.compare_exchange_weak(seen, epoch->tai_ns())) {
  }
}

void PipelineWorkers::fail(std::exception_ptr error) {
  {
    std::lock_guard lock(failure_mutex_);
    if (!failure_) {
      failure_ = std::move(error);
    }
  }
  // Every worker stops taking input: what is queued was not committed, so it must not look as
  // if it had been (the daemon exits and a restart gets it again from DDS or the producer).
  for (auto& worker : workers_) {
    worker->queue.close();
  }
}

WorkerOutput PipelineWorkers::process_batch(Worker& worker, std::size_t index,
                                            std::vector<PipelineInput> inputs) {
  const auto start = std::chrono::steady_clock::now();
  WorkerOutput output;
  output.worker = index;
  output.inputs = inputs.size();
  output.steps.reserve(inputs.size());
  for (auto& input : inputs) {
    if (auto* od = std::get_if<io::StateRecord>(&input.item)) {
      output.steps.push_back(worker.pipeline.ingest(*od, input.origin));
    } else if (auto* tle = std::get_if<io::Tle>(&input.item)) {
      output.steps.push_back(worker.pipeline.ingest_tle(*tle, input.origin));
    } else {
      StepResult refused;
      refused.events.push_back(std::move(std::get<io::TrackEvent>(input.item)));
      output.steps.push_back(std::move(refused));
    }
  }
  advance_clock(worker.pipeline.latest_epoch());
  // Pending jumps the catalog's clock (all workers') has passed by more than the timeout.
  if (const auto now = latest_epoch()) {
    for (auto& step : worker.pipeline.flush_expired(*now)) {
      output.steps.push_back(std::move(step));
    }
  }
  worker.tracks = worker.pipeline.track_count();
  worker.pending = worker.pipeline.pending_count();
  output.pipeline_seconds = seconds_since(start);
  return output;
}

void PipelineWorkers::run_worker(Worker& worker, std::size_t index) {
  try {
    while (true) {
      auto inputs = worker.queue.pop_batch(settings_.max_batch);
      if (inputs.empty()) {
        return;  // closed and drained
      }
      if (failure()) {
        return;  // another worker failed: stop with the rest
      }
      sink_(process_batch(worker, index, std::move(inputs)));
    }
  } catch (...) {
    fail(std::current_exception());
  }
}

}  // namespace argus::pipeline
