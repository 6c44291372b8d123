// De-orbit and skip-entry scenarios (seed 000, Tables 1 and 2).
#include "argus/entry/scenarios.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "argus/astro/elements.hpp"

namespace argus::entry {
namespace {

constexpr double kPi = astro::constants::kPi;

struct LocalFrame {
  Eigen::Vector3d east, north, up;
};
LocalFrame local_frame(double lon, double lat) {
  return {{-std::sin(lon), std::cos(lon), 0.0},
          {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)},
          {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}};
}

}  // namespace

std::optional<EntryInterface> deorbit_entry_interface(const DeorbitScenario& sc,
                                                      const Planet& planet) {
  const double mu = planet.mu_m3s2;
  const double r0 = planet.radius_m + sc.orbit_altitude_m;
  const double r_ei = planet.radius_m + sc.entry_interface_m;
  const double vc = std::sqrt(mu / r0);
  // Velocity after the burn in the local (radial, transverse) frame.
  const double v_t = vc + sc.dv_mps * std::cos(sc.thrust_angle_rad);
  const double v_r = sc.dv_mps * std::sin(sc.thrust_angle_rad);
  const double h = r0 * v_t;  // specific angular momentum
  const double p = h * h / mu;
  // Eccentricity vector components along (radial, transverse) at the burn: e cos f0, e sin f0.
  const double e_cos = p / r0 - 1.0;
  const double e_sin = v_r * h / mu;
  const double e = std::hypot(e_cos, e_sin);
  const double f0 = std::atan2(e_sin, e_cos);
  const double rp = p / (1.0 + e);
  if (!(e < 1.0) || rp > r_ei) return std::nullopt;
  // Descending to r_ei: the true anomaly in (pi, 2 pi) where r = r_ei.
  const double cos_f = std::clamp((p / r_ei - 1.0) / e, -1.0, 1.0);
  const double f_ei = 2.0 * kPi - std::acos(cos_f);
  double df = f_ei - f0;
  df = std::fmod(df + 4.0 * kPi, 2.0 * kPi);
  const double a = p / (1.0 - e * e);
  const double n = std::sqrt(mu / (a * a * a));
  double m0 = astro::mean_from_true_anomaly(f0 < 0.0 ? f0 + 2.0 * kPi : f0, e);
  double m1 = astro::mean_from_true_anomaly(f_ei, e);
  double dm = std::fmod(m1 - m0 + 4.0 * kPi, 2.0 * kPi);
  EntryInterface out;
  out.coast_s = dm / n;
  out.perigee_altitude_m = rp - planet.radius_m;
  const double speed = std::sqrt(mu * (2.0 / r_ei - 1.0 / a));
  const double v_radial = mu / h * e * std::sin(f_ei);
  const double v_transverse = h / r_ei;
  out.inertial_speed_mps = speed;
  out.inertial_flight_path_rad = std::atan2(v_radial, v_transverse);
  // Orbit plane: node on x at the burn, argument of latitude u = df at the interface.
  const double u = df;
  const Eigen::Vector3d x_node(1.0, 0.0, 0.0);
  const Eigen::Vector3d y_plane(0.0, std::cos(sc.inclination_rad), std::sin(sc.inclination_rad));
  const Eigen::Vector3d r_hat = std::cos(u) * x_node + std::sin(u) * y_plane;
  const Eigen::Vector3d t_hat = -std::sin(u) * x_node + std::cos(u) * y_plane;
  const Eigen::Vector3d r_vec = r_ei * r_hat;
  const Eigen::Vector3d v_vec = v_radial * r_hat + v_transverse * t_hat;
  const Eigen::Vector3d omega(0.0, 0.0, planet.rotation_radps);
  const Eigen::Vector3d v_rel = v_vec - omega.cross(r_vec);
  const double lat = std::asin(r_hat.z());
  const double lon = std::atan2(r_hat.y(), r_hat.x());
  const LocalFrame fr = local_frame(lon, lat);
  EntryState& s = out.state;
  s.time_s = 0.0;
  s.speed_mps = v_rel.norm();
  s.flight_path_rad = std::asin(v_rel.dot(fr.up) / s.speed_mps);
  s.course_rad = std::atan2(v_rel.dot(fr.north), v_rel.dot(fr.east));
  s.altitude_m = sc.entry_interface_m;
  s.range_m = 0.0;
  s.cross_range_m = planet.radius_m * lat;
  return out;
}

