#include "daemon.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "argus/catalog_store/step_batch.hpp"
#include "service_notify.hpp"

namespace argus::argusd {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The OD readers' options: the shard's content filter, if any.
bus::EndpointOptions od_reader_options(const DaemonConfig& config) {
  bus::EndpointOptions options;
  options.shard = config.shard;
  return options;
}

bool in_shard(const DaemonConfig& config, const std::string& object_id) {
  return !config.shard || bus::owns(*config.shard, object_id);
}

// The worker settings of a config: `workers: 0` is one per core.
pipeline::WorkerSettings worker_settings(const DaemonConfig& config) {
  pipeline::WorkerSettings settings;
  settings.workers = config.workers;
  if (settings.workers == 0) {
    settings.workers = std::max(1U, std::thread::hardware_concurrency());
  }
  settings.queue_capacity = config.queue_capacity;
  settings.max_batch = config.max_batch;
  return settings;
}

}  // namespace

Daemon::Daemon(DaemonConfig config, std::unique_ptr<store::Store> store)
    : config_(std::move(config)),
      store_(std::move(store)),
      participant_(config_.domain_id),
      states_(participant_, od_reader_options(config_)),
      element_sets_(participant_, od_reader_options(config_)),
      reports_(participant_),
      events_(participant_),
      stop_(participant_),
      committer_(*store_, 2 * std::max<std::size_t>(1, worker_settings(config_).workers),
                 [this](const store::StoreBatch& merged, double commit_seconds) {
                   note_committed(merged, commit_seconds);
                 }),
      workers_(config_.pipeline, worker_settings(config_), [this](pipeline::WorkerOutput&& output) {
        store_worker_output(std::move(output));
      }) {
  for (const auto& record : store_->tracks()) {
    // A shared store holds every shard's tracks: resume only ours (another instance owns the
    // rest, and would otherwise see its pending jumps reported twice).
    if (!in_shard(config_, record.object_id)) {
      continue;
    }
    std::string unreadable;
    workers_.restore_track(catalog_store::to_pipeline_track(record, &unreadable));
    if (!unreadable.empty()) {
      // One unreadable track must not keep the daemon from starting: resumed from its head.
      spdlog::error("{}; resuming the track from its last OD only", unreadable);
    }
  }
}

void Daemon::request_stop() {
  stop_requested_ = true;
  stop_.trigger();
}

void Daemon::count_rejection(const std::string& reason) {
  std::lock_guard lock(counters_.rejected_mutex);
  ++counters_.rejected_by_reason[reason];
}

void Daemon::submit(pipeline::PipelineInput input, const ServiceKeepAlive& keep_alive) {
  counters_.states_in++;
  metrics_.state_received();
  bool waited = false;
  // A sample taken from DDS is never dropped: wait for room as long as it takes (the workers
  // always progress, or fail, which submit_for rethrows), telling systemd we are alive.
  while (!workers_.submit_for(input, std::chrono::milliseconds(100))) {
    if (!waited) {
      metrics_.queue_full_wait();
      waited = true;
    }
    update_queue_metrics();
    keep_alive();
  }
}

std::size_t Daemon::take_and_submit(const ServiceKeepAlive& keep_alive) {
  // Into the member buffers, whose capacity stays from one take to the next.
  auto& samples = state_batch_;
  auto& element_sets = element_set_batch_;
  states_.take(config_.max_batch, samples);
  element_sets_.take(config_.max_batch, element_sets);
  for (auto& sample : samples) {
    if (const auto* error = std::get_if<bus::ConversionError>(&sample)) {
      submit({pipeline::make_rejection_event(error->object_id, error->reason, error->detail, "dds"),
              "dds"},
             keep_alive);
      continue;
    }
    submit({std::move(std::get<io::StateRecord>(sample)), "dds"}, keep_alive);
  }
  for (auto& sample : element_sets) {
    if (const auto* error = std::get_if<bus::ConversionError>(&sample)) {
      submit({pipeline::make_rejection_event(error->object_id, error->reason, error->detail,
                                             "dds element set"),
              "dds element set"},
             keep_alive);
      continue;
    }
    // The producer's source names the element set's origin (`argus replay` sends "file:line"),
    // so that events and reports say where it came from as `argus detect` does.
    auto& element_set = std::get<bus::ElementSetRecord>(sample);
    std::string origin = element_set.source.empty() ? "dds" : element_set.source;
    submit({std::move(element_set.tle), std::move(origin)}, keep_alive);
  }
  update_queue_metrics();
  return samples.size() + element_sets.size();
}

