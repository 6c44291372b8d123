#include "argus/catalog_store/step_batch.hpp"

#include <cmath>

namespace argus::catalog_store {

pipeline::Track to_pipeline_track(const store::TrackRecord& record,
                                  std::string* unreadable_reason) {
  pipeline::Track track;
  track.object_id = record.object_id;
  track.last_od = record.last_od;
  track.accepted_count = record.accepted_count;
  // The layout version is in the JSON too, so a backend that does not keep the column (or a
  // row written before it existed, version 0 and an empty object) still restores correctly.
  try {
    const nlohmann::json state = nlohmann::json::parse(record.pipeline_state_json, nullptr, false);
    if (state.is_discarded()) {
      throw std::invalid_argument("track '" + record.object_id +
                                  "': pipeline state unreadable: not JSON");
    }
    const int version = state.is_object() ? state.value("version", record.pipeline_state_version)
                                          : record.pipeline_state_version;
    pipeline::restore_track_state(track, state, version);
  } catch (const std::exception& e) {  // unreadable, or a member of the wrong type
    if (unreadable_reason != nullptr) {
      *unreadable_reason = e.what();
    }
    track = pipeline::Track{};
    track.object_id = record.object_id;
    track.last_od = record.last_od;
    track.accepted_count = record.accepted_count;
  }
  return track;
}

store::TrackRecord to_track_record(const pipeline::Track& track) {
  store::TrackRecord record;
  record.object_id = track.object_id;
  record.last_od = track.last_od;
  record.accepted_count = track.accepted_count;
  record.pipeline_state_json = pipeline::track_state_json(track);
  record.pipeline_state_version = pipeline::kTrackStateVersion;
  if (track.pending) {
    record.pending_epoch = track.pending->latest().od.state.epoch;
  }
  return record;
}

store::ResidualRecord to_residual_record(const pipeline::Decision& decision) {
  store::ResidualRecord r;
  r.object_id = decision.object_id;
  r.epoch = decision.epoch;
  r.previous_epoch = decision.previous_epoch;
  r.comparison = decision.comparison;
  r.test = decision.test.test;
  r.distance_sigma = decision.test.distance;
  const double threshold_chi2 = decision.test.threshold_chi2;
  r.threshold_sigma = threshold_chi2 > 0.0 ? std::sqrt(threshold_chi2) : 0.0;
  r.position_residual_m = decision.test.position_residual_m;
  r.velocity_residual_mps = decision.test.velocity_residual_mps;
  r.verdict = decision.verdict;
  return r;
}

void add_step(store::StoreBatch& batch, pipeline::StepResult& step) {
  if (step.updated_track) {
    std::erase_if(batch.tracks, [&](const store::TrackRecord& t) {
      return t.object_id == step.updated_track->object_id;
    });
    batch.tracks.push_back(to_track_record(*step.updated_track));
  }
  for (auto& report : step.reports) {
    batch.reports.push_back(std::move(report));
  }
  for (auto& event : step.events) {
    batch.events.push_back(std::move(event));
  }
  for (const auto& decision : step.decisions) {
    batch.residuals.push_back(to_residual_record(decision));
  }
}

}  // namespace argus::catalog_store