double apogee_altitude_after_exit(const EntryState& exit, const Planet& planet) {
  const double lat = exit.cross_range_m / planet.radius_m;
  const LocalFrame fr = local_frame(0.0, lat);
  const double r = planet.radius_m + exit.altitude_m;
  const Eigen::Vector3d r_vec = r * fr.up;
  const double ct = std::cos(exit.flight_path_rad);
  const Eigen::Vector3d v_rel = exit.speed_mps * (ct * std::cos(exit.course_rad) * fr.east +
                                                  ct * std::sin(exit.course_rad) * fr.north +
                                                  std::sin(exit.flight_path_rad) * fr.up);
  const Eigen::Vector3d v = v_rel + Eigen::Vector3d(0.0, 0.0, planet.rotation_radps).cross(r_vec);
  const double energy = 0.5 * v.squaredNorm() - planet.mu_m3s2 / r;
  if (energy >= 0.0) return std::numeric_limits<double>::infinity();
  const double a = -planet.mu_m3s2 / (2.0 * energy);
  const double h = r_vec.cross(v).norm();
  const double e = std::sqrt(std::max(0.0, 1.0 - h * h / (planet.mu_m3s2 * a)));
  return a * (1.0 + e) - planet.radius_m;
}

SkipSolution solve_skip_entry_angle(EntryProblem problem, double target_apogee_m,
                                    const TrajectoryModel& run) {
  // f(theta0) = apogee - target: negative when captured (no exit) or too low, positive when
  // too shallow (higher apogee or escape). Scan from steep to shallow for the sign change,
  // then bisect.
  problem.stop_at_ricochet = false;
  auto evaluate = [&](double theta0, EntryResult& out) {
    problem.initial.flight_path_rad = theta0;
    out = run(problem);
    if (out.end != EntryEnd::AtmosphereExit) return -1e12;
    const double apogee = apogee_altitude_after_exit(out.final_state, problem.planet);
    return std::isfinite(apogee) ? apogee - target_apogee_m : 1e12;
  };
  SkipSolution solution;
  const double deg = kPi / 180.0;
  EntryResult tr;
  double lo = -30.0 * deg;
  double f_lo = evaluate(lo, tr);
  double hi = lo;
  double f_hi = f_lo;
  bool bracketed = false;
  for (double theta = -30.0 * deg + 0.25 * deg; theta <= -0.5 * deg + 1e-12; theta += 0.25 * deg) {
    const double f = evaluate(theta, tr);
    if (f_lo < 0.0 && f >= 0.0) {
      hi = theta;
      f_hi = f;
      bracketed = true;
      break;
    }
    lo = theta;
    f_lo = f;
  }
  if (!bracketed) return solution;
  (void)f_hi;
  for (int it = 0; it < 60 && hi - lo > 1e-10; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (evaluate(mid, tr) < 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  solution.theta0_rad = hi;
  const double f = evaluate(hi, solution.trajectory);
  solution.apogee_m = f + target_apogee_m;
  solution.converged = solution.trajectory.end == EntryEnd::AtmosphereExit &&
                       std::abs(f) < 1e-3 * std::max(1.0, target_apogee_m);
  return solution;
}

double allen_eggers_speed_mps(double entry_speed_mps, double flight_path_rad, double density_kgm3,
                              double ballistic_coefficient_kgm2, double beta_per_m) {
  return entry_speed_mps * std::exp(-density_kgm3 / (2.0 * ballistic_coefficient_kgm2 * beta_per_m *
                                                     std::sin(std::abs(flight_path_rad))));
}

double allen_eggers_peak_deceleration_mps2(double entry_speed_mps, double flight_path_rad,
                                           double beta_per_m) {
  return beta_per_m * entry_speed_mps * entry_speed_mps * std::sin(std::abs(flight_path_rad)) /
         (2.0 * std::exp(1.0));
}

double allen_eggers_peak_density_kgm3(double flight_path_rad, double ballistic_coefficient_kgm2,
                                      double beta_per_m) {
  return ballistic_coefficient_kgm2 * beta_per_m * std::sin(std::abs(flight_path_rad));
}

}  // namespace argus::entry
