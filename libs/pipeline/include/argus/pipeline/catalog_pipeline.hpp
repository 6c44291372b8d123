#pragma once
// The catalog pipeline: validate -> track -> predict -> test -> estimate -> report.
//
// It is synchronous and knows nothing of DDS or storage: argusd feeds it samples and persists
// what each step returns before acknowledging; `argus detect` feeds it file lines. One instance
// keeps the tracks of many objects; a caller that runs several threads gives each object to one
// instance only (per-object order matters).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/propagator.hpp"
#include "argus/io/records.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/pipeline/config.hpp"

namespace argus::pipeline {

// What the pipeline remembers of one object.
struct Track {
  std::string object_id;
  io::StateRecord last_od;  // in GCRF, covariance (if any) in GCRF
  std::uint64_t accepted_count = 0;
};

// One decision about one OD pair, for `argus detect --explain` and the daemon's debug log.
struct Decision {
  std::string object_id;
  astro::Epoch previous_epoch;
  astro::Epoch epoch;
  maneuver::JumpTestResult test;
  maneuver::FixedThresholds thresholds;
  std::string verdict;  // "consistent" | "jump"
};

// Everything one ingest produced. The caller stores reports, events and the updated track in
// one transaction, then publishes.
struct StepResult {
  bool accepted = false;  // the OD now heads its track
  std::vector<io::ManeuverReport> reports;
  std::vector<io::TrackEvent> events;
  std::optional<Track> updated_track;
  std::optional<Decision> decision;
};

class CatalogPipeline {
 public:
  explicit CatalogPipeline(PipelineConfig config);

  // Resume a track from the store (daemon restart).
  void restore_track(Track track);
  // Process one OD. `origin` says where it came from ("file.jsonl:12", "dds") for events.
  StepResult ingest(const io::StateRecord& od, const std::string& origin);

  const Track* track(const std::string& object_id) const;
  std::size_t track_count() const { return tracks_.size(); }
  const PipelineConfig& config() const { return config_; }

 private:
  StepResult start_track(io::StateRecord od);
  StepResult compare_with_track(Track& track, io::StateRecord od, const std::string& origin);
  astro::Matrix6d covariance_or_default(const io::StateRecord& od) const;

  PipelineConfig config_;
  astro::Propagator propagator_;
  std::map<std::string, Track, std::less<>> tracks_;
};

// A TrackEvent for an input that failed before it became a record (a bad JSON line, a DDS sample
// that did not convert).
io::TrackEvent make_rejection_event(std::string object_id, std::string reason, std::string detail,
                                    std::string origin);

// Deterministic report id: the same object and OD pair always give the same id, so a replayed
// input upserts instead of duplicating.
std::string make_report_id(const std::string& object_id, astro::Epoch before, astro::Epoch after);

}  // namespace argus::pipeline
