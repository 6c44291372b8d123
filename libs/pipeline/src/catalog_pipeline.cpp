#include "argus/pipeline/catalog_pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "argus/astro/elements.hpp"
#include "argus/entry/reentry_prediction.hpp"
#include "argus/io/fnv1a.hpp"
#include "argus/io/json_writer.hpp"
#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/maneuver/chi_square.hpp"
#include "argus/maneuver/first_guess.hpp"
#include "argus/maneuver/model_choice.hpp"
#include "argus/maneuver/single_impulse.hpp"
#include "argus/maneuver/straddling_maneuvers.hpp"
#include "argus/maneuver/tle_delta_v.hpp"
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
  if (has_utc_date(od.state.epoch)) {
    event.epoch = od.state.epoch;  // else the event could not be stored (a bad-epoch rejection)
  }
  event.kind = std::move(kind);
  event.reason = std::move(reason);
  event.detail = std::move(detail);
  event.source = origin;
  return event;
}

maneuver::OdSample sample_of(const io::StateRecord& od) {
  return {od.state, od.covariance, od.drag_m2kg, od.srp_m2kg};
}

// The TLE path's result on the state path's scale: distance^2 as chi2, threshold^2.
maneuver::JumpTestResult as_jump_test(const maneuver::TleJumpResult& tle) {
  maneuver::JumpTestResult test;
  test.test = "tle-sgp4";
  test.position_residual_rtn_m = tle.position_residual_rtn_m;
  test.velocity_residual_rtn_mps = tle.velocity_residual_rtn_mps;
  test.position_residual_m = tle.position_residual_rtn_m.norm();
  test.velocity_residual_mps = tle.velocity_residual_rtn_mps.norm();
  test.distance = tle.distance;
  test.chi2 = tle.distance * tle.distance;
  test.threshold_chi2 = tle.element_threshold_sigma * tle.element_threshold_sigma;
  test.is_jump = tle.is_jump;
  test.driver = tle.driver;
  return test;
}

nlohmann::json decision_json(const Decision& d) {
  nlohmann::json j = {
      {"test", d.test.test},
      {"comparison", d.comparison},
      {"from", d.previous_epoch.to_utc_iso(6)},
      {"to", d.epoch.to_utc_iso(6)},
      {"distance", d.test.distance},
      {"chi2", d.test.chi2},
      {"threshold_chi2", d.test.threshold_chi2},
      {"position_residual_rtn_m", to_json_array(d.test.position_residual_rtn_m)},
      {"velocity_residual_rtn_mps", to_json_array(d.test.velocity_residual_rtn_mps)},
      {"driver", d.test.driver},
      {"verdict", d.verdict}};
  if (d.tle) {
    j["semi_major_axis_jump_m"] = d.tle->semi_major_axis_jump_m;
    j["semi_major_axis_sigma_m"] = d.tle->semi_major_axis_sigma_m;
    j["inclination_jump_deg"] = d.tle->inclination_jump_deg;
    j["inclination_sigma_deg"] = d.tle->inclination_sigma_deg;
    j["position_chi2"] = d.tle->position_chi2;
    j["position_threshold_chi2"] = d.tle->position_threshold_chi2;
  }
  return j;
}

std::string describe(const Decision& d) {
  return fmt::format("{} -> {}: distance {:.2f} (threshold {:.2f}), driver {}",
                     d.previous_epoch.to_utc_iso(), d.epoch.to_utc_iso(), d.test.distance,
                     std::sqrt(d.test.threshold_chi2), d.test.driver);
}

// --- track state JSON ---------------------------------------------------------------------

nlohmann::json tle_to_json(const io::Tle& t) {
  return {{"name", t.name},
          {"catalog_number", t.catalog_number},
          {"classification", std::string(1, t.classification)},
          {"international_designator", t.international_designator},
          {"epoch_year", t.epoch_year},
          {"epoch_day_of_year", t.epoch_day_of_year},
          {"mean_motion_dot_revpd2", t.mean_motion_dot_revpd2},
          {"mean_motion_ddot_revpd3", t.mean_motion_ddot_revpd3},
          {"bstar_per_earth_radii", t.bstar_per_earth_radii},
          {"ephemeris_type", t.ephemeris_type},
          {"element_set_number", t.element_set_number},
          {"inclination_deg", t.inclination_deg},
          {"raan_deg", t.raan_deg},
          {"eccentricity", t.eccentricity},
          {"arg_perigee_deg", t.arg_perigee_deg},
          {"mean_anomaly_deg", t.mean_anomaly_deg},
          {"mean_motion_revpd", t.mean_motion_revpd},
          {"revolution_number", t.revolution_number}};
}

io::Tle tle_from_json(const nlohmann::json& j) {
  io::Tle t;
  t.name = j.at("name").get<std::string>();
  t.catalog_number = j.at("catalog_number").get<std::uint32_t>();
  const auto classification = j.at("classification").get<std::string>();
  t.classification = classification.empty() ? 'U' : classification.front();
  t.international_designator = j.at("international_designator").get<std::string>();
  t.epoch_year = j.at("epoch_year").get<int>();
  t.epoch_day_of_year = j.at("epoch_day_of_year").get<double>();
  t.mean_motion_dot_revpd2 = j.at("mean_motion_dot_revpd2").get<double>();
  t.mean_motion_ddot_revpd3 = j.at("mean_motion_ddot_revpd3").get<double>();
  t.bstar_per_earth_radii = j.at("bstar_per_earth_radii").get<double>();
  t.ephemeris_type = j.at("ephemeris_type").get<int>();
  t.element_set_number = j.at("element_set_number").get<int>();
  t.inclination_deg = j.at("inclination_deg").get<double>();
  t.raan_deg = j.at("raan_deg").get<double>();
  t.eccentricity = j.at("eccentricity").get<double>();
  t.arg_perigee_deg = j.at("arg_perigee_deg").get<double>();
  t.mean_anomaly_deg = j.at("mean_anomaly_deg").get<double>();
  t.mean_motion_revpd = j.at("mean_motion_revpd").get<double>();
  t.revolution_number = j.at("revolution_number").get<int>();
  return t;
}

// States go through the state-line codec, which round-trips every double bit for bit: the
// stored OD is its state line, as a string.
void write_track_od(io::JsonWriter& w, const TrackOd& od) {
  w.begin_object();
  w.key("od");
  w.string(io::format_state_line(od.od));
  w.key("origin");
  w.string(od.origin);
  if (od.tle) {
    w.key("tle");
    w.value(tle_to_json(*od.tle));
  }
  w.end_object();
}

