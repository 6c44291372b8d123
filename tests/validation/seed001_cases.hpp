#pragma once
// Seed 001's six verification cases (Karatunov, Tables 1-3; ../shared/docs/seed-001-maneuvers.md),
// rebuilt physically consistent on a circular orbit, with the states a numerical propagator
// gives: the truth as a ManeuverHypothesis, the OD before, and ODs after the burn at several
// epochs. Shared by the first-guess validation and the refinement validation.
//
// The paper's angles:
// * theta: in-plane direction of an impulse, from the local radial direction R towards the
//   transverse direction T (theta = 90 deg is a pure prograde impulse; Table 1's 110 deg has a
//   small inward radial part);
// * psi: out-of-plane angle, the elevation of the impulse or thrust above the orbit plane
//   towards N = r x v (for long burns the yaw of (10): psi = atan(w_z / w_t)).
// So an impulse is dv_RTN = dV (cos psi cos theta, cos psi sin theta, sin psi), and a long burn
// thrusts w (0, cos psi, sin psi) in RTN (thrust fixed in the orbital frame, as the paper assumes).
//
// What we chose where the paper is silent or inconsistent:
// * orbit: circular, mean motion n = 1.0993e-3 rad/s (the paper's numbers fit it: w = 3.499e-2
//   m/s^2 over 90 deg gives 50 m/s), i.e. a = (mu / n^2)^(1/3) = 6908.4 km (~530 km altitude),
//   inclination 51.6 deg, RAAN 30 deg, argument of latitude 0 at t0 = 2026-03-01T00:00:00Z;
// * force model: point mass + J2 (astro preset J2). The seed's formulas are two-body linear
//   theory; J2 is the dominant real perturbation at 530 km, so the first guesses are tested on
//   the dynamics a catalog sees, and the refinement can reuse the same force model exactly;
// * "Time" in Table 1 is read as the time of the burn after t0 (3:30:47.1 = 12647.1 s);
// * the long burns (Tables 2-3) are given no epoch: ignition at the same 3:30:47.1;
// * long 2 (dV 25 m/s) and long 4 (w 6.998e-2 m/s^2, dV 50 m/s) contradict dV = dphi (w/wc) V0
//   with dphi = 90 deg; we keep the printed dV, w and psi, and take the arc they imply:
//   dphi = dV n / w = 45 deg for both (the arc is the derived quantity: ignition to cut-off);
// * post-burn ODs at t0 + 5 h, 5.5 h and 6 h.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/astro/elements.hpp"
#include "argus/astro/force_model.hpp"
#include "argus/astro/forces/thrust.hpp"
#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/maneuver_model.hpp"