void Daemon::store_worker_output(pipeline::WorkerOutput&& output) {
  metrics_.observe_stage(Stage::Pipeline, output.pipeline_seconds);
  store::StoreBatch batch;
  // The debug line's arguments (two UTC conversions) would be computed even when the level
  // drops the line: decide once per batch.
  const bool log_decisions = spdlog::should_log(spdlog::level::debug);
  std::uint64_t accepted = 0;
  for (auto& step : output.steps) {
    if (step.accepted) {
      ++accepted;
    }
    for (const auto& d : step.decisions) {
      if (d.verdict.starts_with("jump")) {
        metrics_.jump_detected();
      }
      if (!log_decisions) {
        continue;
      }
      spdlog::debug(
          "{} {} -> {} ({}): |dr| {:.3f} m |dv| {:.6f} m/s distance {:.3f} "
          "(threshold {:.3f}) driven by {}: {}",
          d.object_id, d.previous_epoch.to_utc_iso(), d.epoch.to_utc_iso(), d.comparison,
          d.test.position_residual_m, d.test.velocity_residual_mps, d.test.distance,
          std::sqrt(d.test.threshold_chi2), d.test.driver, d.verdict);
    }
    catalog_store::add_step(batch, step);
  }
  metrics_.set_tracks(static_cast<double>(workers_.track_count()));
  // To the committer thread: this worker goes on with its next batch while the store commits
  // (group_commit.hpp). The ODs count as accepted once their transaction is durable.
  committer_.submit(std::move(batch), [this, accepted] {
    counters_.states_accepted += accepted;
    metrics_.states_accepted(accepted);
  });
  metrics_.set_queue_depth(fmt::format("worker-{}", output.worker),
                           static_cast<double>(workers_.queue_depth(output.worker)));
}

void Daemon::update_queue_metrics() {
  for (std::size_t k = 0; k < workers_.workers(); ++k) {
    metrics_.set_queue_depth(fmt::format("worker-{}", k),
                             static_cast<double>(workers_.queue_depth(k)));
  }
}

void Daemon::update_reader_metrics() {
  const auto note = [this](const char* topic, const bus::ReaderStatus& status) {
    if (const std::uint64_t lost =
            metrics_.update_dds_reader(topic, status.samples_lost, status.samples_rejected)) {
      spdlog::warn(
          "dds: {} {} sample{} lost before reaching argusd (a producer dropped them, "
          "or a best-effort gap)",
          lost, topic, lost == 1 ? "" : "s");
    }
  };
  note(bus::kOrbitStateTopic, states_.status());
  note(bus::kElementSetTopic, element_sets_.status());
}

void Daemon::commit_and_publish(const store::StoreBatch& batch) {
  // Durable first, then visible: a report on DDS is always in the store.
  const auto commit_start = std::chrono::steady_clock::now();
  try {
    store_->commit(batch);
  } catch (const std::exception&) {
    metrics_.commit_failed();
    throw;
  }
  note_committed(batch, seconds_since(commit_start));
}

