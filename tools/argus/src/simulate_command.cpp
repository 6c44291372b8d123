// `argus simulate`: a scenario generator with known maneuvers and bad ODs, for the demo, the
// tests and the detection bench.
//
// Objects 90001..9000N (--burning-objects, default 1) fly near-circular LEO (or GEO: --regime)
// orbits and make one maneuver each, of the model --burn-model (one impulse by default; two
// impulses, or one or two long burns, over --burn-span-minutes: inside one OD gap by default,
// or over ODs, which then see the maneuver so far); the objects after them fly quiet orbits. ODs
// are sampled at a fixed interval from the truth propagated with the regime's force model (LEO:
// EGM96 12x12, drag, Sun, Moon; GEO: EGM96 8x8, Sun, Moon, SRP;
// --force-model overrides), perturbed by Gaussian noise drawn from the covariance each OD
// reports. --outliers replaces that many ODs of quiet objects by bad ones (displaced by
// --outlier-offset-m in a random direction).
// The truth file lists every burn, with "effect_sigma": the burn's effect on the first OD after
// it, as a Mahalanobis distance against the covariance the detector uses (what a burn "exceeds
// 5 sigma after one OD gap" means), and every outlier.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <random>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/maneuver/maneuver_model.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

struct SimulateOptions {
  std::string out_path;
  std::string truth_path;
  std::string start_utc = "2026-03-01T00:00:00Z";
  double days = 3.0;
  double od_interval_hours = 6.0;
  double burn_at_hours = 31.0;
  std::vector<double> burn_dv_rtn_mps = {0.0, 1.0, 0.0};
  int quiet_objects = 1;
  double noise_m = 10.0;
  double noise_mps = 0.002;
  unsigned seed = 1;
  std::string force_model = "auto";
  std::string regime = "leo";
  int burning_objects = 1;
  double burn_min_mps = 0.05;  // with several burning objects: magnitudes log-spaced over
  double burn_max_mps = 5.0;   // [min, max], along the --burn-dv-rtn-mps direction
  std::string burn_model = "impulsive-1";
  // From the first burn's start to the last one's end [min]; negative: the default, half a
  // revolution or 0.8 of the OD interval, whichever is shorter.
  double burn_span_minutes = -1.0;
  std::string burn_directions = "fixed";  // or "random": each burn its own random direction
  int outliers = 0;
  double outlier_offset_m = 5000.0;
};

// A circular orbit of radius `radius_m`, inclination, ascending node and argument of latitude,
// in GCRF.
astro::CartesianState circular_orbit(astro::Epoch epoch, double radius_m, double inclination_deg,
                                     double raan_deg, double argument_of_latitude_deg) {
  constexpr double kDeg = astro::constants::kPi / 180.0;
  astro::KeplerianElements elements;
  elements.semi_major_axis_m = radius_m;
  elements.inclination_rad = inclination_deg * kDeg;
  elements.raan_rad = raan_deg * kDeg;
  elements.true_anomaly_rad = argument_of_latitude_deg * kDeg;  // e = 0: periapsis at the node
  return astro::CartesianState::from_vector(epoch, astro::cartesian_from_keplerian(elements));
}

