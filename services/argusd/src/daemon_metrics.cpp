#include "daemon_metrics.hpp"

#include <prometheus/text_serializer.h>

#include <algorithm>
#include <sstream>

namespace argus::argusd {

namespace {

// From 10 us (a rejected sample) to 10 s (a full estimation with several models, or a commit
// waiting out a database reconnection): roughly three buckets per decade.
prometheus::Histogram::BucketBoundaries stage_buckets() {
  return {1e-5, 2.5e-5, 5e-5, 1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 5e-3,
          1e-2, 2.5e-2, 5e-2, 0.1,  0.25,   0.5,  1.0,  2.5,    10.0};
}

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::Pipeline:
      return "pipeline";
    case Stage::Commit:
      return "commit";
    case Stage::Publish:
      return "publish";
  }
  return "unknown";
}

}  // namespace

DaemonMetrics::DaemonMetrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      states_received_(prometheus::BuildCounter()
                           .Name("argus_states_received_total")
                           .Help("OrbitState samples (and unreadable samples) taken from DDS")
                           .Register(*registry_)
                           .Add({})),
      states_accepted_(prometheus::BuildCounter()
                           .Name("argus_states_accepted_total")
                           .Help("ODs that passed validation and now head or extend a track")
                           .Register(*registry_)
                           .Add({})),
      states_rejected_(prometheus::BuildCounter()
                           .Name("argus_states_rejected_total")
                           .Help("Inputs refused, by reason (each also published as a TrackEvent)")
                           .Register(*registry_)),
      jumps_(prometheus::BuildCounter()
                 .Name("argus_jumps_total")
                 .Help("OD pairs the dynamics could not explain")
                 .Register(*registry_)
                 .Add({})),
      reports_(prometheus::BuildCounter()
                   .Name("argus_reports_total")
                   .Help("Maneuver reports committed and published, by model")
                   .Register(*registry_)),
      events_(prometheus::BuildCounter()
                  .Name("argus_track_events_total")
                  .Help("Track events committed and published, by kind")
                  .Register(*registry_)),
      commit_failures_(prometheus::BuildCounter()
                           .Name("argus_store_commit_failures_total")
                           .Help("Store commits that failed (the batch was not acknowledged)")
                           .Register(*registry_)
                           .Add({})),
      store_reconnections_(prometheus::BuildCounter()
                               .Name("argus_store_reconnections_total")
                               .Help("Lost store connections re-established without losing work")
                               .Register(*registry_)
                               .Add({})),
      stage_seconds_(prometheus::BuildHistogram()
                         .Name("argus_stage_seconds")
                         .Help("Wall time per batch in each stage: pipeline, commit, publish")
                         .Register(*registry_)),
      dds_samples_lost_(prometheus::BuildCounter()
                            .Name("argus_dds_samples_lost_total")
                            .Help("OD samples a DDS reader never received (lost upstream: a "
                                  "writer dropped them or a best-effort gap), by topic")
                            .Register(*registry_)),
      dds_samples_rejected_(prometheus::BuildCounter()
                                .Name("argus_dds_samples_rejected_total")
                                .Help("OD samples refused at a reader's KEEP_ALL bound and held "
                                      "back by the reliable writer (not lost), by topic")
                                .Register(*registry_)),
      queue_full_waits_(prometheus::BuildCounter()
                            .Name("argus_queue_full_waits_total")
                            .Help("Times the DDS reader thread waited for room in a pipeline "
                                  "worker's queue (back-pressure)")
                            .Register(*registry_)
                            .Add({})),
      queue_depth_(prometheus::BuildGauge()
                       .Name("argus_queue_depth")
                       .Help("Samples waiting in each internal queue")
                       .Register(*registry_)),
      tracks_(prometheus::BuildGauge()
                  .Name("argus_tracks")
                  .Help("Objects with a track")
                  .Register(*registry_)
                  .Add({})) {}

void DaemonMetrics::state_rejected(const std::string& reason) {
  states_rejected_.Add({{"reason", reason}}).Increment();
}

void DaemonMetrics::report_published(const std::string& model) {
  reports_.Add({{"model", model}}).Increment();
}

void DaemonMetrics::event_published(const std::string& kind) {
  events_.Add({{"kind", kind}}).Increment();
}

void DaemonMetrics::observe_stage(Stage stage, double seconds) {
  stage_seconds_.Add({{"stage", stage_name(stage)}}, stage_buckets()).Observe(seconds);
}

void DaemonMetrics::set_queue_depth(const std::string& queue, double depth) {
  queue_depth_.Add({{"queue", queue}}).Set(depth);
}

std::uint64_t DaemonMetrics::update_store_reconnections(std::uint64_t total) {
  const std::lock_guard lock(store_reconnections_mutex_);
  const std::uint64_t fresh =
      total > store_reconnections_seen_ ? total - store_reconnections_seen_ : 0;
  store_reconnections_seen_ = std::max(store_reconnections_seen_, total);
  store_reconnections_.Increment(static_cast<double>(fresh));
  return fresh;
}

std::uint64_t DaemonMetrics::update_dds_reader(const std::string& topic, std::uint64_t lost_total,
                                               std::uint64_t rejected_total) {
  // Counters only go up: add the difference to what was already counted.
  auto& lost = dds_samples_lost_.Add({{"topic", topic}});
  auto& rejected = dds_samples_rejected_.Add({{"topic", topic}});
  const auto counted_lost = static_cast<std::uint64_t>(lost.Value());
  const std::uint64_t fresh_lost = lost_total > counted_lost ? lost_total - counted_lost : 0;
  lost.Increment(static_cast<double>(fresh_lost));
  const auto counted_rejected = static_cast<std::uint64_t>(rejected.Value());
  if (rejected_total > counted_rejected) {
    rejected.Increment(static_cast<double>(rejected_total - counted_rejected));
  }
  return fresh_lost;
}

std::string DaemonMetrics::prometheus_text() const {
  std::ostringstream out;
  prometheus::TextSerializer().Serialize(out, registry_->Collect());
  return out.str();
}

}  // namespace argus::argusd
