#include "argus/pipeline/catalog_pipeline.hpp"

#include <fmt/format.h>

#include "argus/maneuver/single_impulse.hpp"
#include "argus/pipeline/validate.hpp"
#include "frame_conversion.hpp"

namespace argus::pipeline {
namespace {

nlohmann::json to_json_array(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

bool same_state(const astro::CartesianState& a, const astro::CartesianState& b,
                const PipelineConfig& config) {
  return (a.position_m - b.position_m).norm() <= config.duplicate_position_tolerance_m &&
         (a.velocity_mps - b.velocity_mps).norm() <= config.duplicate_velocity_tolerance_mps;
}

io::TrackEvent make_event(const io::StateRecord& od, std::string kind, std::string reason,
                          std::string detail, const std::string& origin) {
  io::TrackEvent event;
  event.object_id = od.object_id;
  event.epoch = od.state.epoch;
  event.kind = std::move(kind);
  event.reason = std::move(reason);
  event.detail = std::move(detail);
  event.source = origin;
  return event;
}

}  // namespace

io::TrackEvent make_rejection_event(std::string object_id, std::string reason, std::string detail,
                                    std::string origin) {
  io::TrackEvent event;
  event.object_id = std::move(object_id);
  event.kind = "rejected";
  event.reason = std::move(reason);
  event.detail = std::move(detail);
  event.source = std::move(origin);
  return event;
}

std::string make_report_id(const std::string& object_id, astro::Epoch before, astro::Epoch after) {
  // FNV-1a, 64 bit: stable across platforms and releases, which std::hash is not.
  std::uint64_t hash = 14695981039346656037ULL;
  auto mix = [&hash](std::string_view bytes) {
    for (const char c : bytes) {
      hash ^= static_cast<unsigned char>(c);
      hash *= 1099511628211ULL;
    }
  };
  mix(object_id);
  mix(fmt::format("|{}|{}", before.tai_ns(), after.tai_ns()));
  return fmt::format("{}-{:016x}", object_id, hash);
}

CatalogPipeline::CatalogPipeline(PipelineConfig config)
    : config_(config),
      propagator_(astro::make_force_model(config_.force_model), config_.integrator) {}

void CatalogPipeline::restore_track(Track track) {
  std::string id = track.object_id;
  tracks_.insert_or_assign(std::move(id), std::move(track));
}

const Track* CatalogPipeline::track(const std::string& object_id) const {
  const auto it = tracks_.find(object_id);
  return it == tracks_.end() ? nullptr : &it->second;
}

astro::Matrix6d CatalogPipeline::covariance_or_default(const io::StateRecord& od) const {
  if (od.covariance) {
    return *od.covariance;
  }
  astro::Matrix6d c = astro::Matrix6d::Zero();
  const double sp = config_.default_position_sigma_m;
  const double sv = config_.default_velocity_sigma_mps;
  c.diagonal() << sp * sp, sp * sp, sp * sp, sv * sv, sv * sv, sv * sv;
  return c;
}

StepResult CatalogPipeline::ingest(const io::StateRecord& input, const std::string& origin) {
  if (auto rejection = validate_state(input)) {
    StepResult result;
    result.events.push_back(
        make_event(input, "rejected", rejection->reason, rejection->detail, origin));
    return result;
  }
  io::StateRecord od;
  try {
    od = detail::record_in_gcrf(input);
  } catch (const std::exception& e) {
    StepResult result;
    result.events.push_back(
        make_event(input, "rejected", "unsupported-frame",
                   fmt::format("frame {}: {}", astro::to_string(input.frame), e.what()), origin));
    return result;
  }
  const auto it = tracks_.find(od.object_id);
  if (it == tracks_.end()) {
    return start_track(std::move(od));
  }
  return compare_with_track(it->second, std::move(od), origin);
}

StepResult CatalogPipeline::start_track(io::StateRecord od) {
  Track track{od.object_id, std::move(od), 1};
  StepResult result;
  result.accepted = true;
  result.updated_track = track;
  std::string id = track.object_id;
  tracks_.insert_or_assign(std::move(id), std::move(track));
  return result;
}

StepResult CatalogPipeline::compare_with_track(Track& track, io::StateRecord od,
                                               const std::string& origin) {
  StepResult result;
  const astro::Epoch previous_epoch = track.last_od.state.epoch;
  const astro::Epoch epoch = od.state.epoch;

  if (epoch == previous_epoch) {
    if (same_state(track.last_od.state, od.state, config_)) {
      result.events.push_back(make_event(od, "duplicate", "duplicate",
                                         "same epoch and state as the track's last OD", origin));
    } else {
      result.events.push_back(
          make_event(od, "rejected", "conflicting-epoch",
                     fmt::format("same epoch as the track's last OD, but {:.3f} m away",
                                 (track.last_od.state.position_m - od.state.position_m).norm()),
                     origin));
    }
    return result;
  }
  if (epoch < previous_epoch) {
    // The skeleton keeps only the last OD; the track history that lets an older OD be checked
    // arrives with the statistical detector (issue 4). Until then it is rejected, never dropped
    // silently.
    result.events.push_back(make_event(od, "rejected", "older-than-track",
                                       fmt::format("epoch {} is before the track's last OD at {}",
                                                   epoch.to_utc_iso(), previous_epoch.to_utc_iso()),
                                       origin));
    return result;
  }
  const double gap_s = epoch.seconds_since(previous_epoch);
  if (gap_s > config_.max_prediction_gap_s) {
    result.events.push_back(
        make_event(od, "lost", "gap-too-long",
                   fmt::format("{:.1f} days since the last OD (limit {:.1f}); track restarted",
                               gap_s / 86400, config_.max_prediction_gap_s / 86400),
                   origin));
    track = Track{od.object_id, od, track.accepted_count + 1};
    result.accepted = true;
    result.updated_track = track;
    return result;
  }

  // Predict the prior OD to the new epoch; carry its covariance through the STM.
  const astro::StateWithStm predicted = propagator_.propagate_with_stm(track.last_od.state, epoch);
  const astro::Matrix6d residual_covariance =
      propagator_.propagate_covariance(covariance_or_default(track.last_od), predicted.stm) +
      covariance_or_default(od);
  Decision decision{od.object_id,
                    previous_epoch,
                    epoch,
                    maneuver::test_jump_fixed_thresholds(predicted.state, od.state,
                                                         residual_covariance, config_.thresholds),
                    config_.thresholds,
                    "consistent"};

  if (decision.test.is_jump) {
    decision.verdict = "jump";
    const auto impulse = maneuver::estimate_impulse_at_orbit_intersection(
        propagator_, track.last_od.state, od.state);
    io::ManeuverReport report;
    report.report_id = make_report_id(od.object_id, previous_epoch, epoch);
    report.object_id = od.object_id;
    report.detected_before = previous_epoch;
    report.detected_after = epoch;
    report.model = "impulsive-1";
    io::Burn burn;
    burn.start = impulse.epoch;
    burn.dv_rtn_mps = impulse.dv_rtn_mps;
    report.burns.push_back(burn);
    report.dv_total_mps = impulse.dv_mps();
    report.fit.chi2_before = decision.test.chi2;
    // The prior OD through the estimated impulse, compared with the new OD: what one impulse
    // leaves unexplained (0 when the orbits intersect exactly).
    report.fit.chi2_after =
        maneuver::residual_chi2(maneuver::apply_impulse(propagator_, impulse, epoch), od.state,
                                residual_covariance)
            .value_or(0.0);
    report.fit.iterations = 0;
    report.fit.method = maneuver::kOrbitIntersectionMethod;
    report.post_state = io::PostState{astro::Frame::GCRF, od.state, od.covariance};
    // Reported at once: confirmation by the following OD arrives with issue 4.
    report.confirmed = false;
    report.extensions["detection"] = {
        {"test", "fixed-thresholds"},
        {"position_residual_rtn_m", to_json_array(decision.test.position_residual_rtn_m)},
        {"velocity_residual_rtn_mps", to_json_array(decision.test.velocity_residual_rtn_mps)},
        {"position_threshold_m", config_.thresholds.position_m},
        {"velocity_threshold_mps", config_.thresholds.velocity_mps},
        {"driver", decision.test.driver},
        {"orbit_miss_distance_m", impulse.miss_distance_m},
        {"origin", origin}};
    result.reports.push_back(std::move(report));
  }
  // Either way the new OD heads the track: after a jump it is the post-maneuver orbit.
  track.last_od = std::move(od);
  track.accepted_count += 1;
  result.accepted = true;
  result.updated_track = track;
  result.decision = std::move(decision);
  return result;
}

}  // namespace argus::pipeline
