// Reentry predictions from a GCRF state: Kepler coast to the interface, then seed 000's
// analytic method and the numerical reference.
#include "argus/entry/reentry_prediction.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"

namespace argus::entry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

Eigen::Vector3d unit_vector(double lat, double lon) {
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

ReentryOutcome make_outcome(const EntryResult& r, const ReentryPrediction& p, const Planet& planet,
                            double lat0, double lon0) {
  ReentryOutcome out;
  out.trajectory = r;
  out.end_epoch = p.entry_interface_epoch.plus_seconds(r.final_state.time_s);
  const double lat1 = r.final_state.cross_range_m / planet.radius_m;
  const double lon1 = lon0 + r.final_state.range_m / planet.radius_m;
  out.latitude_deg = lat1 * kDeg;
  out.longitude_deg = std::remainder(lon1, 2.0 * kPi) * kDeg;
  // Great circle through the entry point along its ground heading (course from east).
  const Eigen::Vector3d p0 = unit_vector(lat0, lon0);
  const Eigen::Vector3d east(-std::sin(lon0), std::cos(lon0), 0.0);
  const Eigen::Vector3d north = p0.cross(east);
  const double course = p.entry_state.course_rad;
  const Eigen::Vector3d heading = std::cos(course) * east + std::sin(course) * north;
  const Eigen::Vector3d pole = p0.cross(heading);
  const Eigen::Vector3d p1 = unit_vector(lat1, lon1);
  out.crossrange_m = planet.radius_m * std::asin(std::clamp(p1.dot(pole), -1.0, 1.0));
  out.downrange_m = planet.radius_m * std::atan2(p1.dot(heading), p1.dot(p0));
  return out;
}

nlohmann::json outcome_json(const ReentryOutcome& o) {
  const EntryResult& r = o.trajectory;
  return {{"end", std::string(to_string(r.end))},
          {"end_epoch_utc", o.end_epoch.to_utc_iso(3)},
          {"t_s", r.final_state.time_s},
          {"downrange_km", o.downrange_m * 1e-3},
          {"crossrange_km", o.crossrange_m * 1e-3},
          {"latitude_deg", o.latitude_deg},
          {"longitude_deg", o.longitude_deg},
          {"speed_kms", r.final_state.speed_mps * 1e-3},
          {"flight_path_deg", r.final_state.flight_path_rad * kDeg},
          {"peak_g", r.peak_load_g},
          {"peak_g_altitude_km", r.peak_load_altitude_m * 1e-3}};
}

}  // namespace

