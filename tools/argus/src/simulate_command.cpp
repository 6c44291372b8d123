// `argus simulate`: a scenario generator with a known maneuver, for the demo and the tests.
//
// Object 90001 flies a near-circular LEO orbit and makes one impulsive burn; objects 90002...
// fly quiet orbits. ODs are sampled at a fixed interval from the truth propagated with the
// chosen force model, perturbed by Gaussian noise whose covariance each OD reports.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <random>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/io/state_jsonl.hpp"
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
  std::string force_model = "j2";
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
  const auto preset = astro::parse_force_model_preset(o.force_model);
  if (!preset) {
    spdlog::error("--force-model '{}' is not one of twobody, j2, leo, geo", o.force_model);
    return kExitBadInput;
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
  std::ofstream out(o.out_path);
  if (!out) {
    spdlog::error("cannot write '{}'", o.out_path);
    return kExitRuntimeFailure;
  }
  const astro::Propagator propagator(astro::make_force_model(*preset));
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << Eigen::Vector3d::Constant(o.noise_m * o.noise_m),
      Eigen::Vector3d::Constant(o.noise_mps * o.noise_mps);

  const Eigen::Vector3d burn_dv_rtn(o.burn_dv_rtn_mps[0], o.burn_dv_rtn_mps[1],
                                    o.burn_dv_rtn_mps[2]);
  const astro::Epoch burn_epoch = start.plus_seconds(burn_s);
  const bool burn_enabled = burn_dv_rtn.norm() > 0.0;

  struct SimObject {
    std::string id;
    astro::CartesianState state;  // truth at the last sample
    bool burns;
  };
  std::vector<SimObject> objects;
  objects.push_back({"90001", circular_orbit(start, 7000e3, 51.6, 30.0, 0.0), burn_enabled});
  for (int k = 0; k < o.quiet_objects; ++k) {
    objects.push_back({fmt::format("{}", 90002 + k),
                       circular_orbit(start, 7200e3 + 50e3 * k, 98.0, 120.0 + 17.0 * k, 45.0),
                       false});
  }

  std::size_t lines = 0;
  std::uint64_t sequence = 0;
  const auto od_count = static_cast<long>(std::floor(duration_s / interval_s + 1e-9)) + 1;
  for (long k = 0; k < od_count; ++k) {
    const astro::Epoch epoch = start.plus_seconds(static_cast<double>(k) * interval_s);
    for (auto& object : objects) {
      if (object.burns && object.state.epoch < burn_epoch && burn_epoch <= epoch) {
        // Impulse in the RTN frame of the state at the burn epoch.
        auto at_burn = propagator.propagate_to(object.state, burn_epoch);
        const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
        at_burn.velocity_mps += to_rtn.transpose() * burn_dv_rtn;
        object.state = at_burn;
      }
      object.state = propagator.propagate_to(object.state, epoch);
      io::StateRecord record;
      record.object_id = object.id;
      record.frame = astro::Frame::GCRF;
      record.state = object.state;
      for (int i = 0; i < 3; ++i) {
        record.state.position_m(i) += o.noise_m * unit_normal(rng);
        record.state.velocity_mps(i) += o.noise_mps * unit_normal(rng);
      }
      if (o.noise_m > 0.0 && o.noise_mps > 0.0) {
        record.covariance = covariance;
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
    if (burn_enabled) {
      const nlohmann::json burn = {
          {"object_id", "90001"},
          {"epoch", burn_epoch.to_utc_iso()},
          {"dv_rtn_mps", {burn_dv_rtn.x(), burn_dv_rtn.y(), burn_dv_rtn.z()}},
          {"dv_mps", burn_dv_rtn.norm()}};
      truth << burn.dump() << '\n';
    }
  }
  spdlog::info("wrote {} ODs of {} objects to {}{}", lines, objects.size(), o.out_path,
               burn_enabled ? fmt::format("; object 90001 burns {:.3f} m/s at {}",
                                          burn_dv_rtn.norm(), burn_epoch.to_utc_iso())
                            : "");
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = root.add_subcommand(
      "simulate",
      "Write a state JSON Lines scenario with one known impulsive burn (object 90001) and quiet "
      "objects (90002, ...), for demos and tests");
  cmd->add_option("--out", o->out_path, "State JSON Lines file to write")->required();
  cmd->add_option("--truth", o->truth_path, "Also write the injected burn(s) as JSON Lines");
  cmd->add_option("--start", o->start_utc, "UTC epoch of the first OD")->capture_default_str();
  cmd->add_option("--days", o->days, "Length of the scenario [days]")->capture_default_str();
  cmd->add_option("--od-interval-hours", o->od_interval_hours, "Time between ODs [h]")
      ->capture_default_str();
  cmd->add_option("--burn-at-hours", o->burn_at_hours, "Burn epoch after --start [h]")
      ->capture_default_str();
  cmd->add_option("--burn-dv-rtn-mps", o->burn_dv_rtn_mps,
                  "Burn delta-v in RTN [m/s], three numbers; 0,0,0 for no burn")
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
  cmd->add_option("--force-model", o->force_model, "Truth dynamics: twobody, j2, leo, geo")
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace argus::cli