TrackOd track_od_from_json(const nlohmann::json& j) {
  TrackOd od;
  od.od = io::parse_state_line(j.at("od").get<std::string>());
  od.origin = j.at("origin").get<std::string>();
  if (j.contains("tle")) {
    od.tle = tle_from_json(j.at("tle"));
  }
  return od;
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

namespace {

// A report's burns as the hypothesis they were refined as (the report's model and burns).
maneuver::ManeuverHypothesis hypothesis_of_report(const io::ManeuverReport& report) {
  maneuver::ManeuverHypothesis h;
  const auto model = maneuver::parse_maneuver_model(report.model);
  if (!model || static_cast<std::size_t>(maneuver::burn_count(*model)) != report.burns.size()) {
    throw std::invalid_argument(fmt::format("report {}: {} with {} burns cannot be refitted",
                                            report.report_id, report.model, report.burns.size()));
  }
  h.model = *model;
  for (const io::Burn& b : report.burns) {
    h.burns.push_back({b.start, b.duration_s, b.dv_rtn_mps});
  }
  h.method = "the report's burns from its first post ODs";
  return h;
}

// One long burn that `cut` falls in as two arcs meeting there, each with its share of the dv: a
// start for two long burns with that OD between them. None when the burn does not span `cut`.
std::optional<maneuver::ManeuverHypothesis> long_burn_cut_at(const maneuver::BurnHypothesis& burn,
                                                             astro::Epoch cut) {
  const double first_s = cut.seconds_since(burn.start);
  if (!(first_s > 0.0 && first_s < burn.duration_s)) {
    return std::nullopt;
  }
  const double share = first_s / burn.duration_s;
  maneuver::ManeuverHypothesis arcs;
  arcs.model = maneuver::ManeuverModel::LowThrust2;
  arcs.burns = {{burn.start, first_s, burn.dv_rtn_mps * share},
                {cut, burn.duration_s - first_s, burn.dv_rtn_mps * (1.0 - share)}};
  arcs.method = "the report's long burn cut in two at the OD inside it";
  return arcs;
}

}  // namespace

std::string make_report_id(const std::string& object_id, astro::Epoch before, astro::Epoch after) {
  // FNV-1a 64 (io/fnv1a.hpp): stable across platforms and releases, which std::hash is not.
  const std::uint64_t hash =
      io::fnv1a_64(fmt::format("|{}|{}", before.tai_ns(), after.tai_ns()), io::fnv1a_64(object_id));
  return fmt::format("{}-{:016x}", object_id, hash);
}

std::string track_state_json(const Track& track) {
  // Written as text, member by member: argusd stores every track it changes, and building a
  // nlohmann DOM of the state and dumping it took ~5 % of its CPU (perf, the 50 000-object
  // catalog of tools/bench/e2e_bench.sh: the whole track serialisation 11.6 % -> 7.3 %).
  io::JsonWriter w;
  w.begin_object();
  w.key("version");
  w.integer(kTrackStateVersion);
  w.key("last_origin");
  w.string(track.last_origin);
  if (track.last_tle) {
    w.key("last_tle");
    w.value(tle_to_json(*track.last_tle));
  }
  w.key("history");
  w.begin_array();
  for (const auto& od : track.history) {
    write_track_od(w, od);
  }
  w.end_array();
  if (track.pending) {
    w.key("pending");
    w.begin_object();
    w.key("jump");
    write_track_od(w, track.pending->jump);
    w.key("report");
    w.string(io::format_report_line(track.pending->report));
    if (track.pending->next) {
      w.key("next");
      write_track_od(w, *track.pending->next);
    }
    if (track.pending->through_jump_od) {
      w.key("through_jump_od");
      w.string(io::format_report_line(*track.pending->through_jump_od));
    }
    w.end_object();
  }
  if (track.revisable) {
    w.key("revisable");
    w.string(io::format_report_line(*track.revisable));
  }
  if (!track.tle_residuals.empty()) {
    w.key("tle_residuals");
    w.begin_array();
    for (const auto& r : track.tle_residuals) {
      w.begin_array();
      w.number(r.gap_days);
      w.number(r.semi_major_axis_jump_m);
      w.number(r.inclination_jump_deg);
      for (Eigen::Index i = 0; i < 3; ++i) {
        w.number(r.position_residual_rtn_m[i]);
      }
      w.end_array();
    }
    w.end_array();
  }
  w.key("duplicate_count");
  w.unsigned_integer(track.duplicate_count);
  w.key("outlier_count");
  w.unsigned_integer(track.outlier_count);
  w.end_object();
  return w.take();
}

void restore_track_state(Track& track, const nlohmann::json& state, int version) {
  if (version == 0 || state.empty()) {
    return;  // a track stored before issue 4: head only
  }
  if (version != 1 && version != kTrackStateVersion) {
    throw std::invalid_argument(
        fmt::format("track '{}': pipeline state version {} unknown", track.object_id, version));
  }
  try {
    track.last_origin = state.value("last_origin", std::string{});
    if (state.contains("last_tle")) {
      track.last_tle = tle_from_json(state.at("last_tle"));
    }
    track.history.clear();
    for (const auto& od : state.at("history")) {
      track.history.push_back(track_od_from_json(od));
    }
    if (state.contains("pending")) {
      const auto& pending = state.at("pending");
      track.pending = PendingJump{track_od_from_json(pending.at("jump")),
                                  io::parse_report_line(pending.at("report").get<std::string>()),
                                  std::nullopt, std::nullopt};
      if (pending.contains("next")) {
        track.pending->next = track_od_from_json(pending.at("next"));
      }
      if (pending.contains("through_jump_od")) {
        track.pending->through_jump_od =
            io::parse_report_line(pending.at("through_jump_od").get<std::string>());
      }
    }
    if (state.contains("revisable")) {
      track.revisable = io::parse_report_line(state.at("revisable").get<std::string>());
    }
    track.tle_residuals.clear();
    if (version >= 2 && state.contains("tle_residuals")) {
      for (const auto& r : state.at("tle_residuals")) {
        track.tle_residuals.push_back(maneuver::TleResidualSample{
            r.at(0).get<double>(), r.at(1).get<double>(), r.at(2).get<double>(),
            Eigen::Vector3d(r.at(3).get<double>(), r.at(4).get<double>(), r.at(5).get<double>())});
      }
    }
    track.duplicate_count = state.value("duplicate_count", std::uint64_t{0});
    track.outlier_count = state.value("outlier_count", std::uint64_t{0});
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        fmt::format("track '{}': pipeline state unreadable: {}", track.object_id, e.what()));
  }
}

CatalogPipeline::CatalogPipeline(PipelineConfig config)
    : config_(std::move(config)),
      detector_(config_.test, config_.integrator),
      tle_detector_(config_.tle) {}

void CatalogPipeline::restore_track(Track track) {
  auto newest = track.last_od.state.epoch;
  if (track.pending && track.pending->latest().od.state.epoch > newest) {
    newest = track.pending->latest().od.state.epoch;
  }
  if (!latest_epoch_ || newest > *latest_epoch_) {
    latest_epoch_ = newest;
  }
  std::optional<std::int64_t> before;
  if (const auto it = tracks_.find(track.object_id); it != tracks_.end()) {
    before = pending_epoch_tai_ns(it->second);
  }
  reindex_pending(track, before);
  std::string id = track.object_id;
  tracks_.insert_or_assign(std::move(id), std::move(track));
}

std::optional<std::int64_t> CatalogPipeline::pending_epoch_tai_ns(const Track& track) {
  if (!track.pending) {
    return std::nullopt;
  }
  return track.pending->latest().od.state.epoch.tai_ns();
}

void CatalogPipeline::reindex_pending(const Track& track, std::optional<std::int64_t> before) {
  const auto after = pending_epoch_tai_ns(track);
  if (before == after) {
    return;
  }
  if (before) {
    pending_by_epoch_.erase({*before, track.object_id});
  }
  if (after) {
    pending_by_epoch_.emplace(*after, track.object_id);
  }
}

