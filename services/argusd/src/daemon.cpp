#include "daemon.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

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

}  // namespace

Daemon::Daemon(DaemonConfig config, std::unique_ptr<store::Store> store)
    : config_(std::move(config)),
      store_(std::move(store)),
      pipeline_(config_.pipeline),
      participant_(config_.domain_id),
      states_(participant_, od_reader_options(config_)),
      element_sets_(participant_, od_reader_options(config_)),
      reports_(participant_),
      events_(participant_),
      stop_(participant_) {
  for (const auto& record : store_->tracks()) {
    // A shared store holds every shard's tracks: resume only ours (another instance owns the
    // rest, and would otherwise see its pending jumps reported twice).
    if (!in_shard(config_, record.object_id)) continue;
    std::string unreadable;
    pipeline_.restore_track(catalog_store::to_pipeline_track(record, &unreadable));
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

std::size_t Daemon::process_available() {
  auto samples = states_.take(config_.max_batch);
  auto element_sets = element_sets_.take(config_.max_batch);
  if (samples.empty() && element_sets.empty()) {
    return 0;
  }
  const auto pipeline_start = std::chrono::steady_clock::now();
  metrics_.set_queue_depth("dds_batch", static_cast<double>(samples.size() + element_sets.size()));
  store::StoreBatch batch;
  auto run_step = [&](pipeline::StepResult step) {
    if (step.accepted) {
      counters_.states_accepted++;
      metrics_.state_accepted();
    }
    for (const auto& d : step.decisions) {
      if (d.verdict.starts_with("jump")) {
        metrics_.jump_detected();
      }
      spdlog::debug(
          "{} {} -> {} ({}): |dr| {:.3f} m |dv| {:.6f} m/s distance {:.3f} "
          "(threshold {:.3f}) driven by {}: {}",
          d.object_id, d.previous_epoch.to_utc_iso(), d.epoch.to_utc_iso(), d.comparison,
          d.test.position_residual_m, d.test.velocity_residual_mps, d.test.distance,
          std::sqrt(d.test.threshold_chi2), d.test.driver, d.verdict);
    }
    catalog_store::add_step(batch, step);
  };
  for (auto& sample : samples) {
    counters_.states_in++;
    metrics_.state_received();
    if (const auto* error = std::get_if<bus::ConversionError>(&sample)) {
      batch.events.push_back(
          pipeline::make_rejection_event(error->object_id, error->reason, error->detail, "dds"));
      continue;
    }
    run_step(pipeline_.ingest(std::get<io::StateRecord>(sample), "dds"));
  }
  for (auto& sample : element_sets) {
    counters_.states_in++;
    metrics_.state_received();
    if (const auto* error = std::get_if<bus::ConversionError>(&sample)) {
      batch.events.push_back(pipeline::make_rejection_event(error->object_id, error->reason,
                                                            error->detail, "dds element set"));
      continue;
    }
    // The producer's source names the element set's origin (`argus replay` sends "file:line"),
    // so that events and reports say where it came from as `argus detect` does.
    const auto& element_set = std::get<bus::ElementSetRecord>(sample);
    run_step(pipeline_.ingest_tle(element_set.tle,
                                  element_set.source.empty() ? "dds" : element_set.source));
  }
  // Pending jumps the catalog's clock has passed by more than the timeout: unconfirmed reports.
  if (const auto now = pipeline_.latest_epoch()) {
    for (auto& step : pipeline_.flush_expired(*now)) {
      catalog_store::add_step(batch, step);
    }
  }
  metrics_.observe_stage(Stage::Pipeline, seconds_since(pipeline_start));
  metrics_.set_tracks(static_cast<double>(pipeline_.track_count()));
  commit_and_publish(batch);
  metrics_.set_queue_depth("dds_batch", 0.0);
  return samples.size() + element_sets.size();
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
  metrics_.observe_stage(Stage::Commit, seconds_since(commit_start));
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
  if (const auto now = pipeline_.latest_epoch()) {
    store::StoreBatch batch;
    for (auto& step : pipeline_.flush_expired(*now)) {
      catalog_store::add_step(batch, step);
    }
    commit_and_publish(batch);
  }
  ready_ = true;
  const std::string shard_text =
      config_.shard ? fmt::format(", shard {} of {}", config_.shard->index, config_.shard->count)
                    : "";
  const std::string ready_status = fmt::format(
      "domain {}, store {}{}, {} tracks resumed ({} with a pending jump)", config_.domain_id,
      config_.store_url, shard_text, pipeline_.track_count(), pipeline_.pending_count());
  spdlog::info("argusd ready: {}", ready_status);
  ServiceNotifier service;
  service.ready(ready_status);
  // Wake at least every second (the stop check), and often enough for a short watchdog.
  const auto wake_every =
      service.watchdog_enabled() ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
  while (!stop_requested_) {
    service.keep_alive();
    const auto triggered = waitset.wait(wake_every);
    if (triggered.contains(stop_)) {
      break;
    }
    while (process_available() > 0) {
      service.keep_alive();  // a long backlog is work, not a hang
    }
  }
  service.stopping("draining what DDS delivered");
  // Drain: everything DDS already delivered is processed and stored before exit.
  std::size_t drained = 0;
  while (const std::size_t n = process_available()) {
    drained += n;
  }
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
