#pragma once
// Pipeline results <-> store records: one conversion for argusd and `argus detect --store`, so
// that a catalog stored offline and one stored by the daemon are the same rows.
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/store/store.hpp"

namespace argus::catalog_store {

// A stored track as the pipeline resumes it (daemon restart). A pipeline state that cannot be
// read resumes the track from its last OD only (logged by the caller through `on_unreadable`'s
// message), so that one bad row never keeps the daemon from starting.
pipeline::Track to_pipeline_track(const store::TrackRecord& record,
                                  std::string* unreadable_reason = nullptr);
store::TrackRecord to_track_record(const pipeline::Track& track);
// The store's record of one jump test of an OD pair (the residual history the dashboard and
// `argus plot` draw): distance and threshold in sigmas.
store::ResidualRecord to_residual_record(const pipeline::Decision& decision);

// Adds one pipeline step to a batch: one track record per object per batch (the latest state
// wins), reports and events appended, one residual per decision. Moves the step's reports and
// events out.
void add_step(store::StoreBatch& batch, pipeline::StepResult& step);

}  // namespace argus::catalog_store