std::vector<std::string> CatalogPipeline::pending_ids(std::optional<astro::Epoch> now) const {
  std::vector<std::string> ids;
  for (const auto& [epoch_tai_ns, id] : pending_by_epoch_) {
    // Oldest first: the first that has not timed out ends the expired ones.
    if (now && !(now->seconds_since(astro::Epoch::from_tai_ns(epoch_tai_ns)) >
                 config_.pending_timeout_s)) {
      break;
    }
    ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

const Track* CatalogPipeline::track(const std::string& object_id) const {
  const auto it = tracks_.find(object_id);
  return it == tracks_.end() ? nullptr : &it->second;
}

std::size_t CatalogPipeline::pending_count() const {
  return pending_by_epoch_.size();
}

StepResult CatalogPipeline::ingest(const io::StateRecord& input, const std::string& origin) {
  if (auto rejection = validate_state(input)) {
    StepResult result;
    result.events.push_back(
        make_event(input, "rejected", rejection->reason, rejection->detail, origin));
    return result;
  }
  TrackOd od;
  od.origin = origin;
  try {
    od.od = detail::record_in_gcrf(input);
  } catch (const std::exception& e) {
    StepResult result;
    result.events.push_back(
        make_event(input, "rejected", "unsupported-frame",
                   fmt::format("frame {}: {}", astro::to_string(input.frame), e.what()), origin));
    return result;
  }
  return ingest_od(std::move(od));
}

StepResult CatalogPipeline::ingest_tle(const io::Tle& tle, const std::string& origin) {
  io::StateRecord record;
  record.object_id = std::to_string(tle.catalog_number);
  record.frame = astro::Frame::TEME;
  record.source = "tle";
  record.state.epoch = tle.epoch();
  const astro::Sgp4 sgp4(io::to_sgp4_elements(tle));
  const astro::Sgp4State at_epoch = sgp4.propagate(0.0);
  if (!at_epoch.ok()) {
    StepResult result;
    result.events.push_back(make_event(
        record, "rejected", "sgp4-error",
        fmt::format("SGP4 at the TLE's epoch: {}", astro::describe(at_epoch.error)), origin));
    return result;
  }
  record.state.position_m = at_epoch.position_km * 1e3;
  record.state.velocity_mps = at_epoch.velocity_kms * 1e3;
  if (auto rejection = validate_state(record)) {
    StepResult result;
    result.events.push_back(
        make_event(record, "rejected", rejection->reason, rejection->detail, origin));
    return result;
  }
  TrackOd od;
  od.od = detail::record_in_gcrf(record);
  od.tle = tle;
  od.origin = origin;
  return ingest_od(std::move(od));
}

StepResult CatalogPipeline::ingest_od(TrackOd od) {
  const astro::Epoch epoch = od.od.state.epoch;
  if (!latest_epoch_ || epoch > *latest_epoch_) {
    latest_epoch_ = epoch;
  }
  const auto it = tracks_.find(od.od.object_id);
  if (it == tracks_.end()) {
    return start_track(std::move(od));
  }
  const auto before = pending_epoch_tai_ns(it->second);
  StepResult result = compare_with_track(it->second, std::move(od));
  reindex_pending(it->second, before);
  return result;
}

StepResult CatalogPipeline::start_track(TrackOd od) {
  Track track;
  track.object_id = od.od.object_id;
  track.accepted_count = 1;
  track.last_tle = od.tle;
  track.last_origin = od.origin;
  track.last_od = std::move(od.od);
  StepResult result;
  result.accepted = true;
  result.updated_track = track;
  std::string id = track.object_id;
  tracks_.insert_or_assign(std::move(id), std::move(track));
  return result;
}

void CatalogPipeline::advance_head(Track& track, TrackOd od) const {
  track.history.push_back(
      TrackOd{std::move(track.last_od), std::move(track.last_tle), std::move(track.last_origin)});
  while (track.history.size() > config_.history_length) {
    track.history.pop_front();
  }
  track.last_od = std::move(od.od);
  track.last_tle = std::move(od.tle);
  track.last_origin = std::move(od.origin);
  track.accepted_count += 1;
}

Decision CatalogPipeline::test_pair(const TrackOd& from, const TrackOd& to, std::string comparison,
                                    const Track& track) const {
  Decision decision;
  decision.object_id = to.od.object_id;
  decision.previous_epoch = from.od.state.epoch;
  decision.epoch = to.od.state.epoch;
  decision.comparison = std::move(comparison);
  if (from.tle && to.tle) {
    const maneuver::TleSample previous{astro::Sgp4(io::to_sgp4_elements(*from.tle)),
                                       from.tle->mean_motion_dot_revpd2};
    const maneuver::TleSample next{astro::Sgp4(io::to_sgp4_elements(*to.tle)),
                                   to.tle->mean_motion_dot_revpd2};
    decision.tle = tle_detector_.test(previous, next, track.tle_residuals);
    decision.test = as_jump_test(*decision.tle);
  } else {
    decision.test = detector_.test(sample_of(from.od), sample_of(to.od));
  }
  decision.verdict = decision.test.is_jump ? "jump" : "consistent";
  return decision;
}

void CatalogPipeline::remember_tle_pair(Track& track, const Decision& consistent) const {
  if (consistent.tle && !consistent.test.is_jump) {
    tle_detector_.remember(*consistent.tle, track.tle_residuals);
  }
}

namespace {

// Of the epochs `epoch` + k `period_s` (k whole), the one inside [start, end] nearest `target`;
// when none is (a window shorter than a period can miss a phase), the window's edge nearest the
// candidates.
astro::Epoch nearest_repeat_in_window(astro::Epoch epoch, double period_s, astro::Epoch start,
                                      astro::Epoch end, astro::Epoch target) {
  const auto nearest_k = static_cast<long>(std::lround(target.seconds_since(epoch) / period_s));
  std::optional<astro::Epoch> best_inside;
  astro::Epoch nearest_edge = start;
  double nearest_edge_distance_s = std::numeric_limits<double>::infinity();
  // A TLE gap spans a few revolutions at most (a day of LEO, ~1 of GEO): look that far around.
  const long reach = 2 + static_cast<long>(end.seconds_since(start) / period_s);
  for (long k = nearest_k - reach; k <= nearest_k + reach; ++k) {
    const astro::Epoch candidate = epoch.plus_seconds(static_cast<double>(k) * period_s);
    if (candidate >= start && candidate <= end) {
      if (!best_inside || std::abs(candidate.seconds_since(target)) <
                              std::abs(best_inside->seconds_since(target))) {
        best_inside = candidate;
      }
      continue;
    }
    const bool before = candidate < start;
    const double distance_s =
        before ? start.seconds_since(candidate) : candidate.seconds_since(end);
    if (distance_s < nearest_edge_distance_s) {
      nearest_edge = before ? start : end;
      nearest_edge_distance_s = distance_s;
    }
  }
  return best_inside ? *best_inside : nearest_edge;
}

// The two burns of tle_tangential_pair between two element sets, or none when one burn explains
// them. Burn 1 goes where the argument of latitude is u1 (the previous set through SGP4 says
// where the object is; near-circular: u advances at the mean motion), at the revolution inside
// the pair's gap nearest the orbit-intersection epoch; burn 2 where u is u1 + pi, half a
// revolution after burn 1 when that is inside the gap, else at the revolution inside it nearest
// that, or at the gap's edge when the gap (shorter than a revolution) misses that phase. The
// mean elements fix where on the orbit the burns were, not in which revolution, and a
// burn outside the gap would contradict the element sets that bound it (a GEO gap is about one
// revolution long). The normal dv (from the inclination change) goes with burn 1.
std::vector<io::Burn> tle_tangential_burns(const io::Tle& before, const io::Tle& after,
                                           double mean_a_m, double semi_major_axis_jump_m,
                                           double normal_mps, astro::Epoch near,
                                           astro::Epoch gap_start, astro::Epoch gap_end) {
  auto eccentricity_vector = [](const io::Tle& tle) {
    const double w = tle.arg_perigee_deg * std::numbers::pi / 180.0;
    return Eigen::Vector2d(tle.eccentricity * std::cos(w), tle.eccentricity * std::sin(w));
  };
  const auto pair = maneuver::tle_tangential_pair(
      mean_a_m, semi_major_axis_jump_m, eccentricity_vector(after) - eccentricity_vector(before));
  if (!pair) {
    return {};
  }
  const astro::Sgp4 previous(io::to_sgp4_elements(before));
  const astro::Sgp4State at_near = previous.propagate(near.seconds_since(before.epoch()) / 60.0);
  if (!at_near.ok()) {
    return {};
  }
  astro::Vector6d state_m;
  state_m << at_near.position_km * 1e3, at_near.velocity_kms * 1e3;
  const astro::KeplerianElements osculating =
      astro::keplerian_from_cartesian(state_m, astro::sgp4_wgs72::kMu_km3s2 * 1e9);
  const double u_near = osculating.arg_periapsis_rad + osculating.true_anomaly_rad;
  const double mean_motion_radps = previous.elements().mean_motion_radpmin / 60.0;
  const double half_revolution_s = std::numbers::pi / mean_motion_radps;
  const double du =
      std::remainder(pair->first_argument_of_latitude_rad - u_near, 2.0 * std::numbers::pi);
  const double revolution_s = 2.0 * half_revolution_s;
  const astro::Epoch first = nearest_repeat_in_window(near.plus_seconds(du / mean_motion_radps),
                                                      revolution_s, gap_start, gap_end, near);
  const astro::Epoch after_first = first.plus_seconds(half_revolution_s);
  const astro::Epoch second =
      nearest_repeat_in_window(after_first, revolution_s, gap_start, gap_end, after_first);
  io::Burn burn1;
  burn1.start = first;
  burn1.dv_rtn_mps = Eigen::Vector3d(0.0, pair->first_mps, normal_mps);
  io::Burn burn2;
  burn2.start = second;
  burn2.dv_rtn_mps = Eigen::Vector3d(0.0, pair->second_mps, 0.0);
  std::vector<io::Burn> burns{burn1, burn2};
  if (second < first) {
    std::swap(burns[0], burns[1]);
  }
  return burns;
}

}  // namespace

io::ManeuverReport CatalogPipeline::estimate_maneuver(const TrackOd& before, const TrackOd& after,
                                                      const Decision& decision) const {
  const astro::Propagator& propagator = detector_.propagator_for(sample_of(before.od));
  auto impulse =
      maneuver::estimate_impulse_at_orbit_intersection(propagator, before.od.state, after.od.state);
  // Between TLEs the intersection impulse is mostly TLE noise (hundreds of metres of position
  // error against cm/s burns); its epoch is kept, its dv replaced by the mean-element estimate
  // (tle_delta_v.hpp), which averages the noise out.
  const double intersection_dv_mps = impulse.dv_mps();
  const bool mean_element_dv = decision.tle && before.tle && !decision.tle->sgp4_failed;
  std::vector<io::Burn> tangential_pair;
  if (mean_element_dv) {
    const astro::Sgp4 previous(io::to_sgp4_elements(*before.tle));
    const double mean_a_m =
        previous.semi_major_axis_er() * astro::sgp4_wgs72::kEarthRadius_km * 1e3;
    impulse.dv_rtn_mps = maneuver::tle_delta_v(mean_a_m, decision.tle->semi_major_axis_jump_m,
                                               decision.tle->inclination_jump_deg)
                             .dv_rtn_mps();
    if (after.tle) {
      tangential_pair = tle_tangential_burns(
          *before.tle, *after.tle, mean_a_m, decision.tle->semi_major_axis_jump_m,
          impulse.dv_rtn_mps.z(), impulse.epoch, before.od.state.epoch, after.od.state.epoch);
    }
  }
  const astro::Matrix6d residual_covariance =
      detector_.predict(sample_of(before.od), after.od.state.epoch).covariance +
      detector_.od_covariance(sample_of(after.od));
  io::ManeuverReport report;
  report.report_id =
      make_report_id(after.od.object_id, before.od.state.epoch, after.od.state.epoch);
  report.object_id = after.od.object_id;
  report.detected_before = before.od.state.epoch;
  report.detected_after = after.od.state.epoch;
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
      maneuver::residual_chi2(maneuver::apply_impulse(propagator, impulse, after.od.state.epoch),
                              after.od.state, residual_covariance)
          .value_or(0.0);
  report.fit.iterations = 0;
  report.fit.method =
      mean_element_dv ? maneuver::kTleMeanElementMethod : maneuver::kOrbitIntersectionMethod;
  if (!tangential_pair.empty()) {
    // The eccentricity change says two burns (tle_tangential_pair); chi2_after stays the one
    // impulse's, a bound on what the pair leaves.
    report.model = "impulsive-2";
    report.burns = tangential_pair;
    report.dv_total_mps = 0.0;
    for (const io::Burn& b : report.burns) {
      report.dv_total_mps += b.dv_rtn_mps.norm();
    }
    report.fit.method = maneuver::kTleTangentialPairMethod;
  }
  report.post_state = io::PostState{astro::Frame::GCRF, after.od.state, after.od.covariance};
  report.confirmed = false;
  nlohmann::json detection = decision_json(decision);
  detection["false_alarm_probability"] =
      decision.tle ? config_.tle.false_alarm_probability : config_.test.false_alarm_probability;
  detection["orbit_miss_distance_m"] = impulse.miss_distance_m;
  if (mean_element_dv) {
    detection["orbit_intersection_dv_mps"] = intersection_dv_mps;
  }
  detection["origin"] = after.origin;
  detection["confirmation"] = {{"status", config_.confirm ? "pending" : "not-requested"}};
  report.extensions["detection"] = std::move(detection);
  return report;
}

void CatalogPipeline::refine_estimate(io::ManeuverReport& report, const TrackOd& before,
                                      const std::vector<const TrackOd*>& after,
                                      BurnPlacement placement) const {
  if (!config_.refine_estimates || after.empty()) {
    return;
  }
  nlohmann::json estimation = nlohmann::json::object();
  if (before.tle || after.front()->tle) {
    estimation["refined"] = false;
    estimation["why"] =
        "TLE pair: no OD covariance to weigh a fit with; the mean-element estimate is kept";
    report.extensions["estimation"] = std::move(estimation);
    return;
  }
  try {
    const astro::Propagator& propagator = detector_.propagator_for(sample_of(before.od));
    const maneuver::OrbitDetermination prior{before.od.state,
                                             detector_.od_covariance(sample_of(before.od))};
    std::vector<maneuver::OrbitDetermination> posterior;
    posterior.reserve(after.size());
    for (const TrackOd* od : after) {
      posterior.push_back({od->od.state, detector_.od_covariance(sample_of(od->od))});
    }
    maneuver::ModelChoiceOptions options;
    options.refine.integrator = propagator.settings();
    options.refine.max_burn_revolutions = config_.max_burn_revolutions;
    options.radial_thrust_prior_odds = config_.radial_thrust_prior_odds;
    options.fit_rejection_probability = config_.test.false_alarm_probability;
    std::vector<maneuver::ManeuverHypothesis> guesses;
    std::vector<maneuver::ManeuverHypothesis> restarts;
    if (placement != BurnPlacement::BeforeFirstPostOd) {
      // One impulse in each OD gap, or one long burn through the OD; the OD inside makes the
      // split observable.
      if (after.size() < 2) {
        throw std::invalid_argument("a maneuver about an OD needs the OD after it too");
      }
      // Burns before the OD after the jump OD (after[1]); a third post OD is after the maneuver.
      if (placement == BurnPlacement::RevisingStraddling) {
        // The report's own burns start its model again, and the other models start from them
        // below: the search that found them is not repeated (with it, argus simulate's LEO
        // impulsive-2 scenario took 8 times as long).
        guesses = {hypothesis_of_report(report)};
        if (guesses.front().model == maneuver::ManeuverModel::LowThrust1 && after.size() >= 3) {
          if (auto arcs =
                  long_burn_cut_at(guesses.front().burns.front(), posterior[0].state.epoch)) {
            guesses.push_back(std::move(*arcs));
          }
        }
      } else {
        guesses =
            maneuver::straddling_impulse_starts(propagator.shared_force_model(), propagator, prior,
                                                posterior[0], posterior[1], options.refine);
      }
      // The one-part long burns are restarts: refined only when the lowthrust-1 fit from the
      // whole ones has not reached a determined minimum.
      maneuver::StraddlingLongBurnStarts long_burns = maneuver::straddling_long_burn_starts(
          guesses, prior.state, posterior[0].state.epoch, posterior[1].state.epoch);
      guesses.insert(guesses.end(), long_burns.whole.begin(), long_burns.whole.end());
      restarts = std::move(long_burns.one_part);
      if (after.size() >= 3) {
        guesses.insert(guesses.end(), long_burns.two_burns.begin(), long_burns.two_burns.end());
      }
      options.refine.burns_before_post_od = 2;
    } else {
      // First guesses from the pair the detector saw (seed 001 works on two states), and more
      // starting points for long burns; the refinement then uses every post-maneuver OD.
      guesses = maneuver::first_guesses(propagator, before.od.state, after.front()->od.state);
      restarts = maneuver::lowthrust1_restarts(guesses, before.od.state, after.front()->od.state);
    }
    const maneuver::ModelChoice choice = maneuver::choose_maneuver_model(
        propagator.shared_force_model(), prior, posterior, guesses, restarts, options);
    const maneuver::ModelFit& fit = choice.chosen();
    const maneuver::RefinementResult& refined = fit.refinement;

    report.model = std::string(maneuver::to_string(fit.model));
    report.burns = maneuver::to_report_burns(refined.hypothesis, refined.sigmas);
    report.dv_total_mps = refined.hypothesis.dv_total_mps();
    report.sigma.dv_total_mps = refined.dv_total_sigma_mps;
    report.fit.chi2_after = refined.chi2;
    report.fit.iterations = refined.iterations;
    report.fit.method = "ceres refinement from " + fit.start_method;
    report.alternatives = choice.alternatives();
    report.post_state =
        io::PostState{astro::Frame::GCRF, refined.post_state, refined.post_covariance};
    std::vector<std::string> notes = choice.notes;
    notes.insert(notes.end(), refined.hypothesis.notes.begin(), refined.hypothesis.notes.end());
    estimation["refined"] = true;
    estimation["post_ods"] = after.size();
    if (placement != BurnPlacement::BeforeFirstPostOd) {
      const std::string jump_od_epoch = after.front()->od.state.epoch.to_utc_iso(6);
      estimation["od_inside_maneuver"] = jump_od_epoch;
      if (fit.model == maneuver::ManeuverModel::Impulsive2) {
        estimation["od_between_impulses"] = jump_od_epoch;  // its name before long burns came
      }
    }
    estimation["status"] = std::string(maneuver::to_string(refined.status));
    estimation["bic"] = fit.bic;
    estimation["degrees_of_freedom"] = refined.degrees_of_freedom;
    estimation["ambiguous"] = choice.ambiguous;
    estimation["underdetermined"] = refined.underdetermined;
    estimation["notes"] = notes;
  } catch (const std::exception& e) {
    // The provisional estimate stands; the report says the refinement failed and why.
    estimation["refined"] = false;
    estimation["why"] = std::string("refinement failed: ") + e.what();
  }
  report.extensions["estimation"] = std::move(estimation);
}

void CatalogPipeline::finish_estimate(io::ManeuverReport& report, const TrackOd& before,
                                      const std::vector<const TrackOd*>& after) const {
  refine_estimate(report, before, after);
  add_reentry_prediction(report, after);
}

void CatalogPipeline::add_reentry_prediction(io::ManeuverReport& report,
                                             const std::vector<const TrackOd*>& after) const {
  if (report.post_state.frame != astro::Frame::GCRF || after.empty()) {
    return;
  }
  // Px = m / (Cd A), the inverse of the OD's drag coefficient (astro's default when absent).
  const double drag_m2kg = after.back()->od.drag_m2kg.value_or(astro::ObjectParameters{}.drag_m2kg);
  if (!(drag_m2kg > 0.0)) {
    return;
  }
  try {
    if (const auto prediction = entry::predict_reentry(report.post_state.state, 1.0 / drag_m2kg)) {
      report.extensions["reentry"] = entry::to_json(*prediction);
    }
  } catch (const std::exception& e) {
    report.extensions["reentry"] = {
        {"error", std::string("reentry prediction failed: ") + e.what()}};
  }
}

bool CatalogPipeline::explains_its_ods(const io::ManeuverReport& report, double p) const {
  const auto estimation = report.extensions.find("estimation");
  // A fit at its iteration limit counts by its chi-square: the question is whether the two
  // impulses explain the ODs, and an along-track impulse's epoch is a flat valley (its 1-sigma
  // ~10 min in LEO) along which Ceres may still be creeping.
  if (estimation == report.extensions.end() || !estimation->value("refined", false) ||
      estimation->value("status", std::string()) == "failed") {
    return false;
  }
  const int dof = estimation->value("degrees_of_freedom", 0);
  return dof > 0 && report.fit.chi2_after <= maneuver::chi_square_quantile_upper(p, dof);
}

StepResult CatalogPipeline::compare_with_track(Track& track, TrackOd od) {
  StepResult result;
  const astro::Epoch epoch = od.od.state.epoch;

  // A pending jump whose timeout passed before this OD arrived is reported first; the new OD
  // then continues from the jump OD like any other.
  if (track.pending &&
      epoch.seconds_since(track.pending->latest().od.state.epoch) > config_.pending_timeout_s) {
    report_unconfirmed(track, "timeout", result);
  }

  // Same epoch as an OD the track holds: a duplicate, or a conflicting OD.
  std::vector<const TrackOd*> held;
  TrackOd head{track.last_od, track.last_tle, track.last_origin};
  held.push_back(&head);
  if (track.pending) {
    held.push_back(&track.pending->jump);
    if (track.pending->next) {
      held.push_back(&*track.pending->next);
    }
  }
  for (const auto& h : track.history) {
    held.push_back(&h);
  }
  for (const TrackOd* h : held) {
    if (h->od.state.epoch != epoch) {
      continue;
    }
    if (same_state(h->od.state, od.od.state, config_)) {
      track.duplicate_count += 1;
      result.events.push_back(make_event(
          od.od, "duplicate", "duplicate",
          fmt::format("same epoch and state as the OD from {} ({} duplicates on this track)",
                      h->origin, track.duplicate_count),
          od.origin));
    } else {
      result.events.push_back(make_event(
          od.od, "rejected", "conflicting-epoch",
          fmt::format("same epoch as the track's OD from {}, but {:.3f} m away", h->origin,
                      (h->od.state.position_m - od.od.state.position_m).norm()),
          od.origin));
    }
    result.updated_track = track;
    return result;
  }

  const astro::Epoch head_epoch =
      track.pending ? track.pending->latest().od.state.epoch : track.last_od.state.epoch;
  if (epoch < head_epoch) {
    auto history_result = check_against_history(track, od);
    for (auto& event : result.events) {  // a timeout report made above comes first
      history_result.events.insert(history_result.events.begin(), std::move(event));
    }
    for (auto& report : result.reports) {
      history_result.reports.insert(history_result.reports.begin(), std::move(report));
    }
    if (!result.reports.empty()) {
      history_result.updated_track = track;
    }
    return history_result;
  }
  if (track.pending) {
    return resolve_pending(track, std::move(od));
  }

  const double gap_s = epoch.seconds_since(track.last_od.state.epoch);
  if (gap_s > config_.max_prediction_gap_s) {
    result.events.push_back(
        make_event(od.od, "lost", "gap-too-long",
                   fmt::format("{:.1f} days since the last OD (limit {:.1f}); track restarted",
                               gap_s / 86400, config_.max_prediction_gap_s / 86400),
                   od.origin));
    track.history.clear();
    track.revisable.reset();
    advance_head(track, std::move(od));
    track.history.clear();
    result.accepted = true;
    result.updated_track = track;
    return result;
  }

  Decision decision = test_pair(head, od, "track", track);
  result.accepted = true;
  // This OD takes the revisable report: refitted with it if it continues the orbit.
  const std::optional<io::ManeuverReport> revisable = std::exchange(track.revisable, std::nullopt);
  if (!decision.test.is_jump) {
    remember_tle_pair(track, decision);
    if (revisable) {
      if (auto revised = revise_with_next_od(track, *revisable, od)) {
        result.reports.push_back(std::move(*revised));
      }
    }
    advance_head(track, std::move(od));
  } else if (config_.confirm) {
    decision.verdict = "jump-pending";
    track.pending =
        PendingJump{od, estimate_maneuver(head, od, decision), std::nullopt, std::nullopt};
  } else {
    decision.verdict = "jump";
    io::ManeuverReport report = estimate_maneuver(head, od, decision);
    finish_estimate(report, head, {&od});
    result.reports.push_back(std::move(report));
    // The new OD heads the track: after a jump it is the post-maneuver orbit.
    advance_head(track, std::move(od));
  }
  result.decisions.push_back(std::move(decision));
  result.updated_track = track;
  return result;
}

StepResult CatalogPipeline::check_against_history(Track& track, const TrackOd& od) {
  StepResult result;
  const astro::Epoch epoch = od.od.state.epoch;
  // The latest OD of the track older than this one: the history, then the head.
  const TrackOd* base = nullptr;
  TrackOd head{track.last_od, track.last_tle, track.last_origin};
  for (const auto& h : track.history) {
    if (h.od.state.epoch < epoch) {
      base = &h;
    }
  }
  if (head.od.state.epoch < epoch) {
    base = &head;
  }
  if (base == nullptr) {
    result.events.push_back(make_event(
        od.od, "rejected", "older-than-track",
        fmt::format("epoch {} is before every OD the track keeps (oldest {})", epoch.to_utc_iso(),
                    (track.history.empty() ? track.last_od : track.history.front().od)
                        .state.epoch.to_utc_iso()),
        od.origin));
    return result;
  }
  Decision decision = test_pair(*base, od, "history", track);
  decision.verdict =
      decision.test.is_jump ? "out-of-order-inconsistent" : "out-of-order-consistent";
  // The track's head stays: a late OD never rewinds it. Whether it agreed is on record.
  result.events.push_back(
      make_event(od.od, "out-of-order",
                 decision.test.is_jump ? "inconsistent-with-history" : "consistent-with-history",
                 fmt::format("older than the track's head ({}); against the OD of {}",
                             track.last_od.state.epoch.to_utc_iso(), describe(decision)),
                 od.origin));
  result.decisions.push_back(std::move(decision));
  return result;
}

namespace {

// A fit through the jump OD and the next one is reported at once when its chi-square is under
// this upper-tail quantile; one that explains the ODs only at the jump test's false-alarm
// probability (1e-4 by default) waits for the OD after the next, where two long burns with the
// jump OD inside, which two post ODs cannot test, may fit better. argus simulate, GEO, two 2 h
// burns 6 h apart with 8 h ODs (lowthrust-2 over one OD gap): the impulse pairs fitted at
// chi-square 18-22 for 4 degrees of freedom (p ~ 2e-4 - 1e-3) were reported as impulsive-2 at
// once. At 0.01 a true maneuver with the jump OD inside waits one OD in a hundred.
constexpr double kThroughOdAtOnceP = 0.01;

// Where a TLE settling chain's window (TleJumpSettings::settling_days) begins: the chain's first
// jump set. Read from the pending report's detection.settling, which the store keeps with the
// pending jump, so that a restarted daemon times the chain the same way; a report without it
// (no chain yet, or stored by an older version) starts the window at its jump set.
astro::Epoch settling_window_start(const PendingJump& pending) {
  const auto detection = pending.report.extensions.find("detection");
  if (detection != pending.report.extensions.end() && detection->is_object()) {
    const auto settling = detection->find("settling");
    if (settling != detection->end() && settling->is_object()) {
      const auto first = settling->find("first_jump_epoch");
      if (first != settling->end() && first->is_string()) {
        try {
          return astro::Epoch::from_utc_iso(first->get<std::string>());
        } catch (const std::exception&) {
          // An unreadable epoch: the jump set's, as without a chain.
        }
      }
    }
  }
  return pending.jump.od.state.epoch;
}

// A pending report confirmed by the OD `by`: `status` and the two tests' distances, in the report's
// detection.confirmation.
void mark_confirmed(io::ManeuverReport& report, const std::string& status, const TrackOd& by,
                    const Decision& post_jump, const Decision& old_track) {
  report.confirmed = true;
  report.extensions["detection"]["confirmation"] = {
      {"status", status},
      {"by_epoch", by.od.state.epoch.to_utc_iso(6)},
      {"by_origin", by.origin},
      {"distance", post_jump.test.distance},
      {"old_track_distance", old_track.test.distance}};
}

}  // namespace

StepResult CatalogPipeline::resolve_pending(Track& track, TrackOd od) {
  StepResult result;
  result.accepted = true;
  PendingJump pending = std::move(*track.pending);
  track.pending.reset();
  if (pending.next) {
    return resolve_after_next(track, std::move(pending), std::move(od));
  }
  const TrackOd old_head{track.last_od, track.last_tle, track.last_origin};
  Decision post_jump = test_pair(pending.jump, od, "post-jump", track);
  Decision old_track = test_pair(old_head, od, "old-track", track);
  const bool continues_jump = !post_jump.test.is_jump;
  const bool continues_old = !old_track.test.is_jump;
  // A chain of TLE jumps (TleJumpSettings::settling_days) has shown that the old orbit ended:
  // its last set is never an outlier of the old track, even when a set then agrees with the old
  // orbit again (two burns that nearly cancel in the mean elements, Jason-2 2018-04-09/11).
  const bool settling = pending.report.extensions["detection"].contains("settling");
  const bool tle_pair = post_jump.tle.has_value() && old_track.tle.has_value();

  if (continues_jump && (!continues_old || post_jump.test.chi2 <= old_track.test.chi2)) {
    // A maneuver: the jump OD and this one agree on the new orbit.
    post_jump.verdict = "maneuver-confirmed";
    old_track.verdict = "not-continued";
    io::ManeuverReport report = std::move(pending.report);
    finish_estimate(report, old_head, {&pending.jump, &od});
    mark_confirmed(report, "confirmed", od, post_jump, old_track);
    result.reports.push_back(std::move(report));
    advance_head(track, std::move(pending.jump));
    advance_head(track, std::move(od));
  } else if (continues_old && !settling) {
    // The jump OD was an outlier: the old track goes on, the jump OD is set aside.
    old_track.verdict = "consistent";
    post_jump.verdict = "outlier";
    track.outlier_count += 1;
    result.events.push_back(make_event(
        pending.jump.od, "outlier", "not-confirmed-by-next-od",
        fmt::format("the OD from {} jumped ({}), but the next OD ({}) continues the old track "
                    "(distance {:.2f}) and not the jump (distance {:.2f}); no maneuver",
                    pending.jump.origin, pending.report.extensions["detection"].value("driver", ""),
                    od.origin, old_track.test.distance, post_jump.test.distance),
        pending.jump.origin));
    remember_tle_pair(track, old_track);
    advance_head(track, std::move(od));
  } else if (tle_pair && !continues_old &&
             od.od.state.epoch.seconds_since(settling_window_start(pending)) <=
                 config_.tle.settling_days * 86400.0) {
    // The catalog's fit still settling after one burn (TleJumpSettings::settling_days): the
    // old orbit has ended and this set moved on from the jump set, so the pending maneuver now
    // reaches to this set. The head stays the last set before the jump; the jump set, a part of
    // the maneuver, counts as accepted but heads nothing (the next set is compared with this one).
    old_track.verdict = "not-continued";
    post_jump.verdict = "jump-settling";
    const nlohmann::json previous =
        settling ? pending.report.extensions["detection"]["settling"]
                 : nlohmann::json{{"sets", 1},
                                  {"first_jump_epoch", pending.jump.od.state.epoch.to_utc_iso(6)}};
    io::ManeuverReport report = estimate_maneuver(old_head, od, old_track);
    report.extensions["detection"]["settling"] = {
        {"sets", previous.value("sets", 1) + 1},
        {"first_jump_epoch", previous.value("first_jump_epoch", std::string())}};
    track.accepted_count += 1;
    track.pending = PendingJump{std::move(od), std::move(report), std::nullopt, std::nullopt};
  } else if (tle_pair) {
    // TLEs of one catalog number: a set that continues neither orbit is not a cross-tag but the
    // orbit moving on: the first sets after a burn are often fitted across it, and a campaign
    // burns on consecutive days (Jason-2's orbit changes, CryoSat-2's 2010 acquisition). The old
    // orbit has ended, so the pending jump is reported as a maneuver, and the new set's jump from
    // the jump set is held pending in turn. Past settling_days, a chain is reported the same way;
    // a chain whose set agrees with the old orbit again is reported and the track goes on.
    old_track.verdict = continues_old ? "consistent" : "not-continued";
    post_jump.verdict = continues_old ? "maneuver-returned" : "jump-pending";
    io::ManeuverReport report = std::move(pending.report);
    finish_estimate(report, old_head, {&pending.jump});
    mark_confirmed(report, "confirmed-old-orbit-left", od, post_jump, old_track);
    result.reports.push_back(std::move(report));
    if (continues_old) {
      advance_head(track, std::move(pending.jump));
      advance_head(track, std::move(od));
    } else {
      io::ManeuverReport next_report = estimate_maneuver(pending.jump, od, post_jump);
      advance_head(track, std::move(pending.jump));
      track.pending =
          PendingJump{std::move(od), std::move(next_report), std::nullopt, std::nullopt};
    }
  } else if (std::optional<io::ManeuverReport> through =
                 !tle_pair && !continues_old ? maneuver_about_jump_od(old_head, pending, od)
                                             : std::nullopt;
             through && explains_its_ods(*through, kThroughOdAtOnceP)) {
    // The object burned again, or went on burning, after the jump OD: one fit of two impulses
    // with the jump OD between them, or of one long burn through it, explains the three ODs
    // (argus simulate, LEO: two impulses 3 h apart with ODs every 3 h, 16 of 16 cross-tags and
    // no maneuver before this; 60 min along-track burns with ODs every hour, the same). The OD
    // inside makes the split observable, which post ODs after the whole maneuver cannot.
    report_maneuver_about_jump_od(track, std::move(pending.jump), std::move(od),
                                  std::move(*through), post_jump, old_track, result);
    if (config_.revise_with_next_od) {
      track.revisable = result.reports.back();
    }
  } else if (!tle_pair && config_.refine_estimates) {
    // Neither orbit explains the next OD, nor a maneuver about the jump OD ending before it: the
    // ODs are not of one object (cross-tag), or the maneuver needs more ODs (two long burns with
    // the jump OD inside have 12 parameters, which two post ODs fit exactly whatever they are).
    // The OD is held for the one after it (resolve_after_next), with the fit through the jump OD
    // if it explains the ODs, though too poorly to report at once.
    post_jump.verdict = "jump-pending";
    old_track.verdict = "not-continued";
    pending.through_jump_od = std::move(through);
    pending.next = std::move(od);
    track.pending = std::move(pending);
  } else {
    // Neither orbit explains the next OD: the ODs are not of one object (cross-tag), or the
    // object moved again. The track restarts at the new OD.
    post_jump.verdict = "cross-tag";
    old_track.verdict = "cross-tag";
    result.events.push_back(cross_tag_event(pending.jump, od, old_track, post_jump));
    advance_head(track, std::move(od));
  }
  result.decisions.push_back(std::move(old_track));
  result.decisions.push_back(std::move(post_jump));
  result.updated_track = track;
  return result;
}

void CatalogPipeline::report_maneuver_about_jump_od(Track& track, TrackOd jump, TrackOd next,
                                                    io::ManeuverReport through, Decision& post_jump,
                                                    Decision& old_track, StepResult& result) const {
  const bool impulses = through.model == "impulsive-2";
  post_jump.verdict = impulses ? "maneuver-second-impulse" : "maneuver-burn-through-od";
  old_track.verdict = "not-continued";
  mark_confirmed(through, impulses ? "confirmed-second-impulse" : "confirmed-burn-through-od", next,
                 post_jump, old_track);
  result.reports.push_back(std::move(through));
  advance_head(track, std::move(jump));
  advance_head(track, std::move(next));
}

std::optional<io::ManeuverReport> CatalogPipeline::revise_with_next_od(
    const Track& track, const io::ManeuverReport& report, const TrackOd& od) const {
  // The report's ODs: the one before it and the jump OD inside it from the history, its last post
  // OD the head (anything else, e.g. a history too short to hold them, leaves it as it is).
  if (report.detected_after != track.last_od.state.epoch) {
    return std::nullopt;
  }
  const TrackOd* before = nullptr;
  const TrackOd* jump = nullptr;
  for (const TrackOd& h : track.history) {
    if (h.od.state.epoch == report.detected_before) {
      before = &h;
    } else if (report.detected_before < h.od.state.epoch &&
               h.od.state.epoch < report.detected_after) {
      jump = &h;
    }
  }
  if (before == nullptr || jump == nullptr) {
    return std::nullopt;
  }
  const TrackOd head{track.last_od, track.last_tle, track.last_origin};
  const std::vector<const TrackOd*> after{jump, &head, &od};
  io::ManeuverReport revised = report;
  refine_estimate(revised, *before, after, BurnPlacement::RevisingStraddling);
  if (!explains_its_ods(revised, config_.test.false_alarm_probability)) {
    return std::nullopt;
  }
  revised.extensions.erase("reentry");  // of the orbit before; predicted again from the new one
  add_reentry_prediction(revised, after);
  revised.extensions["estimation"]["revision"] = {{"with_od", od.od.state.epoch.to_utc_iso(6)},
                                                  {"model_before", report.model},
                                                  {"dv_total_mps_before", report.dv_total_mps}};
  return revised;
}

void CatalogPipeline::settle_held_od(Track& track, PendingJump pending, StepResult& result) const {
  const TrackOd old_head{track.last_od, track.last_tle, track.last_origin};
  TrackOd next = std::move(*pending.next);
  pending.next.reset();
  // The decisions on the held OD went out as jump-pending when it came; the same pairs again,
  // with the verdict settled, replace them in the store (residuals are keyed by the pair and the
  // comparison).
  Decision old_track = test_pair(old_head, next, "old-track", track);
  Decision post_jump = test_pair(pending.jump, next, "post-jump", track);
  if (pending.through_jump_od) {
    io::ManeuverReport through = std::move(*pending.through_jump_od);
    report_maneuver_about_jump_od(track, std::move(pending.jump), std::move(next),
                                  std::move(through), post_jump, old_track, result);
  } else {
    post_jump.verdict = "cross-tag";
    old_track.verdict = "cross-tag";
    result.events.push_back(cross_tag_event(pending.jump, next, old_track, post_jump));
    advance_head(track, std::move(next));
  }
  result.decisions.push_back(std::move(old_track));
  result.decisions.push_back(std::move(post_jump));
}

io::TrackEvent CatalogPipeline::cross_tag_event(const TrackOd& jump, const TrackOd& next,
                                                const Decision& old_track,
                                                const Decision& post_jump) const {
  return make_event(
      next.od, "cross-tag", "neither-orbit-continues",
      fmt::format("after the jump at {} (from {}), this OD continues neither the old track "
                  "(distance {:.2f}) nor the jump (distance {:.2f}, threshold {:.2f}); track "
                  "restarted here",
                  jump.od.state.epoch.to_utc_iso(), jump.origin, old_track.test.distance,
                  post_jump.test.distance, std::sqrt(post_jump.test.threshold_chi2)),
      next.origin);
}

StepResult CatalogPipeline::resolve_after_next(Track& track, PendingJump pending, TrackOd od) {
  const TrackOd old_head{track.last_od, track.last_tle, track.last_origin};
  TrackOd next = std::move(*pending.next);
  pending.next.reset();
  Decision after_next = test_pair(next, od, "post-next", track);
  if (!after_next.test.is_jump) {
    // This OD continues the held one's orbit: the maneuver ended before the held OD. One fit
    // through the jump OD, the held OD and this one, burns before the held OD, lowthrust-2 too.
    io::ManeuverReport report = pending.report;
    const std::vector<const TrackOd*> after{&pending.jump, &next, &od};
    refine_estimate(report, old_head, after, BurnPlacement::StraddlingFirstPostOd);
    if (explains_its_ods(report, config_.test.false_alarm_probability)) {
      add_reentry_prediction(report, after);
      report.detected_after = next.od.state.epoch;
      after_next.verdict = "maneuver-confirmed-after-next";
      Decision old_track = test_pair(old_head, next, "old-track", track);
      mark_confirmed(report, "confirmed-by-od-after-next", od, after_next, old_track);
      StepResult result;
      result.accepted = true;
      // The held OD's decisions went out as jump-pending; the same pairs again, settled, replace
      // them in the store (residuals are keyed by the pair and the comparison).
      Decision held = test_pair(pending.jump, next, "post-jump", track);
      held.verdict =
          report.model == "impulsive-2" ? "maneuver-second-impulse" : "maneuver-burn-through-od";
      old_track.verdict = "not-continued";
      result.decisions.push_back(std::move(old_track));
      result.decisions.push_back(std::move(held));
      result.reports.push_back(std::move(report));
      result.decisions.push_back(std::move(after_next));
      advance_head(track, std::move(pending.jump));
      advance_head(track, std::move(next));
      advance_head(track, std::move(od));
      result.updated_track = track;
      return result;
    }
  }
  // No maneuver explains the four ODs: the held OD is settled as it would have been without
  // waiting, and this OD is then judged against it.
  pending.next = std::move(next);
  StepResult before;
  settle_held_od(track, std::move(pending), before);
  StepResult result = compare_with_track(track, std::move(od));
  result.accepted = true;
  result.reports.insert(result.reports.begin(), std::make_move_iterator(before.reports.begin()),
                        std::make_move_iterator(before.reports.end()));
  result.events.insert(result.events.begin(), std::make_move_iterator(before.events.begin()),
                       std::make_move_iterator(before.events.end()));
  result.decisions.insert(result.decisions.begin(),
                          std::make_move_iterator(before.decisions.begin()),
                          std::make_move_iterator(before.decisions.end()));
  return result;
}

std::optional<io::ManeuverReport> CatalogPipeline::maneuver_about_jump_od(
    const TrackOd& before, const PendingJump& pending, const TrackOd& next) const {
  if (!config_.refine_estimates) {
    return std::nullopt;
  }
  io::ManeuverReport report = pending.report;
  const std::vector<const TrackOd*> after{&pending.jump, &next};
  refine_estimate(report, before, after, BurnPlacement::StraddlingFirstPostOd);
  if (!explains_its_ods(report, config_.test.false_alarm_probability)) {
    return std::nullopt;  // a cross-tag: no entry prediction for a fit that is not the orbit
  }
  add_reentry_prediction(report, after);
  report.detected_after = next.od.state.epoch;  // the maneuver went on after the jump OD
  return report;
}

void CatalogPipeline::report_unconfirmed(Track& track, const std::string& why, StepResult& result) {
  PendingJump pending = std::move(*track.pending);
  track.pending.reset();
  if (pending.next) {
    // No OD came after the held one to confirm a maneuver through both: settled as it would have
    // been without waiting.
    settle_held_od(track, std::move(pending), result);
    return;
  }
  io::ManeuverReport report = std::move(pending.report);
  const TrackOd head{track.last_od, track.last_tle, track.last_origin};
  finish_estimate(report, head, {&pending.jump});
  report.confirmed = false;
  report.extensions["detection"]["confirmation"] = {{"status", "unconfirmed-" + why}};
  result.reports.push_back(std::move(report));
  // The jump OD heads the track: a maneuver is the likelier reading of a jump nobody refuted.
  advance_head(track, std::move(pending.jump));
}

std::vector<StepResult> CatalogPipeline::flush_expired(astro::Epoch now) {
  return report_pending(pending_ids(now), "timeout");
}

std::vector<StepResult> CatalogPipeline::finish() {
  return report_pending(pending_ids(std::nullopt), "end-of-input");
}

std::vector<StepResult> CatalogPipeline::report_pending(const std::vector<std::string>& ids,
                                                        const std::string& why) {
  std::vector<StepResult> results;
  for (const auto& id : ids) {
    Track& track = tracks_.find(id)->second;
    const auto before = pending_epoch_tai_ns(track);
    StepResult result;
    report_unconfirmed(track, why, result);
    reindex_pending(track, before);
    result.updated_track = track;
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace argus::pipeline