void Daemon::note_committed(const store::StoreBatch& batch, double commit_seconds) {
  metrics_.observe_stage(Stage::Commit, commit_seconds);
  if (const std::uint64_t fresh = metrics_.update_store_reconnections(store_->reconnections())) {
    spdlog::warn("store: the connection was lost and re-established ({} time{}); committed once",
                 fresh, fresh == 1 ? "" : "s");
  }
  const auto publish_start = std::chrono::steady_clock::now();
  for (const auto& event : batch.events) {
    counters_.events++;
    metrics_.event_published(event.kind);
    if (event.kind == "rejected") {
      count_rejection(event.reason);
      metrics_.state_rejected(event.reason);
    }
    spdlog::warn("{} {} ({}) from {}: {}", event.object_id.empty() ? "-" : event.object_id,
                 event.kind, event.reason, event.source, event.detail);
    try {
      events_.write(event);
    } catch (const std::exception& e) {
      spdlog::error("publishing a track event failed: {}", e.what());
    }
  }
  for (const auto& report : batch.reports) {
    counters_.reports++;
    metrics_.report_published(report.model);
    spdlog::info("maneuver report {}: object {} between {} and {}, {} dv {:.4f} m/s",
                 report.report_id, report.object_id, report.detected_before.to_utc_iso(),
                 report.detected_after.to_utc_iso(), report.model, report.dv_total_mps);
    reports_.write(report);
  }
  metrics_.observe_stage(Stage::Publish, seconds_since(publish_start));
}

void Daemon::run() {
  bus::WaitSet waitset(participant_);
  waitset.attach(states_.read_condition());
  waitset.attach(element_sets_.read_condition());
  waitset.attach(stop_);
  // Tracks resumed with a pending jump the catalog's clock already passed: report them now.
  {
    store::StoreBatch batch;
    for (auto& step : workers_.flush_expired_before_start()) {
      catalog_store::add_step(batch, step);
    }
    commit_and_publish(batch);
  }
  workers_.start();
  ready_ = true;
  const std::string shard_text =
      config_.shard ? fmt::format(", shard {} of {}", config_.shard->index, config_.shard->count)
                    : "";
  const std::string ready_status = fmt::format(
      "domain {}, store {}{}, {} pipeline worker{}, {} tracks resumed ({} with a pending jump)",
      config_.domain_id, config_.store_url, shard_text, workers_.workers(),
      workers_.workers() == 1 ? "" : "s", workers_.track_count(), workers_.pending_count());
  spdlog::info("argusd ready: {}", ready_status);
  ServiceNotifier service;
  service.ready(ready_status);
  const ServiceKeepAlive keep_alive = [&service] { service.keep_alive(); };
  // Wake at least every second (the stop check), and often enough for a short watchdog.
  const auto wake_every =
      service.watchdog_enabled() ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
  while (!stop_requested_) {
    service.keep_alive();
    update_reader_metrics();
    if (const auto failure = committer_.failure()) {
      metrics_.commit_failed();
      std::rethrow_exception(failure);  // a transaction failed: stop, unacked
    }
    if (const auto failure = workers_.failure()) {
      std::rethrow_exception(failure);  // a worker's pipeline failed: stop, unacked
    }
    const auto triggered = waitset.wait(wake_every);
    if (triggered.contains(stop_)) {
      break;
    }
    while (take_and_submit(keep_alive) > 0) {
      service.keep_alive();  // a long backlog is work, not a hang
    }
  }
  service.stopping("draining what DDS delivered");
  // Drain: everything DDS already delivered is processed and stored before exit.
  std::size_t drained = 0;
  while (const std::size_t n = take_and_submit(keep_alive)) {
    drained += n;
  }
  workers_.join();    // the workers finish their queues (rethrows a failure)
  committer_.join();  // and the store commits what they handed it (rethrows a failure)
  update_reader_metrics();
  waitset.detach(stop_);
  waitset.detach(states_.read_condition());
  waitset.detach(element_sets_.read_condition());
  // Readers of our reports are transient-local, but give live ones a moment to acknowledge.
  reports_.wait_for_acknowledgments(std::chrono::seconds(2));
  std::string rejected;
  {
    std::lock_guard lock(counters_.rejected_mutex);
    for (const auto& [reason, count] : counters_.rejected_by_reason) {
      rejected += fmt::format(" {}={}", reason, count);
    }
  }
  spdlog::info(
      "argusd stopped: {} states in ({} drained at stop), {} accepted, {} reports, {} "
      "events; rejected:{}",
      counters_.states_in.load(), drained, counters_.states_accepted.load(),
      counters_.reports.load(), counters_.events.load(), rejected.empty() ? " none" : rejected);
}

}  // namespace argus::argusd