int run_simulate(const SimulateOptions& o) {
  const auto regime = maneuver::parse_orbit_regime(o.regime);
  if (!regime || (*regime != maneuver::OrbitRegime::Leo && *regime != maneuver::OrbitRegime::Geo)) {
    spdlog::error("--regime '{}' is not one of leo, geo", o.regime);
    return kExitBadInput;
  }
  std::optional<astro::ForceModelPreset> preset;
  if (o.force_model != "auto") {
    preset = astro::parse_force_model_preset(o.force_model);
    if (!preset) {
      spdlog::error("--force-model '{}' is not one of auto, twobody, j2, leo, geo", o.force_model);
      return kExitBadInput;
    }
  }
  astro::Epoch start;
  try {
    start = astro::Epoch::from_utc_iso(o.start_utc);
  } catch (const astro::TimeError& e) {
    spdlog::error("--start: {}", e.what());
    return kExitBadInput;
  }
  const double duration_s = o.days * 86400.0;
  const double interval_s = o.od_interval_hours * 3600.0;
  const double burn_s = o.burn_at_hours * 3600.0;
  if (!(interval_s > 0.0) || !(duration_s > 0.0) || burn_s < 0.0 || burn_s > duration_s) {
    spdlog::error("need --days > 0, --od-interval-hours > 0 and 0 <= --burn-at-hours <= days*24");
    return kExitBadInput;
  }
  const Eigen::Vector3d burn_direction_rtn(o.burn_dv_rtn_mps[0], o.burn_dv_rtn_mps[1],
                                           o.burn_dv_rtn_mps[2]);
  if (o.burning_objects > 1 && (!(o.burn_min_mps > 0.0) || o.burn_max_mps < o.burn_min_mps ||
                                burn_direction_rtn.norm() == 0.0)) {
    spdlog::error(
        "several burning objects need 0 < --burn-min-mps <= --burn-max-mps and a "
        "non-zero --burn-dv-rtn-mps direction");
    return kExitBadInput;
  }
  const auto burn_model = maneuver::parse_maneuver_model(o.burn_model);
  if (!burn_model) {
    spdlog::error(
        "--burn-model '{}' is not one of impulsive-1, impulsive-2, lowthrust-1, "
        "lowthrust-2",
        o.burn_model);
    return kExitBadInput;
  }
  if (o.burn_directions != "fixed" && o.burn_directions != "random") {
    spdlog::error("--burn-directions '{}' is not one of fixed, random", o.burn_directions);
    return kExitBadInput;
  }
  const bool random_directions = o.burn_directions == "random";
  std::ofstream out(o.out_path);
  if (!out) {
    spdlog::error("cannot write '{}'", o.out_path);
    return kExitRuntimeFailure;
  }
  const astro::ForceModelPreset truth_model =
      preset.value_or(maneuver::regime_force_model(*regime));
  const astro::Propagator propagator(astro::make_force_model(truth_model));
  // The detector's own view of the covariance, for each burn's effect_sigma.
  maneuver::StatisticalTestSettings detector_settings;
  detector_settings.force_model = truth_model;
  const maneuver::JumpDetector detector(detector_settings);

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << Eigen::Vector3d::Constant(o.noise_m * o.noise_m),
      Eigen::Vector3d::Constant(o.noise_mps * o.noise_mps);
  const bool noisy = o.noise_m > 0.0 && o.noise_mps > 0.0;
  // Noise drawn from the reported covariance: x = L z, L L^T = C (Cholesky), z ~ N(0, I).
  const astro::Matrix6d noise_factor =
      noisy ? astro::Matrix6d(covariance.llt().matrixL()) : astro::Matrix6d::Zero();

  const auto od_count = static_cast<long>(std::floor(duration_s / interval_s + 1e-9)) + 1;
  struct SimObject {
    std::string id;
    astro::CartesianState state;  // truth at the last sample
    std::optional<maneuver::ManeuverHypothesis> maneuver;
    std::optional<long> outlier_index;                   // which OD is replaced by an outlier
    std::optional<astro::CartesianState> last_od_state;  // for effect_sigma
    double effect_sigma = 0.0;
  };
  const bool leo = *regime == maneuver::OrbitRegime::Leo;
  auto orbit = [&](int k, bool burning) {
    if (leo) {
      return burning && k == 0
                 ? circular_orbit(start, 7000e3, 51.6, 30.0, 0.0)
                 : circular_orbit(start, 7000e3 + 25e3 * (k % 20), burning ? 51.6 : 98.0,
                                  120.0 + 17.0 * k, 45.0 + 7.0 * k);
    }
    return circular_orbit(start, 42164e3 + 1e3 * (k % 10), 0.05 + 0.01 * (k % 5), 10.0 * k,
                          13.0 * k);
  };
  // The maneuver's span: one impulse has none; the others spread over it, all inside the OD gap
  // the maneuver starts in (a margin of 1 % of the gap at each end).
  const double margin_s = 0.01 * interval_s;
  double span_s = 0.0;
  if (*burn_model != maneuver::ManeuverModel::Impulsive1) {
    const double period_s =
        2.0 * astro::constants::kPi *
        std::sqrt(std::pow(orbit(0, true).position_m.norm(), 3) / astro::constants::kEarthMu_m3s2);
    span_s = o.burn_span_minutes >= 0.0 ? o.burn_span_minutes * 60.0
                                        : std::min(0.5 * period_s, 0.8 * interval_s);
    // A span longer than the OD gap puts ODs between two impulses, or inside long burns (each
    // OD then sees the maneuver so far).
    if (!(span_s > 0.0)) {
      spdlog::error("--burn-span-minutes must be positive for {}", o.burn_model);
      return kExitBadInput;
    }
  }
  const bool span_straddles_ods = span_s > interval_s - 2.0 * margin_s;
  // The burns of --burn-model from `first` over span_s, `dv_rtn` split equally between two:
  // two impulses at the span's ends; long burns over the whole span, or over its first and last
  // quarters (two in-plane arcs half a span apart, the shape of seed 001's eq. (13)).
  auto maneuver_from = [&](astro::Epoch first, Eigen::Vector3d dv_rtn) {
    // --burn-directions random: each burn's direction drawn uniformly on the sphere (a normalised
    // Gaussian vector), its share of |dv| kept.
    auto direction_of = [&](const Eigen::Vector3d& dv) -> Eigen::Vector3d {
      if (!random_directions) {
        return dv;
      }
      const Eigen::Vector3d u(unit_normal(rng), unit_normal(rng), unit_normal(rng));
      return dv.norm() * u.normalized();
    };
    maneuver::ManeuverHypothesis m;
    m.model = *burn_model;
    m.method = "argus simulate";
    switch (*burn_model) {
      case maneuver::ManeuverModel::Impulsive1:
        m.burns = {{first, 0.0, direction_of(dv_rtn)}};
        break;
      case maneuver::ManeuverModel::Impulsive2:
        m.burns = {{first, 0.0, direction_of(0.5 * dv_rtn)},
                   {first.plus_seconds(span_s), 0.0, direction_of(0.5 * dv_rtn)}};
        break;
      case maneuver::ManeuverModel::LowThrust1:
        m.burns = {{first, span_s, direction_of(dv_rtn)}};
        break;
      case maneuver::ManeuverModel::LowThrust2:
        m.burns = {{first, 0.25 * span_s, direction_of(0.5 * dv_rtn)},
                   {first.plus_seconds(0.75 * span_s), 0.25 * span_s, direction_of(0.5 * dv_rtn)}};
        break;
    }
    return m;
  };
  // A start moved back, if need be, so that the span ends inside the gap it starts in; a span
  // that straddles ODs keeps its start and end a margin away from them.
  auto fitted_in_gap = [&](double start_s) {
    const double gap_start_s = std::floor(start_s / interval_s) * interval_s;
    if (!span_straddles_ods) {
      return std::max(gap_start_s + margin_s,
                      std::min(start_s, gap_start_s + interval_s - margin_s - span_s));
    }
    double first_s =
        std::clamp(start_s, gap_start_s + margin_s, gap_start_s + interval_s - margin_s);
    const double last_offset_s = std::fmod(first_s + span_s, interval_s);
    if (last_offset_s < margin_s) {
      first_s += margin_s - last_offset_s;
    } else if (last_offset_s > interval_s - margin_s) {
      first_s -= last_offset_s - (interval_s - margin_s);
    }
    return first_s;
  };
  std::vector<SimObject> objects;
  const int burning = std::max(o.burning_objects, 0);
  const bool burn_enabled = burning > 0 && burn_direction_rtn.norm() > 0.0;
  for (int k = 0; k < burning; ++k) {
    SimObject object{fmt::format("{}", 90001 + k),
                     orbit(k, true),
                     std::nullopt,
                     std::nullopt,
                     std::nullopt,
                     0.0};
    if (burn_enabled) {
      if (burning == 1) {
        object.maneuver = maneuver_from(
            start.plus_seconds(span_s > 0.0 ? fitted_in_gap(burn_s) : burn_s), burn_direction_rtn);
      } else {
        // Log-spaced magnitudes; the epoch anywhere between the second OD and two ODs before
        // the end, so that an OD follows to confirm.
        const double fraction = static_cast<double>(k) / static_cast<double>(burning - 1);
        const double dv = o.burn_min_mps * std::pow(o.burn_max_mps / o.burn_min_mps, fraction);
        const double latest_s = std::max(
            interval_s, duration_s - 2.0 * interval_s - (span_straddles_ods ? span_s : 0.0));
        const double start_s = interval_s + uniform(rng) * (latest_s - interval_s);
        object.maneuver =
            maneuver_from(start.plus_seconds(span_s > 0.0 ? fitted_in_gap(start_s) : start_s),
                          burn_direction_rtn.normalized() * dv);
      }
    }
    objects.push_back(std::move(object));
  }
  for (int k = 0; k < o.quiet_objects; ++k) {
    objects.push_back({fmt::format("{}", 90001 + burning + k), orbit(burning + k, false),
                       std::nullopt, std::nullopt, std::nullopt, 0.0});
  }
  // Outliers on distinct quiet objects, never on the first two ODs (a track must exist) nor the
  // last (an OD must follow to refute them).
  if (o.outliers > o.quiet_objects || (o.outliers > 0 && od_count < 4)) {
    spdlog::error("--outliers needs as many quiet objects and at least 4 ODs per object");
    return kExitBadInput;
  }
  for (int k = 0; k < o.outliers; ++k) {
    auto& object = objects[static_cast<std::size_t>(burning + k)];
    object.outlier_index = 2 + static_cast<long>(uniform(rng) * static_cast<double>(od_count - 3));
  }

  std::size_t lines = 0;
  std::uint64_t sequence = 0;
  std::vector<nlohmann::json> truth_lines;
  for (long k = 0; k < od_count; ++k) {
    const astro::Epoch epoch = start.plus_seconds(static_cast<double>(k) * interval_s);
    for (auto& object : objects) {
      bool burned_now = false;
      astro::CartesianState unburned;
      const maneuver::ManeuverHypothesis* m = object.maneuver ? &*object.maneuver : nullptr;
      // What of the maneuver lies between the last OD and this one: every impulse in the gap,
      // and each long burn's part in it (its constant RTN acceleration over the overlap, so the
      // part's dv is the burn's in proportion): an OD inside a maneuver sees it so far.
      maneuver::ManeuverHypothesis since_last_od;
      if (m != nullptr) {
        since_last_od.model = m->model;
        for (const auto& burn : m->burns) {
          if (burn.is_impulsive()) {
            if (object.state.epoch < burn.start && burn.start <= epoch) {
              since_last_od.burns.push_back(burn);
            }
            continue;
          }
          if (object.state.epoch < burn.start && burn.end() <= epoch) {
            since_last_od.burns.push_back(burn);  // the whole burn in this gap
            continue;
          }
          const astro::Epoch from = std::max(burn.start, object.state.epoch);
          const astro::Epoch to = std::min(burn.end(), epoch);
          if (from < to) {
            const double part_s = to.seconds_since(from);
            since_last_od.burns.push_back(
                {from, part_s, burn.dv_rtn_mps * (part_s / burn.duration_s)});
          }
        }
      }
      if (!since_last_od.burns.empty()) {
        // Through the burns (impulses in the RTN frame of the state at their epoch, long burns
        // as RTN thrust), as the estimator models them. The truth line and the effect are the
        // first burn's OD's: the jump the detector has to see.
        burned_now = since_last_od.burns.front().start == m->burns.front().start;
        unburned = propagator.propagate_to(object.state, epoch);
        object.state = maneuver::propagate_through_maneuver(propagator.shared_force_model(),
                                                            astro::IntegratorSettings{},
                                                            object.state, since_last_od, epoch);
      } else {
        object.state = propagator.propagate_to(object.state, epoch);
      }
      io::StateRecord record;
      record.object_id = object.id;
      record.frame = astro::Frame::GCRF;
      record.state = object.state;
      if (noisy) {
        // z drawn position and velocity axis by axis, as earlier releases did, so that a
        // seed keeps its scenario.
        astro::Vector6d z;
        for (int i = 0; i < 3; ++i) {
          z(i) = unit_normal(rng);
          z(3 + i) = unit_normal(rng);
        }
        const astro::Vector6d noise = noise_factor * z;
        record.state.position_m += noise.head<3>();
        record.state.velocity_mps += noise.tail<3>();
        record.covariance = covariance;
      }
      if (burned_now && object.last_od_state) {
        // The burn's effect at this OD: the burned truth against the unburned one, in the
        // detector's covariance of the pair (previous OD through the STM + process noise + this
        // OD's covariance).
        const maneuver::OdSample previous{*object.last_od_state, record.covariance, {}, {}};
        const auto prediction = detector.predict(previous, epoch);
        const maneuver::OdSample burned{object.state, record.covariance, {}, {}};
        const auto effect = maneuver::test_jump_mahalanobis(
            unburned, object.state, prediction.covariance + detector.od_covariance(burned), 0.0);
        object.effect_sigma = effect.distance;
        // "epoch", "dv_rtn_mps" (the sum) and "dv_mps" (the sum of |dv|, as a report's
        // dv_total_mps) describe the whole maneuver; "burns" each burn.
        Eigen::Vector3d dv_sum = Eigen::Vector3d::Zero();
        nlohmann::json burns = nlohmann::json::array();
        for (const auto& burn : m->burns) {
          dv_sum += burn.dv_rtn_mps;
          burns.push_back(
              {{"start", burn.start.to_utc_iso()},
               {"duration_s", burn.duration_s},
               {"dv_rtn_mps", {burn.dv_rtn_mps.x(), burn.dv_rtn_mps.y(), burn.dv_rtn_mps.z()}}});
        }
        truth_lines.push_back({{"kind", "burn"},
                               {"object_id", object.id},
                               {"model", maneuver::to_string(m->model)},
                               {"epoch", m->burns.front().start.to_utc_iso()},
                               {"dv_rtn_mps", {dv_sum.x(), dv_sum.y(), dv_sum.z()}},
                               {"dv_mps", m->dv_total_mps()},
                               {"burns", std::move(burns)},
                               {"effect_sigma", object.effect_sigma}});
      }
      object.last_od_state = record.state;
      if (object.outlier_index && *object.outlier_index == k) {
        Eigen::Vector3d direction(unit_normal(rng), unit_normal(rng), unit_normal(rng));
        record.state.position_m += o.outlier_offset_m * direction.normalized();
        object.last_od_state = object.state;  // the next OD is judged against the truth
        truth_lines.push_back(
            {{"kind", "outlier"}, {"object_id", object.id}, {"epoch", epoch.to_utc_iso()}});
      }
      record.source = "argus simulate";
      record.od_sequence = ++sequence;
      out << io::format_state_line(record) << '\n';
      ++lines;
    }
  }
  if (!o.truth_path.empty()) {
    std::ofstream truth(o.truth_path);
    if (!truth) {
      spdlog::error("cannot write '{}'", o.truth_path);
      return kExitRuntimeFailure;
    }
    for (const auto& line : truth_lines) {
      truth << line.dump() << '\n';
    }
  }
  spdlog::info("wrote {} ODs of {} objects to {} ({} {} maneuvers, {} outliers){}", lines,
               objects.size(), o.out_path, burn_enabled ? burning : 0, o.burn_model, o.outliers,
               burn_enabled && burning == 1
                   ? fmt::format("; object 90001 burns {:.3f} m/s from {}",
                                 objects.front().maneuver->dv_total_mps(),
                                 objects.front().maneuver->burns.front().start.to_utc_iso())
                   : "");
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = root.add_subcommand(
      "simulate",
      "Write a state JSON Lines scenario with known maneuvers (objects 90001...), quiet objects "
      "after them and optional outlier ODs, for demos, tests and benchmarks");
  cmd->add_option("--out", o->out_path, "State JSON Lines file to write")->required();
  cmd->add_option("--truth", o->truth_path, "Also write the injected burn(s) as JSON Lines");
  cmd->add_option("--start", o->start_utc, "UTC epoch of the first OD")->capture_default_str();
  cmd->add_option("--days", o->days, "Length of the scenario [days]")->capture_default_str();
  cmd->add_option("--od-interval-hours", o->od_interval_hours, "Time between ODs [h]")
      ->capture_default_str();
  cmd->add_option("--burn-at-hours", o->burn_at_hours,
                  "Burn epoch after --start [h] (a maneuver with a span: moved back, if need be, "
                  "to end inside the OD gap)")
      ->capture_default_str();
  cmd->add_option("--burn-dv-rtn-mps", o->burn_dv_rtn_mps,
                  "Maneuver delta-v in RTN [m/s], three numbers (split equally between two "
                  "burns); 0,0,0 for no burn")
      ->expected(3)
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--quiet-objects", o->quiet_objects, "Number of objects without a burn")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--noise-m", o->noise_m, "1-sigma OD position noise per axis [m]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--noise-mps", o->noise_mps, "1-sigma OD velocity noise per axis [m/s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed of the noise")->capture_default_str();
  cmd->add_option("--force-model", o->force_model,
                  "Truth dynamics: auto (the regime's, as argus detect predicts with), twobody, "
                  "j2, leo, geo")
      ->capture_default_str();
  cmd->add_option("--regime", o->regime, "Orbits of the objects: leo or geo")
      ->capture_default_str();
  cmd->add_option("--burning-objects", o->burning_objects,
                  "Objects that burn once (90001...); with more than one, the burn magnitudes "
                  "are log-spaced over --burn-min-mps..--burn-max-mps at random epochs")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--burn-min-mps", o->burn_min_mps, "Smallest burn [m/s]")->capture_default_str();
  cmd->add_option("--burn-max-mps", o->burn_max_mps, "Largest burn [m/s]")->capture_default_str();
  cmd->add_option("--burn-model", o->burn_model,
                  "Maneuver of each burning object: impulsive-1 (one impulse), impulsive-2 (two "
                  "at the ends of the span), lowthrust-1 (one constant RTN thrust over the "
                  "span), lowthrust-2 (over its first and last quarters)")
      ->capture_default_str();
  cmd->add_option("--burn-span-minutes", o->burn_span_minutes,
                  "First burn's start to last burn's end [min]; longer than an OD gap, it puts ODs "
                  "between two impulses or inside long burns; default half a revolution or 0.8 "
                  "of --od-interval-hours, whichever is shorter");
  cmd->add_option("--burn-directions", o->burn_directions,
                  "fixed: every burn along --burn-dv-rtn-mps; random: each burn in its own "
                  "random direction, with its share of the magnitude")
      ->capture_default_str();
  cmd->add_option("--outliers", o->outliers,
                  "Quiet objects that get one bad OD each (listed in --truth)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--outlier-offset-m", o->outlier_offset_m,
                  "Position error of an outlier OD [m], in a random direction")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace argus::cli