namespace argus::validation {

inline constexpr double kSeed001MeanMotion_radps = 1.0993e-3;
inline constexpr double kSeed001Deg = astro::constants::kPi / 180.0;

inline double seed001_radius_m() {
  return std::cbrt(astro::constants::kEarthMu_m3s2 /
                   (kSeed001MeanMotion_radps * kSeed001MeanMotion_radps));
}

// One printed line of the paper's tables, and our truth for it.
struct Seed001Quantity {
  std::string name;  // "dV", "theta", "psi", "time", "dphi", "w"
  std::string unit;  // "m/s", "deg", "s", "m/s^2"
  double paper_given = 0.0;
  double paper_estimate = 0.0;
  std::string paper_error;  // as printed ("0.02 %", "5.8 s")
  double truth = 0.0;       // our rebuilt case (= paper_given unless rebuilt)
  // The paper's error recomputed from its printed values (the printed % do not always match):
  // |estimate - given| / |given| for every quantity but time, |estimate - given| [s] for time.
  double paper_error_value() const {
    const double diff = std::abs(paper_estimate - paper_given);
    return name == "time" ? diff : diff / std::abs(paper_given);
  }
};

struct Seed001Case {
  std::string name;  // "impulsive 1", ..., "long 4"
  maneuver::ManeuverHypothesis truth;
  astro::CartesianState before;              // t0
  std::vector<astro::CartesianState> after;  // post-burn ODs, increasing epochs
  std::vector<Seed001Quantity> paper;        // the paper's row with our truth
  std::string rebuilt;                       // what was changed against the paper, if anything
};

// The force model of the cases (J2 by default; TwoBody isolates the linearisation error).
inline std::shared_ptr<const astro::ForceModel> seed001_force_model(
    astro::ForceModelPreset preset = astro::ForceModelPreset::J2) {
  return astro::make_force_model(preset);
}

inline astro::CartesianState seed001_initial_state() {
  astro::KeplerianElements k;
  k.semi_major_axis_m = seed001_radius_m();
  k.inclination_rad = 51.6 * kSeed001Deg;
  k.raan_rad = 30.0 * kSeed001Deg;
  return astro::CartesianState::from_vector(astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
                                            astro::cartesian_from_keplerian(k));
}

// dv_RTN of an impulse of magnitude dv at the paper's angles (see above).
inline Eigen::Vector3d seed001_impulse_rtn(double dv_mps, double theta_deg, double psi_deg) {
  const double theta = theta_deg * kSeed001Deg;
  const double psi = psi_deg * kSeed001Deg;
  return dv_mps * Eigen::Vector3d(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                                  std::sin(psi));
}

namespace detail {

inline std::vector<astro::Epoch> seed001_post_epochs(astro::Epoch t0) {
  return {t0.plus_seconds(5.0 * 3600.0), t0.plus_seconds(5.5 * 3600.0),
          t0.plus_seconds(6.0 * 3600.0)};
}

inline Seed001Case impulsive_case(const std::string& name, double dv_mps, double theta_deg,
                                  double psi_deg, double time_s,
                                  const std::vector<double>& paper_estimates,
                                  const std::vector<std::string>& paper_errors,
                                  astro::ForceModelPreset preset) {
  const astro::Propagator propagator(seed001_force_model(preset));
  Seed001Case c;
  c.name = name;
  c.before = seed001_initial_state();
  const astro::Epoch burn = c.before.epoch.plus_seconds(time_s);
  c.truth.model = maneuver::ManeuverModel::Impulsive1;
  c.truth.method = "truth";
  c.truth.burns = {{burn, 0.0, seed001_impulse_rtn(dv_mps, theta_deg, psi_deg)}};
  astro::CartesianState s = propagator.propagate_to(c.before, burn);
  s.velocity_mps +=
      astro::rtn_frame(s.position_m, s.velocity_mps).transpose() * c.truth.burns[0].dv_rtn_mps;
  for (const astro::Epoch t : seed001_post_epochs(c.before.epoch)) {
    s = propagator.propagate_to(s, t);
    c.after.push_back(s);
  }
  const double given[4] = {dv_mps, theta_deg, psi_deg, time_s};
  const char* names[4] = {"dV", "theta", "psi", "time"};
  const char* units[4] = {"m/s", "deg", "deg", "s"};
  for (int k = 0; k < 4; ++k) {
    c.paper.push_back(
        {names[k], units[k], given[k], paper_estimates[k], paper_errors[k], given[k]});
  }
  return c;
}

// dphi_given_deg is the paper's printed arc; the truth arc is dV n / w (see above).
inline Seed001Case long_case(const std::string& name, double dv_mps, double dphi_given_deg,
                             double psi_deg, double accel_mps2,
                             const std::vector<double>& paper_estimates,
                             const std::vector<std::string>& paper_errors,
                             astro::ForceModelPreset preset) {
  Seed001Case c;
  c.name = name;
  c.before = seed001_initial_state();
  const double duration_s = dv_mps / accel_mps2;
  const double dphi_deg = kSeed001MeanMotion_radps * duration_s / kSeed001Deg;
  if (std::abs(dphi_deg - dphi_given_deg) > 0.01) {
    c.rebuilt = "dphi " + std::to_string(dphi_given_deg).substr(0, 4) + " -> " +
                std::to_string(dphi_deg).substr(0, 5) + " deg (= dV n / w)";
  }
  astro::ConstantThrust thrust;
  thrust.start = c.before.epoch.plus_seconds(12647.1);  // Table 1's 3:30:47.1, see above
  thrust.duration_s = duration_s;
  thrust.frame = astro::ThrustFrame::Rtn;
  thrust.acceleration_mps2 = accel_mps2 * Eigen::Vector3d(0.0, std::cos(psi_deg * kSeed001Deg),
                                                          std::sin(psi_deg * kSeed001Deg));
  c.truth.model = maneuver::ManeuverModel::LowThrust1;
  c.truth.method = "truth";
  c.truth.burns = {{thrust.start, duration_s, thrust.delta_v_mps()}};
  const astro::Propagator propagator(std::make_shared<astro::CompositeForceModel>(
      std::vector{seed001_force_model(preset), astro::make_thrust(thrust)}));
  astro::CartesianState s = c.before;
  for (const astro::Epoch t : seed001_post_epochs(c.before.epoch)) {
    s = propagator.propagate_to(s, t);
    c.after.push_back(s);
  }
  const double given[4] = {dv_mps, dphi_given_deg, psi_deg, accel_mps2};
  const double truth[4] = {dv_mps, dphi_deg, psi_deg, accel_mps2};
  const char* names[4] = {"dV", "dphi", "psi", "w"};
  const char* units[4] = {"m/s", "deg", "deg", "m/s^2"};
  for (int k = 0; k < 4; ++k) {
    c.paper.push_back(
        {names[k], units[k], given[k], paper_estimates[k], paper_errors[k], truth[k]});
  }
  return c;
}

}  // namespace detail

// The six cases in the paper's order: impulsive 1-2 (Table 1), long 1-4 (Tables 2-3).
inline std::vector<Seed001Case> seed001_cases(
    astro::ForceModelPreset preset = astro::ForceModelPreset::J2) {
  using detail::impulsive_case;
  using detail::long_case;
  return {
      impulsive_case("impulsive 1", 5.0, 110.0, 5.1, 3 * 3600 + 30 * 60 + 47.1,
                     {4.999, 109.934, 4.977, 3 * 3600 + 30 * 60 + 52.9},
                     {"0.02 %", "0.06 %", "0.45 %", "5.8 s"}, preset),
      impulsive_case("impulsive 2", 20.0, 85.0, -60.0, 4 * 3600 + 10 * 60 + 47.1,
                     {20.062, 82.251, -60.037, 4 * 3600 + 11 * 60 + 11.4},
                     {"0.31 %", "3.11 %", "0.02 %", "24.3 s"}, preset),
      long_case("long 1", 50.0, 90.0, 45.0, 3.499e-2, {50.18, 92.58, 44.77, 3.429e-2},
                {"0.4 %", "2.6 %", "0.5 %", "2.0 %"}, preset),
      long_case("long 2", 25.0, 90.0, 45.0, 3.499e-2, {24.91, 85.87, 45.14, 3.761e-2},
                {"0.4 %", "8.5 %", "0.3 %", "7.6 %"}, preset),
      long_case("long 3", 50.0, 90.0, 15.0, 3.499e-2, {50.40, 93.09, 14.98, 3.423e-2},
                {"0.8 %", "3.2 %", "0.1 %", "2.2 %"}, preset),
      long_case("long 4", 50.0, 90.0, 45.0, 6.998e-2, {50.24, 95.41, 45.12, 6.333e-2},
                {"0.5 %", "6.0 %", "0.3 %", "10.7 %"}, preset),
  };
}

// The paper's quantities read off a hypothesis (angles as defined in seed001_cases.hpp).
inline double quantity(const std::string& name, const maneuver::ManeuverHypothesis& h,
                       const astro::Epoch t0) {
  const maneuver::BurnHypothesis& b = h.burns.front();
  const Eigen::Vector3d& dv = b.dv_rtn_mps;
  if (name == "dV") {
    return dv.norm();
  }
  if (name == "theta") {
    return std::atan2(dv.y(), dv.x()) / kSeed001Deg;
  }
  if (name == "psi") {
    return std::asin(dv.z() / dv.norm()) / kSeed001Deg;
  }
  if (name == "time") {
    return b.start.seconds_since(t0);
  }
  if (name == "dphi") {
    return kSeed001MeanMotion_radps * b.duration_s / kSeed001Deg;
  }
  if (name == "w") {
    return dv.norm() / b.duration_s;
  }
  throw std::invalid_argument("seed 001: unknown quantity " + name);
}

inline double our_error(const Seed001Quantity& q, double ours) {
  const double diff = std::abs(ours - q.truth);
  return q.name == "time" ? diff : diff / std::abs(q.truth);
}

inline std::string format_error(const Seed001Quantity& q, double value) {
  return q.name == "time" ? fmt::format("{:.2f} s", value) : fmt::format("{:.3f} %", 100.0 * value);
}

}  // namespace argus::validation