std::optional<ReentryPrediction> predict_reentry(const astro::CartesianState& state,
                                                 double ballistic_coefficient_kgm2,
                                                 const ReentryOptions& options) {
  if (!(ballistic_coefficient_kgm2 > 0.0)) {
    throw std::invalid_argument("predict_reentry: ballistic coefficient must be > 0");
  }
  if (!options.atmosphere) throw std::invalid_argument("predict_reentry: no atmosphere");
  const Planet& planet = options.planet;
  const double mu = planet.mu_m3s2;
  const astro::KeplerianElements el = astro::keplerian_from_cartesian(state.as_vector(), mu);
  const double a = el.semi_major_axis_m;
  const double e = el.eccentricity;
  if (!(a > 0.0) || !(e < 1.0)) return std::nullopt;
  const double rp = a * (1.0 - e);
  if (rp - planet.radius_m >= options.perigee_threshold_m) return std::nullopt;

  ReentryPrediction p;
  p.perigee_altitude_m = rp - planet.radius_m;
  p.ballistic_coefficient_kgm2 = ballistic_coefficient_kgm2;
  p.atmosphere = std::string(options.atmosphere->name());
  p.end_altitude_m = options.end_altitude_m;

  // The next descending crossing of the interface radius (now, if already below it).
  const double r_ei = planet.radius_m + options.entry_interface_m;
  astro::CartesianState at_ei = state;
  if (state.position_m.norm() > r_ei) {
    const double semi_latus = a * (1.0 - e * e);
    const double cos_f = std::clamp((semi_latus / r_ei - 1.0) / e, -1.0, 1.0);
    const double f_ei = 2.0 * kPi - std::acos(cos_f);
    const double n = std::sqrt(mu / (a * a * a));
    const double m_now = astro::mean_from_true_anomaly(el.true_anomaly_rad, e);
    const double m_ei = astro::mean_from_true_anomaly(f_ei, e);
    const double dm = std::fmod(m_ei - m_now + 4.0 * kPi, 2.0 * kPi);
    astro::KeplerianElements el_ei = el;
    el_ei.true_anomaly_rad = f_ei;
    at_ei = astro::CartesianState::from_vector(state.epoch.plus_seconds(dm / n),
                                               astro::cartesian_from_keplerian(el_ei, mu));
  }
  p.entry_interface_epoch = at_ei.epoch;
  // Earth-fixed position and velocity (ITRF velocity is relative to the rotating Earth).
  const astro::CartesianState fixed = astro::from_gcrf(at_ei, astro::Frame::ITRF);
  const Eigen::Vector3d& r = fixed.position_m;
  const double lat0 = std::asin(r.z() / r.norm());
  const double lon0 = std::atan2(r.y(), r.x());
  const Eigen::Vector3d up = r.normalized();
  const Eigen::Vector3d east(-std::sin(lon0), std::cos(lon0), 0.0);
  const Eigen::Vector3d north = up.cross(east);
  const Eigen::Vector3d& v = fixed.velocity_mps;
  EntryState& s = p.entry_state;
  s.time_s = 0.0;
  s.speed_mps = v.norm();
  s.flight_path_rad = std::asin(v.dot(up) / s.speed_mps);
  s.course_rad = std::atan2(v.dot(north), v.dot(east));
  s.altitude_m = r.norm() - planet.radius_m;
  s.range_m = 0.0;
  s.cross_range_m = planet.radius_m * lat0;
  p.entry_latitude_deg = lat0 * kDeg;
  p.entry_longitude_deg = lon0 * kDeg;

  EntryProblem problem;
  problem.planet = planet;
  problem.atmosphere = options.atmosphere;
  problem.vehicle.ballistic_coefficient_kgm2 = ballistic_coefficient_kgm2;
  problem.initial = s;
  problem.end_altitude_m = options.end_altitude_m;
  problem.exit_altitude_m = std::max(options.entry_interface_m, s.altitude_m) + 1.0;
  p.analytic = make_outcome(analytic_entry(problem, options.analytic), p, planet, lat0, lon0);
  if (options.run_numeric) {
    NumericSettings numeric;
    numeric.keep_samples = false;
    const EntryResult n = integrate_entry(problem, numeric);
    p.numeric = make_outcome(n, p, planet, lat0, lon0);
    if (n.end == EntryEnd::EndAltitude) {
      EntryProblem to_ground = problem;
      to_ground.initial = n.final_state;
      to_ground.end_altitude_m = 0.0;
      p.impact = make_outcome(integrate_entry(to_ground, numeric), p, planet, lat0, lon0);
    }
  }
  return p;
}

nlohmann::json to_json(const ReentryPrediction& p) {
  nlohmann::json j = {{"perigee_altitude_km", p.perigee_altitude_m * 1e-3},
                      {"ballistic_coefficient_kgm2", p.ballistic_coefficient_kgm2},
                      {"atmosphere", p.atmosphere},
                      {"end_altitude_km", p.end_altitude_m * 1e-3},
                      {"entry_interface",
                       {{"epoch_utc", p.entry_interface_epoch.to_utc_iso(3)},
                        {"latitude_deg", p.entry_latitude_deg},
                        {"longitude_deg", p.entry_longitude_deg},
                        {"altitude_km", p.entry_state.altitude_m * 1e-3},
                        {"speed_kms", p.entry_state.speed_mps * 1e-3},
                        {"flight_path_deg", p.entry_state.flight_path_rad * kDeg},
                        {"course_deg", p.entry_state.course_rad * kDeg}}},
                      {"analytic", outcome_json(p.analytic)}};
  if (p.numeric) j["numeric"] = outcome_json(*p.numeric);
  if (p.impact) {
    j["impact"] = {{"epoch_utc", p.impact->end_epoch.to_utc_iso(3)},
                   {"latitude_deg", p.impact->latitude_deg},
                   {"longitude_deg", p.impact->longitude_deg},
                   {"downrange_km", p.impact->downrange_m * 1e-3},
                   {"crossrange_km", p.impact->crossrange_m * 1e-3}};
  }
  return j;
}

}  // namespace argus::entry
